// The campaign driver (oracle/diff.hpp) with a toy binding whose verdicts are a known function of
// the case index: counts, sharding, merging and thread-count independence can then be checked
// against closed-form expectations.
#include <gtest/gtest.h>

#include "imsmc/oracle/diff.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

// Case i: mismatch when i % 7 == 3, boundary when i % 5 == 1 (and not a mismatch), else match;
// error (in ulps) = (i * 37) % 101, so the worst sample is known.
class ToyBinding : public CoreBinding {
 public:
  std::string core() const override { return "toy"; }
  std::string scalar() const override { return "double"; }
  SampleVerdict run_case(std::uint64_t seed, std::uint64_t i) const override {
    SampleVerdict v;
    v.verdict = i % 7 == 3 ? Verdict::kMismatch : (i % 5 == 1 ? Verdict::kBoundary : Verdict::kMatch);
    v.max_error_ulps = static_cast<double>((i * 37) % 101);
    v.detail = [seed, i] { return Json{{"x", CaseRng(seed, "toy", i).uniform(-1, 1)}}; };
    return v;
  }
};

std::vector<std::unique_ptr<CoreBinding>> toy() {
  std::vector<std::unique_ptr<CoreBinding>> b;
  b.push_back(std::make_unique<ToyBinding>());
  return b;
}

TEST(DiffEngine, CountsFollowTheVerdictFunction) {
  const std::uint64_t n = 1000;
  const CampaignSummary s = run_campaign(toy(), "all", n, 9, Shard{0, 1}, 2, {});
  std::uint64_t mismatch = 0, boundary = 0;
  double worst = 0;
  std::uint64_t worst_i = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (i % 7 == 3) {
      ++mismatch;
    } else if (i % 5 == 1) {
      ++boundary;
      continue;  // boundary samples do not compete for the worst error
    }
    const double e = static_cast<double>((i * 37) % 101);
    if (e > worst) worst = e, worst_i = i;
  }
  ASSERT_EQ(s.results.size(), 1u);
  EXPECT_EQ(s.results[0].mismatch, mismatch);
  EXPECT_EQ(s.results[0].boundary, boundary);
  EXPECT_EQ(s.results[0].match, n - mismatch - boundary);
  EXPECT_EQ(s.results[0].max_error_ulps, worst);
  EXPECT_EQ(s.results[0].worst_index, worst_i);
  EXPECT_EQ(s.results[0].first_mismatch_index, 3u);
  EXPECT_TRUE(s.any_mismatch());
}

TEST(DiffEngine, ThreadCountDoesNotChangeTheSummary) {
  const Json one = run_campaign(toy(), "toy", 500, 4, Shard{0, 1}, 1, {}).to_json();
  const Json three = run_campaign(toy(), "toy", 500, 4, Shard{0, 1}, 3, {}).to_json();
  EXPECT_EQ(one, three);
}

TEST(DiffEngine, MergedShardsEqualTheUnshardedRun) {
  const Json whole = run_campaign(toy(), "all", 777, 5, Shard{0, 1}, 2, {}).to_json();
  std::vector<CampaignSummary> parts;
  for (std::uint64_t k = 0; k < 4; ++k) {
    // Round-trip through JSON, as shards on different machines would.
    parts.push_back(CampaignSummary::from_json(run_campaign(toy(), "all", 777, 5, Shard{k, 4}, 1, {}).to_json(), "p"));
  }
  Json merged = merge_summaries(parts).to_json();
  EXPECT_EQ(merged["results"], whole["results"]);
  EXPECT_EQ(merged["shards"].size(), 4u);
}

TEST(DiffEngine, BadShardsAndMergesAreInputErrors) {
  for (const char* s : {"1/1", "x/2", "1", "2/0", "-1/3", "1/3x"}) EXPECT_THROW(parse_shard(s), InputError) << s;
  EXPECT_EQ(parse_shard("2/5").index, 2u);
  const CampaignSummary a = run_campaign(toy(), "all", 10, 1, Shard{0, 2}, 1, {});
  const CampaignSummary b = run_campaign(toy(), "all", 10, 2, Shard{1, 2}, 1, {});
  EXPECT_THROW(merge_summaries({a, b}), InputError) << "different seeds";
  EXPECT_THROW(merge_summaries({a, a}), InputError) << "the same shard twice";
  EXPECT_THROW(run_campaign(toy(), "nope", 10, 1, Shard{}, 1, {}), InputError);
}

TEST(DiffEngine, CaseGeneratorIsReproducibleAndSeedSensitive) {
  EXPECT_EQ(CaseRng(1, "a", 5).next(), CaseRng(1, "a", 5).next());
  EXPECT_NE(CaseRng(1, "a", 5).next(), CaseRng(2, "a", 5).next());
  EXPECT_NE(CaseRng(1, "a", 5).next(), CaseRng(1, "b", 5).next());
  EXPECT_NE(CaseRng(1, "a", 5).next(), CaseRng(1, "a", 6).next());
  CaseRng r(3, "a", 0);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform(-2, 3);
    ASSERT_GE(u, -2);
    ASSERT_LE(u, 3);
  }
}

}  // namespace
}  // namespace imsmc::oracle
