// The trusted proof kernel: exact decisions on rational matrices and polynomials.
//
// Everything that a certificate relies on is decided here, in exact rational arithmetic, by
// short algorithms whose correctness can be checked by reading them:
//   * symmetric (semi)definiteness by an exact LDL^T factorisation (symmetric pivoting for the
//     semidefinite case); a failed test returns a witness x with the offending sign of x^T M x,
//     and the witness is re-evaluated directly from M before it is returned;
//   * the S-lemma certificate for the sign of a quadratic form on the cone
//     C(S, Delta) = { x : |S x|^2 <= x^T Delta x };
//   * the Schur stability (all roots strictly inside the unit disc) of a real polynomial by the
//     Schur-Cohn-Jury reduction, with the degree-2 Jury conditions spelled out.
// Nothing here searches: multipliers (tau) and counterexamples are proposed by untrusted code
// (search.hpp) and only checked here.
#ifndef IMSMC_PROOFS_KERNEL_HPP
#define IMSMC_PROOFS_KERNEL_HPP

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/proofs/rational.hpp"

namespace imsmc::proofs {

/// An exact symmetric factorisation P M P^T = L D L^T: `order[k]` is the original index of the
/// k-th pivot (P the permutation matrix with P(k, order[k]) = 1), L is n x n unit lower
/// triangular, D = diag(d). For a semidefinite M of rank r, d[r..n) = 0.
struct LdltFactor {
  std::vector<std::size_t> order;
  Matrix L;
  Vector d;
};

/// Outcome of a definiteness test.
/// holds == true: `factor` is the certificate (every d[k] > 0 for a definite claim, >= 0 with a
///   zero trailing block for a semidefinite one).
/// holds == false: `witness` is x != 0 and `witness_value` = x^T M x (computed from M itself)
///   has the sign that contradicts the claim (<= 0 for "M > 0", < 0 for "M >= 0"; for the
///   negative claims, the mirror image).
struct DefinitenessCheck {
  bool holds = false;
  LdltFactor factor;
  Vector witness;
  Rational witness_value;
};

/// M > 0: M symmetric and x^T M x > 0 for every x != 0 (LDL^T without pivoting: every leading
/// principal pivot positive, i.e. Sylvester's criterion).
/// @throws InputError("not_symmetric", field, ...) when M is not square and exactly symmetric.
DefinitenessCheck check_positive_definite(const Matrix& M, const std::string& field = {});
/// M >= 0: x^T M x >= 0 for every x (LDL^T with symmetric diagonal pivoting).
DefinitenessCheck check_positive_semidefinite(const Matrix& M, const std::string& field = {});
/// M < 0 and M <= 0: the tests above applied to -M; witnesses then have x^T M x >= 0 (resp. > 0).
DefinitenessCheck check_negative_definite(const Matrix& M, const std::string& field = {});
DefinitenessCheck check_negative_semidefinite(const Matrix& M, const std::string& field = {});

/// Re-checks a factorisation certificate from its data alone: `order` is a permutation, L is
/// unit lower triangular, P M P^T == L D L^T exactly, and every d[k] > 0 (strict) or >= 0.
/// Returns true only if all hold. This is what a reader of a certificate JSON re-runs.
bool verify_ldlt_certificate(const Matrix& M, const LdltFactor& factor, bool strict);

/// The cone of the sector: C(S, Delta) = { x : |S x|^2 <= x^T Delta x }, S an m x n matrix
/// (a 1 x n row in the papers), Delta n x n symmetric. H := S^T S - Delta describes it as
/// C = { x : x^T H x <= 0 }.
Matrix cone_matrix(const Matrix& S, const Matrix& Delta);

/// S-lemma certificate check for the claim
///     for every x with |S x|^2 <= x^T Delta x :  x^T M x <= 0.
/// Certificate: a rational tau >= 0 with  M - tau (S^T S - Delta) <= 0  (negative semidefinite).
/// Sufficiency: on the cone x^T (S^T S - Delta) x <= 0, so x^T M x <= tau x^T (S^T S - Delta) x
/// <= 0. (By the S-lemma it is also necessary when some x has |S x|^2 < x^T Delta x.)
/// Note the sign: "M + tau (S^T S - Delta) <= 0" would certify the complementary region instead
/// (docs/equations.md [P1 (30)]).
/// Returns the NSD test of M - tau (S^T S - Delta): holds, or a witness x with
/// x^T (M - tau H) x > 0 (which refutes this tau only, not the claim).
/// @throws InputError("negative_multiplier", "tau", ...) for tau < 0.
DefinitenessCheck check_s_lemma_certificate(const Matrix& M, const Matrix& S,
                                            const Matrix& Delta, const Rational& tau);

/// The same check for a cone given by its matrix: claim "for every x with x^T H x <= 0:
/// x^T M x <= 0", certificate tau >= 0 with M - tau H <= 0 (H symmetric). Used for the
/// complement of the inner sector, H = alpha^2 Delta - S^T S.
/// @throws InputError("negative_multiplier", "tau", ...) for tau < 0.
DefinitenessCheck check_cone_certificate(const Matrix& M, const Matrix& H, const Rational& tau);

/// A counterexample to the claim above, checked exactly: true iff x lies in the cone
/// (|S x|^2 <= x^T Delta x) and x^T M x > 0.
bool is_cone_counterexample(const Matrix& M, const Matrix& S, const Matrix& Delta,
                            const Vector& x);

/// Schur stability of p(z) = c[0] + c[1] z + ... + c[n] z^n (real rational coefficients,
/// c[n] != 0): all n roots satisfy |z| < 1.
/// Decided by the Schur-Cohn-Jury reduction: p is stable iff |c[0]| < |c[n]| and
/// q(z) = (c[n] p(z) - c[0] p*(z)) / z is stable, p*(z) = z^n p(1/z) (Rouche on |z| = 1).
/// `rows` holds the coefficient lists of p, q, ... (the Jury table's even rows); when unstable,
/// `failed_row` is the index of the row with |first| >= |last|.
struct JuryCheck {
  bool stable = false;
  std::vector<Vector> rows;
  std::size_t failed_row = 0;
};
/// @throws InputError("zero_leading_coefficient", field, ...) when c is empty or c.back() == 0.
JuryCheck check_schur_stable(const Vector& coefficients, const std::string& field = {});

/// The three Jury conditions of z^2 + a1 z + a2 (paper 2, after eq. (19)): stable iff
///   |a2| < 1,   P(1) = 1 + a1 + a2 > 0,   P(-1) = 1 - a1 + a2 > 0.
struct Jury2Check {
  Rational P_at_1, P_at_minus_1;
  bool abs_a2_below_1 = false, P_at_1_positive = false, P_at_minus_1_positive = false;
  bool stable() const { return abs_a2_below_1 && P_at_1_positive && P_at_minus_1_positive; }
};
Jury2Check check_jury_degree2(const Rational& a1, const Rational& a2);

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_KERNEL_HPP
