// Example tests of the trusted proof kernel (proofs/kernel.hpp): exact conversions, LDL^T
// definiteness decisions on adversarial near-singular matrices with independently known
// answers, the S-lemma certificate check and the Schur-Cohn-Jury stability test.
#include "imsmc/proofs/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "imsmc/reference/errors.hpp"
#include "proofs/rational_builders.hpp"
#include "proofs/proof_test_helpers.hpp"

namespace imsmc::proofs {
namespace {

using test::pow2;

using test::cayley;
using test::poly_from_roots;
using test::skew;
using test::unit_lower;
using test::with_eigenvalues;

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }

// Every refutation must carry a witness whose value, recomputed here from M, has the sign the
// claim forbids.
void expect_witness(const Matrix& M, const DefinitenessCheck& c, int forbidden_sign_max) {
  ASSERT_FALSE(c.holds);
  ASSERT_EQ(c.witness.size(), M.rows());
  bool nonzero = false;
  for (const Rational& v : c.witness) nonzero = nonzero || v != 0;
  EXPECT_TRUE(nonzero);
  const Rational value = quadratic_form(M, c.witness);
  EXPECT_EQ(value, c.witness_value);
  EXPECT_LE(sign(value), forbidden_sign_max);
}

// --- exact conversions --------------------------------------------------------------------

TEST(ProofRational, DoubleAndFloatAreConvertedExactly) {
  // 0.1 rounds to 3602879701896397 / 2^55 in binary64 and to 13421773 / 2^27 in binary32.
  EXPECT_EQ(exact(0.1), Rational(BigInt(3602879701896397LL)) * pow2(-55));
  EXPECT_EQ(exact(0.1f), Rational(13421773) * pow2(-27));
  EXPECT_EQ(exact(-0.0), Rational(0));
  EXPECT_EQ(exact(std::numeric_limits<double>::denorm_min()), pow2(-1074));
  EXPECT_THROW(exact(std::nan("")), InputError);
  EXPECT_THROW(exact(std::numeric_limits<float>::infinity()), InputError);
}

TEST(ProofRational, TextIsReadExactly) {
  EXPECT_EQ(exact_text("0.1"), q(1, 10));
  EXPECT_EQ(exact_text("-1.5e-3"), q(-3, 2000));
  EXPECT_EQ(exact_text("0x1.8p+1"), q(3));
  EXPECT_EQ(exact_text("6/4"), q(3, 2));
  EXPECT_EQ(exact_text(to_string(q(-22, 7))), q(-22, 7));
  EXPECT_EQ(to_string(q(-22, 7)), "-22/7");
  EXPECT_EQ(to_string(q(5)), "5");
  EXPECT_THROW(exact_text("1/0"), InputError);
  EXPECT_THROW(exact_text("nan"), InputError);
  EXPECT_THROW(exact_text("1.2.3"), InputError);
}

TEST(ProofRational, SqrtUpperBoundIsAboveAndTight) {
  for (const Rational& v : {q(2), q(1, 3), exact(1e-20), Rational(BigInt(10)) * pow2(120) / 3,
                            q(49, 4)}) {
    const Rational b = sqrt_upper_bound(v);
    EXPECT_GE(b * b, v);
    // b <= sqrt(v)(1 + 2^-60) (the documented excess) <=> b^2 <= v (1 + 2^-60)^2 < v (1 + 2^-58).
    EXPECT_LE(b * b, v * (1 + pow2(-58)));
  }
  EXPECT_EQ(sqrt_upper_bound(q(0)), q(0));
}

// --- definiteness by LDL^T ----------------------------------------------------------------

TEST(ProofKernel, LdlFromKnownFactorsDecidesEachCase) {
  // M = L D L^T with a fixed L: the inertia of M is that of D (Sylvester's law of inertia).
  const Matrix L = unit_lower(3, {q(1, 2), q(-3), q(7, 5)});
  auto build = [&L](const Vector& d) { return L * Matrix::diagonal(d) * L.transpose(); };

  const Matrix pd = build({q(2), q(1, 1000), q(5)});
  const auto pd_check = check_positive_definite(pd);
  EXPECT_TRUE(pd_check.holds);
  EXPECT_TRUE(verify_ldlt_certificate(pd, pd_check.factor, true));
  EXPECT_EQ(pd_check.factor.L, L);  // unpivoted LDL^T is unique
  EXPECT_EQ(pd_check.factor.d, (Vector{q(2), q(1, 1000), q(5)}));

  const Matrix psd = build({q(2), q(0), q(5)});  // PSD, rank 2
  EXPECT_TRUE(check_positive_semidefinite(psd).holds);
  EXPECT_TRUE(verify_ldlt_certificate(psd, check_positive_semidefinite(psd).factor, false));
  expect_witness(psd, check_positive_definite(psd), 0);  // x^T M x = 0 for the null vector

  const Matrix indefinite = build({q(2), -pow2(-100), q(5)});  // one eigen-direction at -2^-100
  expect_witness(indefinite, check_positive_semidefinite(indefinite), -1);
  expect_witness(indefinite, check_positive_definite(indefinite), 0);
}

TEST(ProofKernel, RankDeficientByOneUlpFromDoubles) {
  // M0 = v v^T + w w^T (v, w doubles, exact products) is PSD of rank 2 in R^3; its null vector
  // z = v x w has z_0 != 0 here. Adding or removing eps e_0 e_0^T, eps one ulp of M0(0,0) in
  // double, gives PD (z^T M z = eps z_0^2 > 0 and M0 >= 0) or indefinite (-eps z_0^2 < 0).
  const Vector v{exact(0.1), exact(0.7), exact(-0.3)};
  const Vector w{exact(1.0 / 3.0), exact(0.2), exact(0.9)};
  Matrix M0(3, 3);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) M0(i, j) = v[i] * v[j] + w[i] * w[j];
  const double m00 = to_double(M0(0, 0));
  const Rational eps = exact(std::nextafter(m00, 2.0) - m00);

