// PR-sector designs of paper 1 (sec. 4: continuous, eqs. 30, 39, 40; sec. 5: discrete, eq. 47)
// at the reference precisions, as resolved in docs/equations.md [P1 (40)] and [P1 (47)]. Every design number
// the project prints comes from here.
#ifndef IMSMC_REFERENCE_SECTOR_DESIGN_HPP
#define IMSMC_REFERENCE_SECTOR_DESIGN_HPP

#include <string>

#include "imsmc/reference/design_records.hpp"
#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {

/// Continuous PR-sector design: P of the CARE (30), S = B^T P, SB, Delta = r Q, R = (1-r) Q,
/// K0 = max(0, -lambda_min(N, Q)) / (2 alpha^2 r) with N = S^T S A + A^T S^T S (the minimal K0
/// of the matrix inequality (40), [P1 (40)]), K_min = max(SB/2, K0), K_ok = K > K_min.
/// @pre none (the spec is validated here: fields "A", "B", "Q", "r", "alpha", "K").
/// @throws InputError("uncontrollable", "B", ...) if (A, B) is not controllable at working
///         precision, and the errors of validate() and care().
template <typename T>
ContinuousSectorDesign<T> design_continuous_sector(const ContinuousSectorSpec<T>& spec);

/// Discrete PR-sector design: Phi, Gamma = ZOH of (A, B) over Ts ([P1 (41)]), P_d of
/// the DARE (47), S_d = Gamma^T P_d Phi / sqrt(1 + Gamma^T P_d Gamma), S_d Gamma, Delta_d = r Q,
/// R_d = (1-r) Q.
/// @throws InputError("uncontrollable", "B") if (A, B) is not controllable,
///         InputError("uncontrollable", "Ts") if sampling at Ts loses controllability of
///         (Phi, Gamma) (pathological sampling), and the errors of validate(), zoh(), dare().
template <typename T>
DiscreteSectorDesign<T> design_discrete_sector(const DiscreteSectorSpec<T>& spec);

/// Controllability of a single-input pair (A, b) at working precision, by the orthogonal
/// staircase form (a PBH-equivalent test that needs no eigenvalues): with H0 b = beta e1 and
/// H0 A H0 reduced to upper Hessenberg form H by reflectors that fix e1, the pair is controllable
/// iff beta != 0 and every subdiagonal H(k+1, k) != 0. Returns min_k |H(k+1,k)| / ||A||_F
/// (+infinity for n = 1 with b != 0, 0 when b = 0): the distance to the nearest uncontrollable
/// pair is at most this times ||A||_F.
/// @pre A n x n, b n x 1.
template <typename T>
T controllability_margin(const Mat<T>& A, const Mat<T>& b);

/// Throws InputError("uncontrollable", field, ...) unless controllability_margin(A, b) exceeds
/// the rounding level 64 n u of the staircase reduction.
template <typename T>
void check_controllable(const Mat<T>& A, const Mat<T>& b, const std::string& field);

/// Smallest eigenvalue of the symmetric-definite pencil N v = lambda Q v (N symmetric, Q SPD),
/// computed as lambda_min(L^{-1} N L^{-T}) with Q = L L^T (Cholesky + SelfAdjointEigenSolver).
template <typename T>
T generalized_lambda_min(const Mat<T>& N, const Mat<T>& Q);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SECTOR_DESIGN_HPP
