// Property tests of the proof obligations against independent constructions: the observer's
// admissible (l1, l2) region of [P2 (16)-(19)], and generated continuous PR-sector designs
// whose Riccati equation holds exactly by construction, with K_min computed independently.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "proofs/rational_builders.hpp"

namespace imsmc::proofs_test_eigen {
// Smallest generalized eigenvalue of N v = lambda Q v (Q > 0), by Eigen's generalized solver in
// long double: a different algorithm from the one search::smallest_shift uses.
inline long double smallest_generalized_eigenvalue(const Eigen::Matrix<long double, -1, -1>& N,
                                                   const Eigen::Matrix<long double, -1, -1>& Q) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<long double, -1, -1>> ges(
      N, Q, Eigen::EigenvaluesOnly);
  return ges.eigenvalues().minCoeff();
}
}  // namespace imsmc::proofs_test_eigen

namespace imsmc::proofs {
namespace {

using test::gen_small_rational;

RC_GTEST_PROP(ProofObligationProperty, JuryObligationIsTheAdmissibleRegion, ()) {
  // [P2 (16)-(19)]: stable iff -1 < l1 < 3 and -(1 + l1) J/T < l2 < min(0, 2(1 - l1)) J/T.
  // l1 on a 1/8 grid of [-1.5, 3.5] and m = (T/J) l2 on a 1/8 grid of [-4.5, 0.5]: the
  // region's boundaries (l1 = -1, 1, 3; m = 0, -(1 + l1), 2(1 - l1)) are hit exactly.
  // (rc::gen::inRange scales its range with the size; resize(100) gives the full grid.)
  const Rational l1 = Rational(*rc::gen::resize(100, rc::gen::inRange(0, 41)), 8) - Rational(3, 2);
  const Rational T_over_J = *rc::gen::element(Rational(1, 10), Rational(1, 1000), Rational(3, 7));
  const Rational l2 = (Rational(*rc::gen::resize(100, rc::gen::inRange(0, 41)), 8) - Rational(9, 2)) / T_over_J;
  const Rational upper = (l1 < 1 ? Rational(0) : 2 * (1 - l1)) / T_over_J;
  const bool in_region = l1 > -1 && l1 < 3 && l2 > -(1 + l1) / T_over_J && l2 < upper;
  RC_CLASSIFY(in_region, "stable");
  const ObligationResult r = prove_observer_jury(l1, l2, T_over_J);
  RC_ASSERT((r.status == Status::kProved) == in_region);
  RC_ASSERT(r.status != Status::kUnknown);
  if (l2 >= 0) RC_ASSERT(r.status == Status::kRefuted);
}

// A continuous design with an exact Riccati solution: pick P > 0, Q > 0, B and a skew W, then
// A = P^{-1}(C/2 + W) with C = P B B^T P - Q satisfies A^T P + P A - P B B^T P = -Q exactly.
struct GeneratedDesign {
  ContinuousSectorCertificateInput in;
  Rational K_min;  // independent: max(SB/2, K0_min), K0_min from Eigen's generalized solver
  bool K0_binds = false;
};

GeneratedDesign generate(std::size_t n) {
  const auto Lp = *rc::gen::container<std::vector<Rational>>(n * n, gen_small_rational(8, 4));
  const auto Lq = *rc::gen::container<std::vector<Rational>>(n * n, gen_small_rational(8, 4));
  const auto b = *rc::gen::container<Vector>(n, gen_small_rational(20, 3));
  const auto w = *rc::gen::container<std::vector<Rational>>(n * (n - 1) / 2,
                                                            gen_small_rational(10, 3));
  RC_PRE(std::any_of(b.begin(), b.end(), [](const Rational& v) { return v != 0; }));
  auto square = [n](const std::vector<Rational>& v) {
    Matrix M(n, n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) M(i, j) = v[i * n + j];
    return M;
  };
  const Matrix I = Matrix::identity(n);
  const Matrix P = square(Lp) * square(Lp).transpose() + Rational(1, 4) * I;
  const Matrix Q = square(Lq) * square(Lq).transpose() + Rational(1, 10) * I;
  const Matrix B = Matrix::column(b);
  const Matrix C = P * B * B.transpose() * P - Q;
  const Matrix A = test::inverse(P) * (Rational(1, 2) * C + test::skew(n, w));

  GeneratedDesign g;
  auto& in = g.in;
  in.A = A;
  in.B = B;
  in.Q = Q;
  in.r = *rc::gen::element(Rational(91, 100), Rational(1, 2), Rational(1, 10));
  in.alpha = *rc::gen::element(Rational(28, 100), Rational(1, 20), Rational(1, 50), Rational(9, 10));
  in.P = P;
  in.S = B.transpose() * P;
  in.Delta = in.r * Q;
  in.R = (1 - in.r) * Q;
  in.eps = 0;

  const Rational SB = (in.S * B)(0, 0);
  const Matrix StS = in.S.transpose() * in.S;
  const Matrix N = StS * A + A.transpose() * StS;
  Eigen::Matrix<long double, -1, -1> Nl(n, n), Ql(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      Nl(i, j) = to_long_double(N(i, j));
      Ql(i, j) = to_long_double(Q(i, j));
    }
  const long double lambda = proofs_test_eigen::smallest_generalized_eigenvalue(Nl, Ql);
  const Rational K0_min = exact(static_cast<double>(std::max(0.0L, -lambda))) /
                          (2 * in.alpha * in.alpha * in.r);
  g.K0_binds = K0_min > SB / 2;
  g.K_min = g.K0_binds ? K0_min : Rational(SB / 2);
  return g;
}

RC_GTEST_PROP(ProofObligationProperty, GainHypothesisSwitchesWithinATenthOfAPercentOfKmin, ()) {
  // K_min is accurate to ~1e-15 relative (long double eigenvalue of a well-scaled 2x2/3x3
  // pencil, then one rounding to double), far inside the 1e-3 gap tested on either side.
  GeneratedDesign g = generate(*rc::gen::inRange<std::size_t>(2, 4));
  RC_CLASSIFY(g.K0_binds, "K0 branch binds");
  g.in.K = g.K_min * Rational(1001, 1000);
  const ObligationResult above = prove_gain_hypothesis(g.in);
  RC_ASSERT(above.status == Status::kProved);
  g.in.K = g.K_min * Rational(999, 1000);
  const ObligationResult below = prove_gain_hypothesis(g.in);
  RC_ASSERT(below.status == Status::kRefuted);
}

RC_GTEST_PROP(ProofObligationProperty, ExactRiccatiDesignsProveEveryObligation, ()) {
  GeneratedDesign g = generate(*rc::gen::inRange<std::size_t>(2, 4));
  g.in.K = g.K_min * 2;
  g.in.eps = *rc::gen::element(Rational(0), Rational(1, 1000), Rational(1, 2));
  const auto results = prove_continuous_sector(g.in);
  for (const auto& r : results) RC_ASSERT(r.status == Status::kProved);
  // Widening the sector past Q (Delta = 2Q) must break the decrease claim with a checked state.
  g.in.Delta = Rational(2) * g.in.Q;
  const ObligationResult wide = prove_sector_decrease(
      "wide", "", "", g.in.A.transpose() * g.in.P + g.in.P * g.in.A, g.in.S, g.in.Delta,
      g.in.R, g.in.eps);
  RC_ASSERT(wide.status == Status::kRefuted);
}

}  // namespace
}  // namespace imsmc::proofs