  EXPECT_TRUE(check_positive_semidefinite(M0).holds);
  expect_witness(M0, check_positive_definite(M0), 0);
  const Matrix e00 = Matrix::diagonal({q(1), q(0), q(0)});
  const Matrix up = M0 + eps * e00;
  const Matrix down = M0 - eps * e00;
  EXPECT_TRUE(check_positive_definite(up).holds);
  EXPECT_TRUE(check_positive_semidefinite(down).holds == false);
  expect_witness(down, check_positive_semidefinite(down), -1);
  // The negative mirror: -down is not NSD either way round.
  EXPECT_TRUE(check_negative_semidefinite(-up).holds);
  const auto nsd = check_negative_semidefinite(-down);
  ASSERT_FALSE(nsd.holds);
  EXPECT_GT(quadratic_form(-down, nsd.witness), 0);
}

TEST(ProofKernel, HilbertMatrixIsPositiveDefiniteAndItsPerturbationIsNot) {
  // H_ij = 1/(i+j+1) is PD for every n (the Gram matrix of 1, t, ..., t^(n-1) on [0, 1]); at
  // n = 8 its smallest eigenvalue is 1.11e-10 (condition number 1.5e10). So H - 2^-40 I
  // (2^-40 = 9.1e-13 below it) is still PD, while H - 2^-30 I (9.3e-10 above it) is not PSD.
  const std::size_t n = 8;
  Matrix H(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) H(i, j) = q(1, static_cast<long>(i + j + 1));
  EXPECT_TRUE(check_positive_definite(H).holds);
  EXPECT_TRUE(check_positive_definite(H - pow2(-40) * Matrix::identity(n)).holds);
  const Matrix shifted = H - pow2(-30) * Matrix::identity(n);
  expect_witness(shifted, check_positive_semidefinite(shifted), -1);
}

