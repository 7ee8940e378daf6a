// Algebraic Riccati equations of the PR-sector designs (paper 1 eqs. 30 and 47;
// [P1 (30)], [P1 (47)]), solved to the working precision of the scalar.
//
// CARE  A^T P + P A - P B B^T P + Q = 0                                   (unit input weight)
// DARE  P = Q + Phi^T P Phi - Phi^T P Gamma (I + Gamma^T P Gamma)^{-1} Gamma^T P Phi
//
// CARE: matrix sign function of the Hamiltonian [[A, -B B^T], [-Q, -A^T]] (Newton iteration with
// determinant scaling; LU only), P from the stable invariant subspace by least squares, then
// Newton-Kleinman steps in defect-correction form (a symmetric Lyapunov solve per step) until
// the residual stops decreasing. DARE: structure-preserving doubling (SDA), then Hewer/Newton
// steps (a symmetric Stein solve per step).
// Stabilising check: with Q > 0, a computed P > 0 whose residual Res leaves Q - Res > 0 makes
// the closed loop stable by Lyapunov's theorem (CARE: Ac^T P + P Ac = Res - Q - P B B^T P < 0;
// DARE: Ac^T P Ac - P = Res - Q - K^T K < 0). Both Cholesky factorisations are verified.
#ifndef IMSMC_REFERENCE_RICCATI_HPP
#define IMSMC_REFERENCE_RICCATI_HPP

#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference {

/// A Riccati solution and its relative Frobenius residual:
/// CARE ||A^T P + P A - P B B^T P + Q||_F / (||A^T P||_F + ||P A||_F + ||P B B^T P||_F + ||Q||_F),
/// DARE ||Q + Phi^T P Phi - Phi^T P Gamma (I + Gamma^T P Gamma)^{-1} Gamma^T P Phi - P||_F divided by
/// the sum of the Frobenius norms of the four terms.
template <typename T>
struct RiccatiSolution {
  Mat<T> P;  ///< n x n, symmetric positive definite, stabilising
  T residual;
};

/// Stabilising solution of the CARE (paper 1 eq. 30). A: n x n, B: n x m (any m >= 1),
/// Q: n x n symmetric positive definite.
/// @throws InputError "A" (not square / not finite; Hamiltonian eigenvalues on or numerically
///         at the imaginary axis: code "hamiltonian_imaginary_axis"), "B" (wrong rows / not finite;
///         (A, B) not stabilisable: code "not_stabilisable"), "Q" (dimension, not SPD).
/// @throws NumericalError if the refinement cannot reach a residual below sqrt(u).
template <typename T>
RiccatiSolution<T> care(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q);

/// Stabilising solution of the DARE (paper 1 eq. 47) with unit input weight. Phi: n x n,
/// Gamma: n x m, Q: n x n symmetric positive definite.
/// @throws InputError "Phi" (not square / not finite; symplectic eigenvalues on the unit circle:
///         code "symplectic_unit_circle"), "Gamma" (rows / not finite; not stabilisable), "Q".
/// @throws NumericalError if the refinement cannot reach a residual below sqrt(u).
template <typename T>
RiccatiSolution<T> dare(const Mat<T>& Phi, const Mat<T>& Gamma, const Mat<T>& Q);

/// Relative residuals as defined above (exposed for tests and for the design records).
template <typename T>
T care_residual(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, const Mat<T>& P);
template <typename T>
T dare_residual(const Mat<T>& Phi, const Mat<T>& Gamma, const Mat<T>& Q, const Mat<T>& P);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_RICCATI_HPP
