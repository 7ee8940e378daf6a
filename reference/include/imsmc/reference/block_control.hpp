// Block-control discrete sliding-mode law of paper 2 (docs/equations.md [P2 steps], steps
// [P2 step 1]-[P2 step 16]), with voltage saturation u0 and the current-magnitude observer (step 2).
// Fixed alpha-beta frame; units: rad/s, Wb, A, V, N m, s. J = [[0,-1],[1,0]].
// psi_k denotes the SQUARED flux magnitude |Psi_k|^2 [Wb^2] (paper 2's "magnitude").
#ifndef IMSMC_REFERENCE_BLOCK_CONTROL_HPP
#define IMSMC_REFERENCE_BLOCK_CONTROL_HPP

#include <Eigen/Core>
#include <array>

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {

/// An alpha-beta pair (2-vector): [x_alpha, x_beta].
template <typename T>
using AlphaBetaVec = Eigen::Matrix<T, 2, 1>;

/// What the controller sees at sample k.
template <typename T>
struct BlockControlInput {
  T omega;               ///< measured rotor speed w_k [rad/s]
  AlphaBetaVec<T> psi;   ///< rotor flux Psi_k [Wb]: the plant's (full state) or psi_hat_k (observer mode)
  AlphaBetaVec<T> i;     ///< measured stator current i_k [A]
  T TL;                  ///< load torque T_Lk, or its estimate T_L_hat_k in observer mode [N m]
  T Im_hat;              ///< current-magnitude observer state Im_hat_k [A] (initially 0)
};

/// Reference samples at k, k+1, k+2 (the law looks two steps ahead).
template <typename T>
struct BlockControlRefs {
  std::array<T, 3> omega_r;  ///< w^r [rad/s]
  std::array<T, 3> psi_r;    ///< psi^r, squared flux magnitude [Wb^2]
};

/// Result of one step, with the intermediate quantities the tests and the oracle re-check.
template <typename T>
struct BlockControlStep {
  AlphaBetaVec<T> u;      ///< u_k applied (ZOH over [kT, (k+1)T)) [V]
  AlphaBetaVec<T> u_eq;   ///< equivalent control (sigma/T)(x2d_{k+1} - phi_k) [V]
  bool saturated = false; ///< ||u_eq||_2 > u0 (then u = u0 u_eq / ||u_eq||)
  T Im_hat_next;          ///< Im_hat_{k+1} = Im_hat_k + g(|i_k| - Im_hat_k)
  AlphaBetaVec<T> S;      ///< sliding variable z2_k = S_k = x2d_k - i_k (step 10) [A]
  /// Decision margin for the oracle: ||u_eq||_2 - u0 (> 0: saturated).
  T margin_saturation;
  T u_eq_norm;            ///< ||u_eq||_2 [V]
  // Intermediates (steps 4-13):
  T omega_next;           ///< w1: predicted w_{k+1}
  AlphaBetaVec<T> psi_next;  ///< Psi1: predicted Psi_{k+1}
  AlphaBetaVec<T> z1;     ///< [w_k - w^r_k, psi_k - psi^r_k]
  AlphaBetaVec<T> z1_next;   ///< [w1 - w^r_{k+1}, |Psi1|^2 - psi^r_{k+1}]
  AlphaBetaVec<T> x2d;    ///< desired current at k
  AlphaBetaVec<T> x2d_next;  ///< desired current at k+1 (target of the deadbeat u_eq)
  AlphaBetaVec<T> phi;    ///< Euler current drift phi_k (step 14); i_{k+1} = phi_k + (T/sigma) u_k
};

/// W(Psi) = [[-psi_beta, psi_alpha], [psi_alpha, psi_beta]] ([P2 (5)-(8)]; det = -|Psi|^2).
template <typename T>
Eigen::Matrix<T, 2, 2> block_W(const AlphaBetaVec<T>& psi);

/// x2d = (diag(c1, c2) W(Psi))^{-1} v = W(Psi) diag(1/c1, 1/c2) v / |Psi|^2 ([P2 step 10], [P2 step 13]).
/// @throws InputError("singular_flux", field, ...) if |Psi|^2 == 0 (B_1 is singular there).
template <typename T>
AlphaBetaVec<T> block_desired_current(const Paper2Constants<T>& c, const AlphaBetaVec<T>& psi,
                                      const AlphaBetaVec<T>& v, const char* field);

/// One sample of the block-control law, [P2 step 1]-[P2 step 16] literally. spec.mode selects step 5:
/// full state: dth = T w_k + (mu/alpha)(T - (1-a)/alpha) tau_k - T_L T^2/(2J) (exact rotation);
/// observer:   dth = T w_k (the observer's G_k; then psi_next equals psi_hat_{k+1}).
/// `constants` must be paper2_constants(spec.motor, spec.T_s) (passed in so a loop computes the
/// exponential once).
/// @throws InputError("singular_flux", "x", ...) if |Psi_k| = 0 or the predicted |Psi_{k+1}| = 0.
template <typename T>
BlockControlStep<T> block_control_step(const BlockControlSpec<T>& spec, const Paper2Constants<T>& constants,
                                       const BlockControlInput<T>& input, const BlockControlRefs<T>& refs);

/// Convenience overload computing the constants.
template <typename T>
BlockControlStep<T> block_control_step(const BlockControlSpec<T>& spec, const BlockControlInput<T>& input,
                                       const BlockControlRefs<T>& refs) {
  return block_control_step(spec, paper2_constants(spec.motor, spec.T_s), input, refs);
}

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_BLOCK_CONTROL_HPP
