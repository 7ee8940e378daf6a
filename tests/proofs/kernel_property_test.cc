// Property tests of the trusted proof kernel: every verdict is compared with an independent
// construction (inertia of L D L^T, eigenvalues of Q diag Q^T, roots of a product polynomial),
// every witness is re-evaluated and every certificate re-verified.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "imsmc/proofs/kernel.hpp"
#include "proofs/rational_builders.hpp"
#include "support/generators.hpp"

// Double-precision helpers live outside imsmc::proofs: there, the kernel's
// operator*(Rational, Matrix) would join overload resolution for Eigen products and make
// Boost.Multiprecision probe Eigen types for convertibility (a hard error in Boost 1.74).
namespace imsmc::proofs_test_eigen {
inline Eigen::MatrixXd shifted_gram(const Eigen::MatrixXd& B, double shift) {
  return B * B.transpose() + shift * Eigen::MatrixXd::Identity(B.rows(), B.rows());
}
inline long double smallest_eigenvalue(const Eigen::Matrix<long double, -1, -1>& M) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<long double, -1, -1>>(M, Eigen::EigenvaluesOnly)
      .eigenvalues()(0);
}
}  // namespace imsmc::proofs_test_eigen

namespace imsmc::proofs {
namespace {

using test::gen_small_rational;

// A diagonal entry: positive, zero or negative of magnitude down to 2^-120 (to probe the
// boundary far below double resolution).
rc::Gen<Rational> gen_pivot() {
  return rc::gen::apply(
      [](int kind, int mantissa, int scale) {
        const Rational tiny = Rational(mantissa) / Rational(BigInt(1) << scale);
        return kind == 0 ? Rational(0) : (kind == 1 ? -tiny : tiny);
      },
      rc::gen::inRange(0, 4), rc::gen::inRange(1, 50), rc::gen::inRange(0, 121));
}

struct Expected {
  bool pd = true, psd = true;
};
Expected inertia_of(const Vector& d) {
  Expected e;
  for (const Rational& v : d) {
    e.pd = e.pd && v > 0;
    e.psd = e.psd && v >= 0;
  }
  return e;
}

void check_against(const Matrix& M, const Expected& expected) {
  const auto pd = check_positive_definite(M);
  const auto psd = check_positive_semidefinite(M);
  RC_ASSERT(pd.holds == expected.pd);
  RC_ASSERT(psd.holds == expected.psd);
  if (pd.holds) RC_ASSERT(verify_ldlt_certificate(M, pd.factor, true));
  if (psd.holds) RC_ASSERT(verify_ldlt_certificate(M, psd.factor, false));
  if (!pd.holds) RC_ASSERT(quadratic_form(M, pd.witness) <= 0);
  if (!psd.holds) RC_ASSERT(quadratic_form(M, psd.witness) < 0);
  // Mirror: M <= 0 <=> -M >= 0, with the witness sign mirrored.
  const auto nsd = check_negative_semidefinite(-M);
  RC_ASSERT(nsd.holds == expected.psd);
  if (!nsd.holds) RC_ASSERT(quadratic_form(-M, nsd.witness) > 0);
}

RC_GTEST_PROP(ProofKernelProperty, LdlOfKnownFactorsHasTheInertiaOfD, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 6);
  const auto lower = *rc::gen::container<std::vector<Rational>>(n * (n - 1) / 2,
                                                                gen_small_rational(20, 7));
  const auto d = *rc::gen::container<Vector>(n, gen_pivot());
  const Matrix M = test::unit_lower(n, lower) * Matrix::diagonal(d) *
                   test::unit_lower(n, lower).transpose();
  const Expected e = inertia_of(d);
  RC_CLASSIFY(e.pd, "PD");
  RC_CLASSIFY(!e.pd && e.psd, "PSD singular");
  RC_CLASSIFY(!e.psd, "indefinite");
  check_against(M, e);
}

RC_GTEST_PROP(ProofKernelProperty, OrthogonalSimilarityKeepsTheVerdict, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 5);
  const auto upper = *rc::gen::container<std::vector<Rational>>(n * (n - 1) / 2,
                                                                gen_small_rational(9, 5));
  const auto lambda = *rc::gen::container<Vector>(n, gen_pivot());
  const Matrix Q = test::cayley(test::skew(n, upper));
  RC_ASSERT(Q * Q.transpose() == Matrix::identity(n));
  check_against(test::with_eigenvalues(Q, lambda), inertia_of(lambda));
}

RC_GTEST_PROP(ProofKernelProperty, AgreesWithEigenvaluesAwayFromTheBoundary, ()) {
  // Symmetric double matrices, exact; Eigen's long-double eigenvalues are accurate to about
  // n * 2^-64 * ||M|| <= 1e-18 here, so |lambda_min| > 1e-9 leaves no doubt about the sign.
  const auto n = *rc::gen::inRange(1, 5);
  const Eigen::MatrixXd B = *test::gen_matrix(n, n, -1.0, 1.0);
  const double shift = *test::gen_real(-1.0, 1.0);
  const Eigen::MatrixXd Md = proofs_test_eigen::shifted_gram(B, shift);
  Matrix M(static_cast<std::size_t>(n), static_cast<std::size_t>(n));
  Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> Ml(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double v = i <= j ? Md(i, j) : Md(j, i);  // exactly symmetric
      M(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) = exact(v);
      Ml(i, j) = v;
    }
  const long double lambda_min = proofs_test_eigen::smallest_eigenvalue(Ml);
  RC_PRE(std::fabs(static_cast<double>(lambda_min)) > 1e-9);
  RC_CLASSIFY(lambda_min > 0, "PD");
  check_against(M, Expected{lambda_min > 0, lambda_min > 0});
}

RC_GTEST_PROP(ProofKernelProperty, SchurStableIffEveryRootInsideTheDisc, ()) {
  // Roots: real k/8 in [-12/8, 12/8] (so |r| = 1 occurs) and complex pairs rho e^{+-j theta}
  // with rho in {k/8} and cos(theta) = c/5, |c| < 5.
  const auto real_roots = *rc::gen::container<Vector>(
      *rc::gen::inRange<std::size_t>(1, 4),
      rc::gen::map(rc::gen::inRange(-12, 13), [](int k) { return Rational(k, 8); }));
  const auto pairs = *rc::gen::container<std::vector<std::pair<Rational, Rational>>>(
      *rc::gen::inRange<std::size_t>(0, 2),
      rc::gen::apply([](int k, int c) { return std::make_pair(Rational(k, 8), Rational(c, 5)); },
                     rc::gen::inRange(1, 13), rc::gen::inRange(-4, 5)));
  bool inside = true;
  for (const Rational& r : real_roots) inside = inside && abs(r) < 1;
  for (const auto& pr : pairs) inside = inside && pr.first < 1;
  RC_CLASSIFY(inside, "stable");
  const Vector p = test::poly_from_roots(real_roots, pairs);
  RC_ASSERT(check_schur_stable(p).stable == inside);
  if (p.size() == 3) {
    // Degree 2: the three Jury conditions agree with the general reduction.
    RC_ASSERT(check_jury_degree2(p[1], p[0]).stable() == inside);
  }
}

RC_GTEST_PROP(ProofKernelProperty, JuryDegree2AgreesWithTheReduction, ()) {
  const Rational a1 = *gen_small_rational(30, 10);
  const Rational a2 = *gen_small_rational(30, 10);
  RC_ASSERT(check_jury_degree2(a1, a2).stable() == check_schur_stable({a2, a1, Rational(1)}).stable);
}

}  // namespace
}  // namespace imsmc::proofs
