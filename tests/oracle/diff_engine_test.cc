// The campaign driver (oracle/diff.hpp) with a toy binding whose verdicts are a known function of
// the case index: counts, sharding, merging and thread-count independence can then be checked
// against closed-form expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/run_command.hpp"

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

TEST(DiffEngine, ShardSizesPartitionTheCases) {
  for (const std::uint64_t n : {0u, 1u, 7u, 200u, 1001u}) {
    for (const std::uint64_t k : {std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{3}, std::uint64_t{16}, kMaxShards}) {
      std::uint64_t sum = 0;
      for (std::uint64_t i = 0; i < k; ++i) sum += shard_size(n, Shard{i, k});
      EXPECT_EQ(sum, n) << n << " cases in " << k << " shards";
      EXPECT_EQ(shard_size(n, Shard{0, k}), (n + k - 1) / k);
    }
  }
  EXPECT_THROW(parse_shard("0/1000001"), InputError);
  EXPECT_EQ(parse_shard("999999/1000000").index, 999999u);
}

CampaignSummary toy_shard(std::uint64_t k, std::uint64_t seed = 5, std::uint64_t cases = 100, const std::string& law = "all") {
  return run_campaign(toy(), law, cases, seed, Shard{k, 4}, 1, {});
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.code() + " " + e.field() + ": " + e.message();
  }
  return "accepted";
}

TEST(DiffEngine, MergeNeedsACompleteDisjointShardSetOfOneCampaign) {
  const std::vector<std::string> names{"a.json", "b.json", "c.json", "d.json"};
  const std::vector<CampaignSummary> three{toy_shard(0), toy_shard(1), toy_shard(3)};
  EXPECT_EQ(error_of([&] { merge_summaries(three, names); }),
            "incomplete_shards --merge: shards 2 of 4 are missing; give their files, or --allow-partial to merge the others");
  const CampaignSummary partial = merge_summaries(three, names, true);
  EXPECT_EQ(partial.missing_shards, std::vector<std::uint64_t>{2});
  EXPECT_EQ(partial.to_json()["partial"], true);
  EXPECT_EQ(partial.results[0].cases_run, 100u - shard_size(100, Shard{2, 4}));
  EXPECT_EQ(partial.results[0].cases_run, partial.results[0].match + partial.results[0].boundary + partial.results[0].mismatch);

  CampaignSummary other_version = toy_shard(1);
  other_version.tool_version = "0.0.0-other";
  EXPECT_NE(error_of([&] { merge_summaries({toy_shard(0), other_version}, names, true); })
                .find("incompatible_summaries b.json: tool_version 0.0.0-other differs from"),
            std::string::npos);
  EXPECT_NE(error_of([&] { merge_summaries({toy_shard(0), toy_shard(1, 5, 100, "toy")}, names, true); })
                .find("b.json: law toy differs from all in a.json"),
            std::string::npos);
  EXPECT_NE(error_of([&] { merge_summaries({toy_shard(0), toy_shard(1, 5, 99)}, names, true); }).find("b.json: cases 99"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { merge_summaries({toy_shard(0), toy_shard(1), toy_shard(1)}, names, true); }),
            "duplicate_shard c.json: shard 1/4 is also in b.json: shards must be disjoint");
  CampaignSummary other_count = run_campaign(toy(), "all", 100, 5, Shard{1, 3}, 1, {});
  EXPECT_NE(error_of([&] { merge_summaries({toy_shard(0), other_count}, names, true); }).find("b.json: shard count 3 differs"),
            std::string::npos);
}

