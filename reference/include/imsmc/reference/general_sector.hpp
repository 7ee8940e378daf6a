// The general PR-sliding sector of paper 1, eqs. (11)-(24) ([P1 (11)-(24)] in docs/equations.md):
// for any P > 0 and R = C^T C >= 0 the sector S = {x : x^T (A^T P + P A) x <= -x^T R x} (11) is
// rewritten as the comparison of two quadratic forms, S = {x : x^T P1 x <= x^T P2 x} (13)-(15),
// with P1 - P2 = Omega and P1, P2 >= 0 from the symmetric eigen-decomposition of Omega (18)-(24).
// The simplified sector of the Riccati design ([P1 (30)]) is the special case P = CARE solution,
// R = (1 - r) Q: then Omega = S^T S - Delta.
#ifndef IMSMC_REFERENCE_GENERAL_SECTOR_HPP
#define IMSMC_REFERENCE_GENERAL_SECTOR_HPP

#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference {

/// The split of paper 1 eqs. (16)-(24), resolved as in [P1 (11)-(24)] and [P1 errata 5].
template <typename T>
struct GeneralSector {
  Mat<T> Omega;       ///< A^T P + P A + R (16); the paper reuses the letter Delta for it
  Vec<T> eigenvalues; ///< r_1 <= ... <= r_n, the real eigenvalues of Omega (18), ascending
  Mat<T> U;           ///< orthonormal eigenvectors (columns): U^T Omega U = diag(r_i) (18)
  Mat<T> P1;          ///< U diag(max(r_i, 0)) U^T >= 0 (19), (23) as resolved
  Mat<T> P2;          ///< U diag(max(-r_i, 0)) U^T >= 0 (20), (23); P1 - P2 = Omega (24)
};

/// Builds the general sector of (A, P, R) at working precision. Omega is formed exactly
/// symmetric (X + X^T + R with X = P A), P1 and P2 entrywise as sum_k d_k (U_ik U_jk), so both are
/// exactly symmetric too. Rounding: P1 - P2 = Omega and P1 P2 = 0 hold to a few n u ||Omega||
/// (resp. n u ||P1|| ||P2||): the eigenvectors are orthonormal only to that level.
///
/// Validation (fields named "A", "P", "R"):
/// - A n x n, n >= 1, finite ("bad_dimension", "not_finite");
/// - P n x n, exactly symmetric, positive definite (Cholesky at working precision:
///   "not_symmetric", "not_positive_definite");
/// - R n x n, exactly symmetric, positive semidefinite up to rounding: its smallest eigenvalue
///   at working precision is >= -64 n u ||R||_F, the backward-error level of the eigensolver
///   (else "not_positive_semidefinite"). A decimal rounding of a singular C^T C can have a true
///   negative eigenvalue of the size of that rounding, far above 64 n u ||R||: give R exactly.
/// Exact symmetry is required, as for Q of the sector specs: inputs are read exactly, so a
/// symmetric matrix written with the same literal in both places is exactly symmetric.
/// @throws InputError as above; NumericalError if the eigensolver does not converge.
template <typename T>
GeneralSector<T> general_sector(const Mat<T>& A, const Mat<T>& P, const Mat<T>& R);

/// s^2(x) = x^T P1 x (14) and delta^2(x) = x^T P2 x (15); x in S iff s^2 <= delta^2 (13).
template <typename T>
struct GeneralSectorPoint {
  T s2;
  T delta2;
  bool in_sector = false;
};

/// Evaluates the quadratic forms of (13)-(15) at x.
/// @throws InputError("wrong_dimension", "x", ...) unless x has n entries.
template <typename T>
GeneralSectorPoint<T> general_sector_point(const GeneralSector<T>& sector, const Vec<T>& x);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_GENERAL_SECTOR_HPP
