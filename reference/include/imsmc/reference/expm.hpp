// Matrix exponential and zero-order-hold discretisation at the reference precisions
// (paper 1 sec. 5; [P1 (41)]).
//
// Method: scaling and squaring on E(X) = e^X - I (never on e^X itself), with a Taylor
// polynomial evaluated by Paterson-Stockmeyer. Degree m and squarings s are chosen at run time
// from precision_bits<T>() so that the truncation error is below the unit roundoff (bound in
// internal::plan_expm1). Squaring uses e^{2Y} - I = E(Y) (E(Y) + 2I), so small quantities such as
// Phi - I and Gamma at ||A Ts|| ~ 1e-4 (40 kHz sampling) keep full relative accuracy: the
// identity is never added and subtracted again.
#ifndef IMSMC_REFERENCE_EXPM_HPP
#define IMSMC_REFERENCE_EXPM_HPP

#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference {

/// Zero-order-hold discretisation of dx/dt = A x + B u over one period Ts:
/// x_{k+1} = Phi x_k + Gamma u_k. Phi: n x n, Gamma: n x m, Phi_minus_I: n x n.
template <typename T>
struct Zoh {
  Mat<T> Phi;          ///< e^{A Ts}
  Mat<T> Gamma;        ///< int_0^Ts e^{A t} dt B ([P1 (41)]; the paper drops the B)
  Mat<T> Phi_minus_I;  ///< e^{A Ts} - I, to full relative accuracy even when ||A Ts|| << 1
};

/// ZOH discretisation: the top blocks of exp(Ts [[A, B], [0, 0]]) computed as exp(.) - I.
/// @param A  n x n system matrix [1/s]
/// @param B  n x m input matrix
/// @param Ts sampling period [s], > 0
/// @throws InputError naming "A" (not square, not finite), "B" (rows != n, not finite) or
///         "Ts" (not finite or not > 0).
/// Accuracy: truncation <= u relative (normwise) per scaled step; rounding of order
/// (s + m) u ||.|| with s squarings, m Taylor degree (s = 0 when ||A Ts||_1 is small).
template <typename T>
Zoh<T> zoh(const Mat<T>& A, const Mat<T>& B, const T& Ts);

/// e^A for a square A by scaling and squaring on e^A - I.
/// @throws InputError("bad_dimension", "A", ...) if A is not square, ("not_finite", "A") for NaN/Inf.
template <typename T>
Mat<T> expm(const Mat<T>& A);

/// e^X - I, accurate relative to ||e^X - I|| (the primitive behind expm and zoh).
template <typename T>
Mat<T> expm1(const Mat<T>& X);

namespace internal {

/// Taylor degree m and number of squarings s for E(X) = e^X - I with ||X||_1 = norm.
/// Guarantee: with theta = norm / 2^s <= 1/2, the truncated tail satisfies
///   ||sum_{k>m} Y^k/k!|| <= theta^{m+1}/(m+1)! / (1 - theta/(m+2))
/// and, since ||E(Y)|| >= ||Y|| - (e^theta - 1 - theta) = 2 theta + 1 - e^theta >= 0.70 theta
/// for theta = ||Y||_1 <= 1/2 (reverse triangle inequality), the relative truncation error is at
/// most theta^m / ((m+1)! 0.70 (1 - 1/8)) <= 2^-(precision_bits + 1) (m >= 2). Among the admissible (m, s) the
/// one with the fewest matrix products (Paterson-Stockmeyer cost + s) is taken.
struct ExpmPlan {
  int degree = 1;
  int squarings = 0;
  int products = 0;         ///< matrix products the plan costs
  double log2_bound = 0.0;  ///< log2 of the relative truncation bound achieved
};
ExpmPlan plan_expm1(double log2_norm, int precision_bits);

}  // namespace internal
}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_EXPM_HPP