TEST(DiffEngine, SummaryRoundTripsThroughAFileAndThroughTheExactParser) {
  const CampaignSummary s = run_campaign(toy(), "all", 300, 3, Shard{1, 3}, 1, {});
  const std::string text = s.to_json().dump(2);
  const std::string dir = imsmc::test::make_temp_dir("summary");
  imsmc::test::write_text(dir + "/s.json", text);
  EXPECT_EQ(CampaignSummary::from_json(read_summary_file(dir + "/s.json"), "s.json").to_json().dump(2), text);
  // The exact parser hands floats over as strings holding their lexeme.
  const CampaignSummary e = CampaignSummary::from_json(parse_json_exact(text), "exact");
  ASSERT_EQ(e.results.size(), 1u);
  EXPECT_EQ(e.results[0].max_error_ulps, s.results[0].max_error_ulps);
  EXPECT_EQ(e.results[0].worst_index, s.results[0].worst_index);
  EXPECT_EQ(e.results[0].match, s.results[0].match);

  imsmc::test::write_text(dir + "/dup.json", R"({"format": "x", "format": "y"})");
  EXPECT_EQ(error_of([&] { read_summary_file(dir + "/dup.json"); }),
            "duplicate_key " + dir + "/dup.json: key \"format\" appears twice in one object");
  imsmc::test::write_text(dir + "/cut.json", text.substr(0, 40));
  EXPECT_NE(error_of([&] { read_summary_file(dir + "/cut.json"); }).find("invalid_json " + dir + "/cut.json: malformed JSON at byte "), std::string::npos);
  EXPECT_NE(error_of([&] { read_summary_file(dir + "/none.json"); }).find("io_error"), std::string::npos);
  std::filesystem::remove_all(dir);
}

class InfiniteErrorBinding : public ToyBinding {
 public:
  SampleVerdict run_case(std::uint64_t, std::uint64_t) const override {
    SampleVerdict v;
    v.verdict = Verdict::kMismatch;
    v.max_error_ulps = v.max_error_ratio = std::numeric_limits<double>::infinity();
    return v;
  }
};

TEST(DiffEngine, NonFiniteErrorsSurviveTheRoundTrip) {
  std::vector<std::unique_ptr<CoreBinding>> b;
  b.push_back(std::make_unique<InfiniteErrorBinding>());
  const Json j = run_campaign(b, "all", 3, 1, Shard{}, 1, {}).to_json();
  EXPECT_EQ(j["results"][0]["max_error_ulps"], "inf");  // JSON has no infinity; null would lose it
  const CampaignSummary back = CampaignSummary::from_json(parse_json_exact(j.dump()), "j");
  EXPECT_TRUE(std::isinf(back.results[0].max_error_ulps));
  EXPECT_TRUE(std::isinf(back.results[0].max_error_ratio));
}

TEST(DiffEngine, SummaryMembersAreCheckedNamingSourceAndMember) {
  const Json good = run_campaign(toy(), "all", 50, 1, Shard{}, 1, {}).to_json();
  auto error_with = [&](const std::function<void(Json&)>& spoil) {
    Json bad = good;
    spoil(bad);
    return error_of([&] { CampaignSummary::from_json(bad, "f.json"); });
  };
  EXPECT_EQ(error_with([](Json& j) { j["results"][0]["boundary"] = -1; }),
            "wrong_type f.json: results[0].boundary: expected an unsigned integer, got number -1");
  EXPECT_EQ(error_with([](Json& j) { j.erase("seed"); }), "missing_field f.json: seed: missing");
  EXPECT_EQ(error_with([](Json& j) { j["results"][0]["extra"] = 1; }),
            "unknown_field f.json: results[0].extra: not a member of a diff summary");
  EXPECT_EQ(error_with([](Json& j) { j["results"][0]["match"] = j["results"][0]["match"].get<std::uint64_t>() + 1; }),
            "inconsistent_summary f.json: results[0]: match + boundary + mismatch = 51 differs from cases_run = 50");
  EXPECT_EQ(error_with([](Json& j) {
              j["results"][0]["match"] = j["results"][0]["match"].get<std::uint64_t>() + 1;
              j["results"][0]["cases_run"] = 51;
            }),
            "inconsistent_summary f.json: results[0].cases_run: 51, but its shards of a 50-case campaign hold 50 cases");
  EXPECT_EQ(error_with([](Json& j) { j["shards"][0] = "0/0"; }).substr(0, 31), "wrong_type f.json: shards[0]: e");
  EXPECT_EQ(error_with([](Json& j) { j["partial"] = true; }),
            "inconsistent_summary f.json: partial: must be true exactly when missing_shards is not empty");
  EXPECT_EQ(error_with([](Json& j) { j.erase("format"); }),
            "not_a_summary f.json: not an imsmc diff summary (no \"format\": \"imsmc diff summary\")");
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