TEST(ProofKernel, CayleyOrthogonalMatrixWithKnownEigenvalues) {
  const Matrix Q = cayley(skew(4, {q(1, 3), q(-2), q(5, 7), q(1, 11), q(3), q(-1, 2)}));
  ASSERT_EQ(Q * Q.transpose(), Matrix::identity(4));  // the construction is exact
  const Rational tiny = pow2(-200);
  const Matrix pd = with_eigenvalues(Q, {q(3), tiny, q(1, 7), q(40)});
  const Matrix psd = with_eigenvalues(Q, {q(3), q(0), q(1, 7), q(40)});
  const Matrix bad = with_eigenvalues(Q, {q(3), -tiny, q(1, 7), q(40)});
  const Matrix zero_pair = with_eigenvalues(Q, {q(0), q(0), q(1), q(0)});
  EXPECT_TRUE(check_positive_definite(pd).holds);
  EXPECT_TRUE(check_positive_semidefinite(psd).holds);
  expect_witness(psd, check_positive_definite(psd), 0);
  expect_witness(bad, check_positive_semidefinite(bad), -1);
  EXPECT_TRUE(check_positive_semidefinite(zero_pair).holds);
  // Pure off-diagonal indefinite block [[0, b], [b, 0]] exercises the zero-pivot branch.
  const Matrix off{{q(0), q(1, 9)}, {q(1, 9), q(0)}};
  expect_witness(off, check_positive_semidefinite(off), -1);
  EXPECT_TRUE(check_positive_semidefinite(Matrix(3, 3)).holds);
}

TEST(ProofKernel, CertificateVerifierRejectsTampering) {
  const Matrix M{{q(4), q(2)}, {q(2), q(3)}};
  auto c = check_positive_definite(M);
  ASSERT_TRUE(c.holds);
  EXPECT_TRUE(verify_ldlt_certificate(M, c.factor, true));
  auto bad_d = c.factor;
  bad_d.d[1] += q(1, 1000);
  EXPECT_FALSE(verify_ldlt_certificate(M, bad_d, true));
  auto bad_order = c.factor;
  bad_order.order = {0, 0};
  EXPECT_FALSE(verify_ldlt_certificate(M, bad_order, true));
  auto bad_L = c.factor;
  bad_L.L(0, 1) = q(1);
  EXPECT_FALSE(verify_ldlt_certificate(M, bad_L, true));
  // A semidefinite certificate does not pass as a definite one.
  const Matrix S{{q(1), q(1)}, {q(1), q(1)}};
  const auto s = check_positive_semidefinite(S);
  ASSERT_TRUE(s.holds);
  EXPECT_TRUE(verify_ldlt_certificate(S, s.factor, false));
  EXPECT_FALSE(verify_ldlt_certificate(S, s.factor, true));
}

TEST(ProofKernel, NonSymmetricInputIsRejected) {
  const Matrix M{{q(1), q(2)}, {q(2, 1) + pow2(-60), q(1)}};
  EXPECT_THROW(check_positive_definite(M), InputError);
  EXPECT_THROW(check_positive_semidefinite(Matrix(2, 3)), InputError);
}

// --- S-lemma --------------------------------------------------------------------------------

