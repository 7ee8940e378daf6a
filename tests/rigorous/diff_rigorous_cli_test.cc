// diff --rigorous and the budget campaign through the real binary (docs/rigorous.md, "Proved
// verdicts: diff --rigorous", "The budget campaign"): a campaign of all cores is all proved
// matches but for samples the plain judgement calls boundary samples, its plain part is the
// plain campaign's; shards merge to the unsharded summary and never with a plain campaign's;
// hostile options exit 2 naming the option.
#include <gtest/gtest.h>

#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"

namespace {

using imsmc::oracle::Json;
using imsmc::test::CommandResult;
using imsmc::test::read_text;
using imsmc::test::run_imsmc;
using Args = std::vector<std::string>;

const Args kRun = {"diff", "--cases", "300", "--seed", "11", "--threads", "2"};

Args with(Args base, const Args& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// A summary with its --rigorous members removed.
Json plain_part(Json s) {
  s.erase("rigorous");
  s.erase("budgets");
  for (Json& r : s["results"]) r.erase("rigorous");
  return s;
}

TEST(DiffRigorousCli, AllCoresAreProvedButBoundarySamplesAndThePlainPartIsUnchanged) {
  const CommandResult plain = run_imsmc(kRun);
  const CommandResult proved = run_imsmc(with(kRun, {"--rigorous"}));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(proved.exit_code, 0) << proved.err;
  const Json s = Json::parse(proved.out);
  EXPECT_EQ(s["rigorous"], true);
  EXPECT_EQ(plain_part(s), Json::parse(plain.out)) << "--rigorous changed the plain judgement";
  int enclosed = 0;
  for (const Json& r : s["results"]) {
    const std::string name = r["core"].get<std::string>() + " " + r["scalar"].get<std::string>();
    if (name.rfind("closed_loop/", 0) == 0) {
      EXPECT_EQ(r["rigorous"], "not_enclosed") << name;
      continue;
    }
    ++enclosed;
    const Json& p = r["rigorous"];
    EXPECT_EQ(p["proved_mismatch"], 0) << name;
    EXPECT_EQ(p["proved_match"].get<std::uint64_t>() + p["undecided"].get<std::uint64_t>(), r["cases_run"]) << name;
    // Every undecided sample is one whose decision margin lies within its rounding sensitivity
    // (the plain boundary), where the production took the other branch than the exact law.
    EXPECT_EQ(p["undecided"], p["undecided_at_boundary"]) << name;
    EXPECT_LE(p["undecided"].get<std::uint64_t>(), r["boundary"].get<std::uint64_t>()) << name;
    EXPECT_EQ(p["budget_exceeded"], 0) << name;
    EXPECT_GT(p["max_budget_ratio"].get<double>(), 0.0) << name;
    EXPECT_LE(p["max_budget_ratio"].get<double>(), 1.0) << name;
    EXPECT_TRUE(p.contains("worst_case")) << name;
  }
  EXPECT_EQ(enclosed, 10);
}

TEST(DiffRigorousCli, ShardsMergeToTheUnshardedSummaryAndNotWithAPlainOne) {
  imsmc::test::TempDir dir("diff_rigorous_shards");
  const Args run = {"diff", "--law", "block_control", "--cases", "120", "--seed", "3", "--threads", "1", "--rigorous"};
  const CommandResult whole = run_imsmc(run);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  Args merge = {"diff", "--merge"};
  for (int k = 0; k < 3; ++k) {
    const std::string path = dir.dir + "/s" + std::to_string(k) + ".json";
    const CommandResult part = run_imsmc(with(run, {"--shard", std::to_string(k) + "/3", "--out", path}));
    ASSERT_EQ(part.exit_code, 0) << part.err;
    merge.push_back(path);
  }
  const CommandResult merged = run_imsmc(merge);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  Json a = Json::parse(whole.out), b = Json::parse(merged.out);
  a.erase("shards");
  b.erase("shards");
  EXPECT_EQ(a, b);

  const std::string plain = dir.dir + "/plain.json";
  const Args plain_run = {"diff", "--law", "block_control", "--cases", "120", "--seed", "3", "--threads", "1",
                          "--shard", "2/3", "--out", plain};
  ASSERT_EQ(run_imsmc(plain_run).exit_code, 0);
  const CommandResult mixed = run_imsmc({"diff", "--merge", merge[2], merge[3], plain});
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("a plain campaign"), std::string::npos) << mixed.err;
  EXPECT_NE(mixed.err.find("a --rigorous campaign"), std::string::npos) << mixed.err;
  EXPECT_EQ(mixed.out.find("\"results\""), std::string::npos) << "no summary on a refused merge";
}

TEST(DiffRigorousCli, TheBudgetCampaignHoldsAndListsTheEnclosedCores) {
  const CommandResult r = run_imsmc({"diff", "--rigorous", "--budgets", "--cases", "200", "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json s = Json::parse(r.out);
  EXPECT_EQ(s["budgets"]["holds"], true);
  ASSERT_EQ(s["budgets"]["per_core"].size(), 10u);
  ASSERT_EQ(s["results"].size(), 10u) << "the budget campaign runs the enclosed one-step bindings only";
  for (const Json& row : s["budgets"]["per_core"]) {
    EXPECT_LE(row["max_budget_ratio"].get<double>(), 1.0) << row.dump();
    EXPECT_EQ(row["budget_exceeded"], 0) << row.dump();
  }
}

TEST(DiffRigorousCli, HostileOptionsExit2NamingTheOption) {
  struct Case {
    Args args;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"diff", "--rigorous=maybe", "--cases", "1"}, "--rigorous"},
      {{"diff", "--budgets", "--cases", "1"}, "--budgets"},
      {{"diff", "--rigorous", "--budgets", "--law", "closed_loop/block_control", "--cases", "1"}, "--law"},
      {{"diff", "--rigorous", "--merge", "a.json"}, "--rigorous"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_imsmc(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("\"results\""), std::string::npos) << "no summary on a usage error";
  }
}

}  // namespace
