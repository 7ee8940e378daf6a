// Closed-loop trajectory comparisons of the paper-2 block control (oracle/src/diff/diff_paper2.cc):
// the production BlockControl (full-state mode, and observer mode with the
// production FluxLoadObserver) in the loop on the Float128 paper-2 discrete plant under the
// references and load of [P2 scenario], every production step judged by the one-step judgement at the
// production's exact inputs, and the separation from a free-running Float128 reference loop. The
// expectations are properties of a correct production and of the campaign's bookkeeping, not
// pasted numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "campaign_util.hpp"
#include "imsmc/oracle/diff/diff_paper2.hpp"

namespace imsmc::oracle {
namespace {

using test::campaign;

template <typename F>
double unit_roundoff() {
  return std::numeric_limits<F>::epsilon() / 2;
}

class Paper2ClosedLoop : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(Paper2ClosedLoop, ProductionInTheLoopMatchesTheReferenceAtEveryStep) {
  const auto [observer, single] = GetParam();
  const CampaignSummary s = campaign(make_closed_loop_block_control_binding(observer, single), 3000, 21);
  const CoreSummary& r = s.results.at(0);
  EXPECT_EQ(r.core, observer ? "closed_loop/block_control_observer" : "closed_loop/block_control");
  EXPECT_EQ(r.samples_per_case, 500u);
  EXPECT_EQ(r.cases_run, 6u) << "3000 one-step comparisons = 6 trajectories of 500 steps";
  EXPECT_EQ(r.counts.at("samples"), r.cases_run * r.samples_per_case);
  EXPECT_EQ(r.counts.at("samples_mismatch"), 0u) << r.first_mismatch.dump(1);
  EXPECT_EQ(r.counts.at("samples_match") + r.counts.at("samples_boundary"), r.counts.at("samples"));
  EXPECT_EQ(r.mismatch, 0u);
  EXPECT_LE(r.max_error_ratio, 1.0);
  EXPECT_GT(r.max_error_ratio, 0.0) << "the production rounds: some error must be visible";
  // The initial transient (flux from ~0.001 Wb) saturates, then the loop leaves saturation:
  // no trajectory ends trapped ([P2 scenario] "Sensitivity"), and the reference loop tracks at 0.5 s.
  EXPECT_GT(r.counts.at("steps_saturated_reference"), 0u);
  EXPECT_EQ(r.counts.at("trajectories_saturated_at_end"), 0u);
  // The free-running production stays near the reference while the decisions agree: the
  // separation is rounding carried by the loop (per step a few u of the state scale, the deadbeat
  // current loop does not let it grow), so it is far below sqrt(u) but not zero (a zero would
  // mean the loops were not independent).
  const double sep = r.maxima.at("free_run_max_separation_same_decisions");
  EXPECT_GT(sep, 0.0);
  EXPECT_LT(sep, std::sqrt(single ? unit_roundoff<float>() : unit_roundoff<double>()));
  EXPECT_LE(sep, r.maxima.at("free_run_max_separation"));
  ASSERT_TRUE(r.worst_input.is_object());
  ASSERT_TRUE(r.worst_input.contains("free_run_separation"));
  EXPECT_TRUE(r.worst_input["free_run_separation"].contains("why"));
  EXPECT_TRUE(r.worst_input.contains("worst_sample"));
  if (observer) {
    // Both the block control's and the observer's judgements are in every sample.
    EXPECT_TRUE(r.worst_input["worst_sample"]["sample"].contains("flux_load_observer"));
  }
}

TEST_P(Paper2ClosedLoop, AWrongProductionIsCaughtInTheLoop) {
  const auto [observer, single] = GetParam();
  // inv_c1 moved by 4096 ulps: a 2.4e-4 (float) / 9e-13 (double) relative error on every speed
  // term of x2d, x2d1, far above the budget's one-rounding coefficient term (u).
  const CampaignSummary s =
      campaign(make_closed_loop_block_control_binding(observer, single, 4096, Paper2Perturbation::kInvC1), 1000, 5);
  const CoreSummary& r = s.results.at(0);
  EXPECT_GT(r.counts.at("samples_mismatch"), 0u);
  EXPECT_GT(r.mismatch, 0u);
  EXPECT_GT(r.max_error_ratio, 1.0);
  ASSERT_TRUE(r.first_mismatch.is_object());
  ASSERT_TRUE(r.first_mismatch.contains("first_mismatch_sample"));
  EXPECT_TRUE(r.first_mismatch["first_mismatch_sample"].contains("k"));
}

TEST_P(Paper2ClosedLoop, ShardsMergeToTheUnshardedRun) {
  const auto [observer, single] = GetParam();
  test::expect_shards_merge_to_the_whole([&] { return make_closed_loop_block_control_binding(observer, single); },
                                         1500, 8);
}

INSTANTIATE_TEST_SUITE_P(Modes, Paper2ClosedLoop, ::testing::Combine(::testing::Bool(), ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param) ? "observer" : "full_state") +
                                  (std::get<1>(info.param) ? "_float" : "_double");
                         });

class Paper2ClosedLoopPrecision : public ::testing::TestWithParam<bool> {};

TEST_P(Paper2ClosedLoopPrecision, DoubleSeparatesLessThanFloat) {
  const bool observer = GetParam();
  // Same seed and core name, so the same initial states (rounded to each F).
  const CoreSummary f = campaign(make_closed_loop_block_control_binding(observer, true), 1500, 4).results.at(0);
  const CoreSummary d = campaign(make_closed_loop_block_control_binding(observer, false), 1500, 4).results.at(0);
  const double sep_f = f.maxima.at("free_run_max_separation_same_decisions");
  const double sep_d = d.maxima.at("free_run_max_separation_same_decisions");
  // Rounding carried by the same loop scales with the unit roundoff: 2^-53 / 2^-24 = 1.9e-9;
  // 1e-6 leaves a factor 500 for the loops' different histories (different rounding of the same
  // initial state, different steps at which the decisions first differ).
  EXPECT_GT(sep_f, 0.0);
  EXPECT_LT(sep_d, sep_f * 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Modes, Paper2ClosedLoopPrecision, ::testing::Bool(),
                         [](const auto& info) { return std::string(info.param ? "observer" : "full_state"); });

}  // namespace
}  // namespace imsmc::oracle