TEST(ProofKernel, SLemmaCertificateOnAKnownCone) {
  // Cone x1^2 <= x2^2 (S = [1 0], Delta = diag(0, 1)), H = S^T S - Delta = diag(1, -1).
  // M = diag(1, -2): on the cone x^T M x <= -x2^2 <= 0; M - tau H = diag(1 - tau, tau - 2) is
  // NSD exactly for tau in [1, 2].
  const Matrix S{{q(1), q(0)}};
  const Matrix Delta{{q(0), q(0)}, {q(0), q(1)}};
  const Matrix M{{q(1), q(0)}, {q(0), q(-2)}};
  EXPECT_TRUE(check_s_lemma_certificate(M, S, Delta, q(3, 2)).holds);
  EXPECT_TRUE(check_s_lemma_certificate(M, S, Delta, q(1)).holds);
  EXPECT_TRUE(check_s_lemma_certificate(M, S, Delta, q(2)).holds);
  EXPECT_FALSE(check_s_lemma_certificate(M, S, Delta, q(1) - pow2(-90)).holds);
  EXPECT_FALSE(check_s_lemma_certificate(M, S, Delta, q(2) + pow2(-90)).holds);
  EXPECT_THROW(check_s_lemma_certificate(M, S, Delta, q(-1, 10)), InputError);
  // M' = diag(1, -1/2): x = (1, 1) is on the cone with x^T M' x = 1/2 > 0, and no tau exists
  // (needs tau >= 1 and tau <= 1/2).
  const Matrix M2{{q(1), q(0)}, {q(0), q(-1, 2)}};
  EXPECT_TRUE(is_cone_counterexample(M2, S, Delta, {q(1), q(1)}));
  EXPECT_FALSE(is_cone_counterexample(M2, S, Delta, {q(1), q(0)}));   // outside the cone
  EXPECT_FALSE(is_cone_counterexample(M, S, Delta, {q(1), q(1)}));    // value -1 <= 0
  for (const Rational& tau : {q(0), q(1, 2), q(3, 4), q(1), q(10)})
    EXPECT_FALSE(check_s_lemma_certificate(M2, S, Delta, tau).holds);
}

// --- Jury / Schur-Cohn ----------------------------------------------------------------------

TEST(ProofKernel, SchurStabilityFromKnownRoots) {
  EXPECT_TRUE(check_schur_stable(poly_from_roots({q(1, 2), q(-1, 3), q(9, 10)}, {})).stable);
  EXPECT_FALSE(check_schur_stable(poly_from_roots({q(1, 2), q(1)}, {})).stable);  // on |z| = 1
  EXPECT_FALSE(check_schur_stable(poly_from_roots({q(-1)}, {})).stable);
  EXPECT_FALSE(check_schur_stable(poly_from_roots({q(1, 2), q(-11, 10)}, {})).stable);
  // Complex pairs just inside / on / just outside the circle: rho = 1 -+ 2^-80.
  const Rational c = q(3, 5);
  EXPECT_TRUE(check_schur_stable(poly_from_roots({q(1, 5)}, {{1 - pow2(-80), c}})).stable);
  EXPECT_FALSE(check_schur_stable(poly_from_roots({q(1, 5)}, {{q(1), c}})).stable);
  EXPECT_FALSE(check_schur_stable(poly_from_roots({q(1, 5)}, {{1 + pow2(-80), c}})).stable);
  EXPECT_TRUE(check_schur_stable({q(7)}).stable);  // constant: no roots
  EXPECT_THROW(check_schur_stable({q(1), q(0)}), InputError);
  EXPECT_THROW(check_schur_stable({}), InputError);
  const auto failed = check_schur_stable(poly_from_roots({q(1, 2), q(2)}, {}));
  ASSERT_FALSE(failed.stable);
  EXPECT_EQ(failed.failed_row, 0u);  // |c0| = 1 = |c2|: the first row already fails
}

TEST(ProofKernel, JuryDegree2ConditionsMatchPaper2Table2) {
  // [P2 (16)-(19)]: l1 = 0.5, l2 = -0.5, T/J = 0.1 gives a1 = -0.5, a2 = -0.45,
  // P(1) = 0.05, P(-1) = 1.05; roots 0.965891 and -0.465891.
  const auto j = check_jury_degree2(q(-1, 2), q(-45, 100));
  EXPECT_TRUE(j.stable());
  EXPECT_EQ(j.P_at_1, q(5, 100));
  EXPECT_EQ(j.P_at_minus_1, q(105, 100));
  EXPECT_FALSE(check_jury_degree2(q(0), q(1)).stable());           // |a2| = 1
  EXPECT_FALSE(check_jury_degree2(q(-2), q(1, 2)).P_at_1_positive);  // P(1) = -1/2
  EXPECT_FALSE(check_jury_degree2(q(2), q(1, 2)).P_at_minus_1_positive);
}

}  // namespace
}  // namespace imsmc::proofs
