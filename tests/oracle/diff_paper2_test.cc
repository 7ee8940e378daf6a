// Differential campaigns of the paper-2 cores (oracle/src/diff/diff_paper2.cc): the production block
// control (both modes), flux/load observer and discrete motor pass against the Float128 reference
// with the running-error tolerances of oracle/paper2_budget.hpp, and a deliberately wrong
// production (one coefficient moved by 4096 ulps: a 9e-13 / 2.4e-4 relative error in double /
// float, far above the budgets' few-ulp coefficient terms) is caught. Inputs are generated;
// expectations are properties, not pasted values.
#include <gtest/gtest.h>

#include "campaign_util.hpp"
#include "imsmc/oracle/diff/diff_paper2.hpp"

namespace imsmc::oracle {
namespace {

using test::campaign;

enum class Core { kBlockControl, kObserver, kMotor };

std::unique_ptr<CoreBinding> make(Core core, bool single, int perturb = 0) {
  switch (core) {
    case Core::kBlockControl: return make_block_control_binding(single, perturb, Paper2Perturbation::kInvC1);
    case Core::kObserver: return make_flux_load_observer_binding(single, perturb, Paper2Perturbation::kC1);
    case Core::kMotor: break;
  }
  return make_motor_discrete_binding(single, perturb, Paper2Perturbation::kC1);
}

class Paper2Campaign : public ::testing::TestWithParam<std::tuple<Core, bool>> {};

TEST_P(Paper2Campaign, ProductionMatchesTheReference) {
  const auto [core, single] = GetParam();
  const CampaignSummary s = campaign(make(core, single), 3000, 21);
  const CoreSummary& r = s.results.at(0);
  EXPECT_EQ(r.mismatch, 0u) << r.first_mismatch.dump(1);
  RecordProperty("match", static_cast<int>(r.match));
  RecordProperty("boundary", static_cast<int>(r.boundary));
  RecordProperty("max_error_ulps", std::to_string(r.max_error_ulps));
  RecordProperty("max_error_ratio", std::to_string(r.max_error_ratio));
  EXPECT_GT(r.match, 2000u);
  EXPECT_LE(r.max_error_ratio, 1.0);
  EXPECT_GT(r.max_error_ratio, 0.0) << "the production rounds: some error must be visible";
  if (core != Core::kBlockControl) {
    EXPECT_EQ(r.boundary, 0u) << "no decisions in this core";
  }
}

TEST_P(Paper2Campaign, AWrongProductionIsCaught) {
  const auto [core, single] = GetParam();
  const CampaignSummary s = campaign(make(core, single, 4096), 400, 22);
  const CoreSummary& r = s.results.at(0);
  EXPECT_GT(r.mismatch, 0u);
  ASSERT_TRUE(r.first_mismatch.is_object());
  EXPECT_TRUE(r.first_mismatch.contains("outputs"));
  EXPECT_GT(r.max_error_ratio, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Cores, Paper2Campaign,
                         ::testing::Combine(::testing::Values(Core::kBlockControl, Core::kObserver, Core::kMotor),
                                            ::testing::Bool()),
                         [](const auto& info) {
                           const Core c = std::get<0>(info.param);
                           return std::string(c == Core::kBlockControl ? "block_control"
                                              : c == Core::kObserver   ? "flux_load_observer"
                                                                       : "motor_discrete") +
                                  (std::get<1>(info.param) ? "_float" : "_double");
                         });

// The saturation generator reaches the boundary region: some samples have ||u_eq|| within a
// small fraction of u0 (their count is reported; a boundary verdict needs the margin within the
// rounding sensitivity, which the input rounding of omega_r[2] does not always reach).
TEST(Paper2Campaign, SaturationIsExercisedBothWays) {
  auto b = make_block_control_binding(false);
  std::uint64_t sat = 0, unsat = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const SampleVerdict v = b->run_case(5, i);
    const Json d = v.detail();
    (d.at("reference_saturated").get<bool>() ? sat : unsat)++;
  }
  EXPECT_GT(sat, 20u);
  EXPECT_GT(unsat, 20u);
}

}  // namespace
}  // namespace imsmc::oracle
