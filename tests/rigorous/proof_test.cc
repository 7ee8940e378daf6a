// The proved-verdict rules (imsmc/oracle/rigorous/proof.hpp) on intervals whose answer is known
// by construction: exact rationals on either side of, and exactly on, the budget's edges.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include <boost/multiprecision/cpp_int.hpp>

#include "imsmc/oracle/rigorous/proof.hpp"

namespace imsmc::test::rigorous {
namespace {

namespace rig = oracle::rigorous;
using reference::Rational;

rig::Interval interval(Rational lo, Rational hi) { return {lo, hi, "", ""}; }

TEST(ProvedVerdict, AnOutputWithinTheBudgetOfEveryPointIsAProvedMatch) {
  // [1, 1 + 1/8] against 1 + 1/16 with budget 1/16: both ends exactly on the edges (closed).
  EXPECT_EQ(rig::prove_output(interval(1, Rational(9, 8)), Rational(17, 16), Rational(1, 16)),
            rig::Proof::kProvedMatch);
  // An exact enclosure (a point) equal to the output is a match even with a zero budget.
  EXPECT_EQ(rig::prove_output(interval(Rational(1, 3), Rational(1, 3)), Rational(1, 3), 0), rig::Proof::kProvedMatch);
}

TEST(ProvedVerdict, AnOutputWithinTheBudgetOfOnlySomePointsIsUndecided) {
  // hi = 9/8 exceeds 17/16 + 1/32 = 35/32: some points within budget (lo = 1), some not.
  EXPECT_EQ(rig::prove_output(interval(1, Rational(9, 8)), Rational(17, 16), Rational(1, 32)), rig::Proof::kUndecided);
  // Touching: the budget's edge 1 + 1/16 + 1/16 equals lo of [9/8, 2]: one point within budget.
  EXPECT_EQ(rig::prove_output(interval(Rational(9, 8), 2), Rational(1), Rational(1, 8)), rig::Proof::kUndecided);
}

TEST(ProvedVerdict, AnOutputWithinTheBudgetOfNoPointIsAProvedMismatch) {
  const Rational off = Rational(1) + Rational(1, 1 << 20);  // one output off by 2^-20 relative
  EXPECT_EQ(rig::prove_output(interval(1, 1), off, Rational(1, 1 << 21)), rig::Proof::kProvedMismatch);
  EXPECT_EQ(rig::prove_output(interval(1, 1), -off, Rational(1, 1 << 21)), rig::Proof::kProvedMismatch);
  EXPECT_EQ(rig::prove_output(interval(2, 3), Rational(1), Rational(1, 2)), rig::Proof::kProvedMismatch);
}

TEST(ProvedVerdict, DecisionsAreProvedOnlyWhenCertainAndBeyondTheRoundingSensitivity) {
  EXPECT_EQ(rig::prove_decision(rig::Decision::kTrue, true, false), rig::Proof::kProvedMatch);
  EXPECT_EQ(rig::prove_decision(rig::Decision::kFalse, false, true), rig::Proof::kProvedMatch);
  EXPECT_EQ(rig::prove_decision(rig::Decision::kTrue, false, true), rig::Proof::kProvedMismatch);
  EXPECT_EQ(rig::prove_decision(rig::Decision::kTrue, false, false), rig::Proof::kUndecided);
  EXPECT_EQ(rig::prove_decision(rig::Decision::kUndecided, true, true), rig::Proof::kUndecided);
}

TEST(ProvedVerdict, ASampleIsAsBadAsItsWorstPart) {
  using rig::Proof;
  EXPECT_EQ(rig::combine(Proof::kProvedMatch, Proof::kProvedMatch), Proof::kProvedMatch);
  EXPECT_EQ(rig::combine(Proof::kProvedMatch, Proof::kUndecided), Proof::kUndecided);
  EXPECT_EQ(rig::combine(Proof::kUndecided, Proof::kProvedMismatch), Proof::kProvedMismatch);
  EXPECT_EQ(rig::combine(Proof::kProvedMismatch, Proof::kProvedMatch), Proof::kProvedMismatch);
}

TEST(ProvedVerdict, TheWorstErrorIsTheFartherEndOfTheEnclosure) {
  EXPECT_EQ(rig::worst_error(interval(1, 2), Rational(5, 4)), Rational(3, 4));
  EXPECT_EQ(rig::worst_error(interval(1, 2), Rational(3)), Rational(2));
  EXPECT_EQ(rig::worst_error(interval(1, 2), Rational(0)), Rational(2));
}

// The saturation margin ||u_eq|| - sqrt(u0_sq) against the sensitivity, with expected answers
// from the closed form: u0_sq = 4 (sqrt 2) and u0_sq = 2 (1.5 - sqrt(2) = 0.0857... lies between
// 1/100 and 1/10).
TEST(ProvedVerdict, TheSaturationMarginIsMeasuredAgainstTheSquareRootOfTheDeployedSquare) {
  const rig::Interval zero = interval(0, 0);
  const Rational quarter(1, 4);
  EXPECT_TRUE(rig::saturation_margin_beyond(interval(3, 3), zero, 4.0, quarter));  // margin 1
  EXPECT_TRUE(rig::saturation_margin_beyond(interval(Rational(3, 2), Rational(3, 2)), zero, 4.0, quarter));  // -1/2
  EXPECT_FALSE(rig::saturation_margin_beyond(interval(Rational(21, 10), Rational(21, 10)), zero, 4.0, quarter));
  // Exactly on the edge ||u_eq|| = 2 + 1/4 (closed: rounding within the sensitivity may reach it).
  EXPECT_FALSE(rig::saturation_margin_beyond(interval(Rational(9, 4), Rational(9, 4)), zero, 4.0, quarter));
  EXPECT_TRUE(rig::saturation_margin_beyond(interval(Rational(9, 4) + Rational(1, 1 << 30), 3), zero, 4.0, quarter));
  // An enclosure straddling the edge is not beyond; both components count (3-4-5: norm 5/2).
  EXPECT_FALSE(rig::saturation_margin_beyond(interval(Rational(19, 10), Rational(13, 5)), zero, 4.0, quarter));
  EXPECT_TRUE(rig::saturation_margin_beyond(interval(Rational(3, 2), Rational(3, 2)), interval(2, 2), 4.0, quarter));
  EXPECT_TRUE(rig::saturation_margin_beyond(interval(Rational(3, 2), Rational(3, 2)), zero, 2.0, Rational(1, 100)));
  EXPECT_FALSE(rig::saturation_margin_beyond(interval(Rational(3, 2), Rational(3, 2)), zero, 2.0, Rational(1, 10)));
}

// The flux guard's margins at Psi = (1, 0), i = (0, 2) with a = 1/2, m_i = 1/4: |Psi|^2 = 1,
// a Psi + m_i i = (1/2, 1/2) (|.|^2 = 1/2, Qa^2 + Qb^2 = 1/2). The sensitivities are
// 4 gamma_2 |Psi|^2 and 4 gamma_6 (Qa^2 + Qb^2), gamma_n = n u / (1 - n u) of the coefficients'
// scalar: compared with the exact rational gamma_n at relative 2^-53 (gamma_n's one rounding, its
// n u and 1 - n u being exact).
TEST(ProvedVerdict, TheFluxGuardSensitivityIsTheScalarsGamma) {
  auto coefficients = [](rig::GainsScalar scalar, double psi2_min) {
    rig::DeployedCoefficients g;
    g.core = oracle::Core::kBlockControl;
    g.scalar = scalar;
    g.values = {{"a", {0.5}}, {"m_i", {0.25}}, {"psi2_min", {psi2_min}}};
    return g;
  };
  auto gamma = [](int n, int bits) {
    const Rational nu = Rational(n) / Rational(boost::multiprecision::pow(boost::multiprecision::cpp_int(2), bits));
    return Rational(nu / (1 - nu));
  };
  auto near = [](const Rational& got, const Rational& want) {
    return abs(got - want) <= want / Rational(boost::multiprecision::pow(boost::multiprecision::cpp_int(2), 53));
  };
  const double min20 = 1 - std::ldexp(1.0, -20), min22 = 1 - std::ldexp(1.0, -22);
  for (const auto& [scalar, bits] : {std::pair{rig::GainsScalar::kDouble, 53}, std::pair{rig::GainsScalar::kFloat, 24}}) {
    const rig::FluxGuardMargins f = rig::flux_guard_margins(coefficients(scalar, min20), 1, 0, 0, 2);
    EXPECT_EQ(f.m0, Rational(1) - rig::exact(min20));
    EXPECT_EQ(f.m1, Rational(1, 2) - rig::exact(min20));
    EXPECT_TRUE(near(f.s0, 4 * gamma(2, bits))) << bits;
    EXPECT_TRUE(near(f.s1, 4 * gamma(6, bits) / 2)) << bits;
    EXPECT_TRUE(f.beyond()) << bits;  // |Psi|^2 - psi2_min = 2^-20 > 4 gamma_2 (2^-21 in float)
  }
  // 2^-22 lies below float's 4 gamma_2 and far above double's; on the edge it is never beyond.
  EXPECT_TRUE(rig::flux_guard_margins(coefficients(rig::GainsScalar::kDouble, min22), 1, 0, 0, 2).beyond());
  EXPECT_FALSE(rig::flux_guard_margins(coefficients(rig::GainsScalar::kFloat, min22), 1, 0, 0, 2).beyond());
  EXPECT_FALSE(rig::flux_guard_margins(coefficients(rig::GainsScalar::kDouble, 1.0), 1, 0, 0, 2).beyond());
}

TEST(ProvedVerdict, TalliesCountAndMerge) {
  rig::ProofTally a, b;
  a.add(rig::Proof::kProvedMatch);
  a.add(rig::Proof::kProvedMatch);
  b.add(rig::Proof::kUndecided);
  b.add(rig::Proof::kProvedMismatch);
  a.add(b);
  EXPECT_EQ(a.to_json(), (oracle::Json{{"proved_match", 2}, {"undecided", 1}, {"proved_mismatch", 1}}));
}

}  // namespace
}  // namespace imsmc::test::rigorous
