// Helpers of the campaign tests: run one binding, and check that shards merge to the whole.
#ifndef IMSMC_TESTS_ORACLE_CAMPAIGN_UTIL_HPP
#define IMSMC_TESTS_ORACLE_CAMPAIGN_UTIL_HPP

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::test {

/// A campaign of one binding on two threads.
inline oracle::CampaignSummary campaign(std::unique_ptr<oracle::CoreBinding> b, std::uint64_t cases,
                                        std::uint64_t seed,
                                        oracle::Shard shard = {}) {
  std::vector<std::unique_ptr<oracle::CoreBinding>> list;
  list.push_back(std::move(b));
  return oracle::run_campaign(list, "all", cases, seed, shard, 2, {});
}

/// `shards` shard summaries, each round-tripped through JSON as jobs on other machines would
/// hand them over, merge to exactly the unsharded summary (all but the shard list).
inline void expect_shards_merge_to_the_whole(const std::function<std::unique_ptr<oracle::CoreBinding>()>& make,
                                             std::uint64_t cases, std::uint64_t seed, std::uint64_t shards = 3) {
  const oracle::Json whole = campaign(make(), cases, seed).to_json();
  std::vector<oracle::CampaignSummary> parts;
  for (std::uint64_t k = 0; k < shards; ++k) {
    parts.push_back(oracle::CampaignSummary::from_json(campaign(make(), cases, seed, oracle::Shard{k, shards}).to_json(), "p"));
  }
  oracle::Json merged = oracle::merge_summaries(parts).to_json();
  EXPECT_EQ(merged["shards"].size(), shards);
  merged.erase("shards");
  oracle::Json expected = whole;
  expected.erase("shards");
  EXPECT_EQ(merged.dump(), expected.dump());
}

/// The tests run once per PR-sector law and scalar: GetParam() is (discrete, single precision),
/// read through discrete() and single(); instances are named "discrete_float", "continuous_double", ...
class SectorLawAndScalar : public ::testing::TestWithParam<std::tuple<bool, bool>> {
 protected:
  bool discrete() const { return std::get<0>(GetParam()); }
  bool single() const { return std::get<1>(GetParam()); }

 public:
  /// The four parameters, for INSTANTIATE_TEST_SUITE_P.
  static auto all() { return ::testing::Combine(::testing::Bool(), ::testing::Bool()); }
  /// The instance name of a parameter.
  static std::string name(const ::testing::TestParamInfo<std::tuple<bool, bool>>& info) {
    return std::string(std::get<0>(info.param) ? "discrete" : "continuous") +
           (std::get<1>(info.param) ? "_float" : "_double");
  }
};

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_ORACLE_CAMPAIGN_UTIL_HPP
