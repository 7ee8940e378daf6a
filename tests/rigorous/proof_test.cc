// The proved-verdict rules (imsmc/oracle/rigorous/proof.hpp) on intervals whose answer is known
// by construction: exact rationals on either side of, and exactly on, the budget's edges.
#include <gtest/gtest.h>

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
