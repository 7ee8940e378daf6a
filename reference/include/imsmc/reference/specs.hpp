// Input specifications of the three laws and the motor, shared by every reference module.
// Units: SI (ohm, henry, kg m^2, second, volt, ampere, rad/s). Matrices are dense, dynamic-size.
#ifndef IMSMC_REFERENCE_SPECS_HPP
#define IMSMC_REFERENCE_SPECS_HPP

#include <optional>
#include <string>

#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference {

/// Continuous PR-sector law (paper 1, sec. 4; [P1 (39)], [P1 (40)]).
/// A: n x n, B: n x 1 (the sector law has one input), Q: n x n symmetric positive definite,
/// 0 < r < 1 (Delta = rQ, R = (1-r)Q), 0 < alpha < 1 (inner sector |s| <= alpha delta), K > 0.
template <typename T>
struct ContinuousSectorSpec {
  Mat<T> A, B, Q;
  T r, alpha, K;
};

/// Discrete PR-sector law (paper 1, sec. 5; [P1 (47)]). Ts > 0 [s] is the sampling
/// period, 0 <= Kd <= 1. `alpha`, when present (0 < alpha < 1), switches on the optional
/// inner-sector hysteresis; the printed law has none.
template <typename T>
struct DiscreteSectorSpec {
  Mat<T> A, B, Q;
  T Ts, r, Kd;
  std::optional<T> alpha;
};

/// Induction-motor parameters (paper 2, Table 1). Rs, Rr [ohm]; Ls, Lr, M [H]; np pole pairs
/// (a positive integer); J [kg m^2]; f [N m s/rad] viscous friction (paper 1 model only).
/// Preconditions: all positive (f >= 0), Ls * Lr > M^2.
template <typename T>
struct MotorParams {
  T Rs, Ls, M, Rr, Lr, np, J;
  T f = T(0);
};

enum class BlockControlMode {
  kFullState,  ///< Psi and TL are the plant's
  kObserver,   ///< Psi and TL are the flux/load observer's estimates; flux prediction uses G_k
};

/// Block-control law with the current-magnitude and flux/load observers (paper 2;
/// [P2 steps], [P2 (15)]). T [s] sampling period; 0 < k1, k2 < 1; u0 > 0 [V]; 0 < g < 2.
template <typename T>
struct BlockControlSpec {
  MotorParams<T> motor;
  T T_s;  ///< sampling period T [s] (named T_s to keep T free for the scalar type)
  T k1, k2, u0, g, l1, l2;
  BlockControlMode mode = BlockControlMode::kFullState;
};

/// Constants of paper 2 ([P2 (1)], [P2 (5)-(8)]), derived from MotorParams and T.
/// alpha = Rr/Lr [1/s]; sigma = Ls - M^2/Lr [H] (an inductance, unlike paper 1's sigma);
/// beta = M/(sigma Lr); gamma = M^2 Rr/(sigma Lr^2) + Rs/sigma [1/s]; mu = (3/2) np M/(J Lr);
/// a = exp(-alpha T); c1 = (mu/alpha)(1-a) (derived, no printed M); c2 = 2a(1-a)M.
template <typename T>
struct Paper2Constants {
  T alpha, sigma, beta, gamma, mu, a, c1, c2;
};

template <typename T>
Paper2Constants<T> paper2_constants(const MotorParams<T>& m, const T& T_s) {
  using std::exp;
  Paper2Constants<T> c;
  c.alpha = m.Rr / m.Lr;
  c.sigma = m.Ls - m.M * m.M / m.Lr;
  c.beta = m.M / (c.sigma * m.Lr);
  c.gamma = m.M * m.M * m.Rr / (c.sigma * m.Lr * m.Lr) + m.Rs / c.sigma;
  c.mu = T(3) / T(2) * m.np * m.M / (m.J * m.Lr);
  c.a = exp(-c.alpha * T_s);
  c.c1 = c.mu / c.alpha * (T(1) - c.a);
  c.c2 = T(2) * c.a * (T(1) - c.a) * m.M;
  return c;
}



/// Validation at the boundary. Each throws InputError naming the field as `prefix + name`
/// (e.g. prefix "spec." gives "spec.r") and the reason: non-finite numbers, wrong dimensions,
/// Q not symmetric positive definite, parameters outside their open/closed ranges.
template <typename T>
void validate(const ContinuousSectorSpec<T>& spec, const std::string& prefix = {});
template <typename T>
void validate(const DiscreteSectorSpec<T>& spec, const std::string& prefix = {});
template <typename T>
void validate(const MotorParams<T>& motor, const std::string& prefix = {});
template <typename T>
void validate(const BlockControlSpec<T>& spec, const std::string& prefix = {});

/// Shared checks, exposed for the eval ops that take bare matrices (zoh, care, dare).
/// check_finite: every entry finite. check_square: n x n with n >= 1.
/// check_spd: exactly symmetric and positive definite (Cholesky succeeds at working precision).
template <typename T>
void check_finite(const Mat<T>& M, const std::string& field);
template <typename T>
void check_square(const Mat<T>& M, const std::string& field);
template <typename T>
void check_rows(const Mat<T>& M, Eigen::Index rows, const std::string& field);
template <typename T>
void check_spd(const Mat<T>& M, const std::string& field);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SPECS_HPP
