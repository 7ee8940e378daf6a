// Closed-loop trajectory comparisons (oracle/src/diff/diff_pr_sector.cc): the
// production PR-sector laws in the loop on the design model, the reference judging every
// production step at the production's exact state, and the free-running separation. The
// expectations are properties of a correct production and of the campaign's bookkeeping, not
// pasted numbers.
#include <gtest/gtest.h>

#include <limits>

#include "campaign_util.hpp"
#include "diff/fault_injection.hpp"  // the deliberately wrong productions
#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::oracle {
namespace {

using test::campaign;

class ClosedLoop : public test::SectorLawAndScalar {};

TEST_P(ClosedLoop, ProductionInTheLoopMatchesTheReferenceAtEveryStep) {
  const CampaignSummary s = campaign(make_closed_loop_sector_binding(discrete(), single()), 9000, 21);
  const CoreSummary& r = s.results.at(0);
  EXPECT_EQ(r.samples_per_case, 300u);
  EXPECT_EQ(r.cases_run, 30u) << "9000 one-step comparisons = 30 trajectories of 300 steps";
  EXPECT_EQ(r.counts.at("samples"), 9000u);
  EXPECT_EQ(r.counts.at("samples_mismatch"), 0u) << r.first_mismatch.dump(1);
  EXPECT_EQ(r.counts.at("samples_match") + r.counts.at("samples_boundary"), 9000u);
  EXPECT_EQ(r.mismatch, 0u);
  EXPECT_LE(r.max_error_ratio, 1.0);
  // The free-running production stays near the reference: while the decisions agree the
  // separation is rounding carried by the loop, so it is far below the state scale but not
  // zero (the production does round: a zero would mean the loops were not independent).
  const double sep = r.maxima.at("free_run_max_separation_same_decisions");
  EXPECT_GT(sep, 0.0);
  EXPECT_LT(sep, std::sqrt(single() ? std::numeric_limits<float>::epsilon() : std::numeric_limits<double>::epsilon()));
  EXPECT_LE(sep, r.maxima.at("free_run_max_separation"));
  ASSERT_TRUE(r.worst_input.is_object());
  EXPECT_TRUE(r.worst_input.contains("free_run_separation"));
  EXPECT_TRUE(r.worst_input["free_run_separation"].contains("why"));
}

TEST_P(ClosedLoop, DoubleSeparatesLessThanFloat) {
  const double f = campaign(make_closed_loop_sector_binding(discrete(), true), 3000, 4).results[0].maxima.at(
      "free_run_max_separation_same_decisions");
  const double d = campaign(make_closed_loop_sector_binding(discrete(), false), 3000, 4).results[0].maxima.at(
      "free_run_max_separation_same_decisions");
  // Rounding carried by the same loop scales with the unit roundoff (2^-24 against 2^-53).
  EXPECT_LT(d, f * 1e-6);
}

TEST_P(ClosedLoop, AWrongProductionIsCaughtInTheLoop) {
  const CampaignSummary s = campaign(make_closed_loop_sector_binding(discrete(), single(), 4096), 3000, 5);
  const CoreSummary& r = s.results.at(0);
  EXPECT_GT(r.counts.at("samples_mismatch"), 0u);
  EXPECT_GT(r.mismatch, 0u);
  ASSERT_TRUE(r.first_mismatch.is_object());
  EXPECT_TRUE(r.first_mismatch.contains("first_mismatch_sample"));
  EXPECT_TRUE(r.first_mismatch["first_mismatch_sample"].contains("k"));
}

TEST_P(ClosedLoop, ShardsMergeToTheUnshardedRun) {
  test::expect_shards_merge_to_the_whole([&] { return make_closed_loop_sector_binding(discrete(), single()); }, 3000, 8);
}

INSTANTIATE_TEST_SUITE_P(Laws, ClosedLoop, ClosedLoop::all(), ClosedLoop::name);

TEST(DiffEngine, CasesForRoundsUp) {
  EXPECT_EQ(cases_for(9000, 300), 30u);
  EXPECT_EQ(cases_for(9001, 300), 31u);
  EXPECT_EQ(cases_for(1, 300), 1u);
  EXPECT_EQ(cases_for(0, 300), 0u);
  EXPECT_EQ(cases_for(17, 1), 17u);
}

}  // namespace
}  // namespace imsmc::oracle
