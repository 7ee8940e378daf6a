// Differential campaigns of the PR-sector cores (oracle/src/diff/diff_pr_sector.cc): the production
// passes against the reference with the derived tolerances, boundary samples are recognised, and
// a deliberately wrong production (gains moved by 4096 ulps, a 1e-12 / 2.4e-4 relative error in
// double / float) is caught. Inputs are generated; expectations are properties, not pasted values.
#include <gtest/gtest.h>

#include "campaign_util.hpp"
#include "diff/fault_injection.hpp"  // the deliberately wrong productions
#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::oracle {
namespace {

using test::campaign;

class SectorCampaign : public test::SectorLawAndScalar {};

TEST_P(SectorCampaign, ProductionMatchesTheReference) {
  auto b = discrete() ? make_pr_sector_discrete_binding(single()) : make_pr_sector_continuous_binding(single());
  const CampaignSummary s = campaign(std::move(b), 6000, 11);
  const CoreSummary& r = s.results.at(0);
  EXPECT_EQ(r.mismatch, 0u) << r.first_mismatch.dump(1);
  EXPECT_GT(r.match, 3000u);
  EXPECT_GT(r.boundary, 0u) << "the generator targets the sector edges; some must be within rounding";
  EXPECT_LE(r.max_error_ratio, 1.0);
  EXPECT_GT(r.max_error_ratio, 0.0);
}

TEST_P(SectorCampaign, AWrongProductionIsCaught) {
  auto b = discrete() ? make_pr_sector_discrete_binding(single(), 4096) : make_pr_sector_continuous_binding(single(), 4096);
  const CampaignSummary s = campaign(std::move(b), 600, 12);
  const CoreSummary& r = s.results.at(0);
  EXPECT_GT(r.mismatch, 0u);
  ASSERT_TRUE(r.first_mismatch.is_object());
  EXPECT_TRUE(r.first_mismatch.contains("x"));
  EXPECT_TRUE(r.first_mismatch.contains("outputs"));
  EXPECT_GT(r.max_error_ratio, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Cores, SectorCampaign, SectorCampaign::all(), SectorCampaign::name);

}  // namespace
}  // namespace imsmc::oracle
