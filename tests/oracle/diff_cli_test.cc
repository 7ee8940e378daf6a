// Sharded campaigns through the real binary: shard processes running at once, merged from the
// files they wrote, must give the unsharded run byte for byte except the shard list; shard sets
// that are incomplete, overlapping or of another campaign are refused naming the file; bad
// options fail at once with one stderr line. Also the docs' GNU parallel recipe and the Slurm
// script, run here with the shards simulated on this host.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <tuple>

#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using imsmc::oracle::Json;
using imsmc::test::CommandResult;
using imsmc::test::read_text;
using imsmc::test::run_imsmc;
using imsmc::test::run_program;
using Args = std::vector<std::string>;

// One law, 200 cases: a fraction of a second per run, and 50 cases per shard.
const Args kCampaign = {"--law", "pr_sector_discrete", "--cases", "200", "--seed", "7", "--threads", "1"};

Args with(Args base, const Args& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// The summary text without its "shards" member: the one part in which a run and the merge of
// its shards differ. Fails the test if there was no shard list to remove.
std::string without_shard_list(const std::string& text) {
  const std::string key = "\n  \"shards\": [";
  const auto begin = text.find(key);
  const auto end = begin == std::string::npos ? begin : text.find(']', begin);
  if (end == std::string::npos) {
    ADD_FAILURE() << "no shard list in\n" << text.substr(0, 300);
    return text;
  }
  return text.substr(0, begin) + text.substr(text[end + 1] == ',' ? end + 2 : end + 1);
}

// The first ```sh block of `markdown` that contains `needle`, or "".
std::string sh_block_with(const std::string& markdown, const std::string& needle) {
  std::size_t pos = 0;
  while ((pos = markdown.find("\n```sh\n", pos)) != std::string::npos) {
    const std::size_t body = pos + 7, end = markdown.find("\n```", body);
    if (end == std::string::npos) return "";
    const std::string block = markdown.substr(body, end + 1 - body);
    if (block.find(needle) != std::string::npos) return block;
    pos = end + 4;
  }
  return "";
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// Exit 2 with the error object on stdout and one line on stderr naming `what`.
void expect_one_line_error(const CommandResult& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << "stderr does not name " << what << ": " << r.err;
  EXPECT_TRUE(Json::parse(r.out).contains("error")) << r.out;
}

CommandResult run_bash(const std::string& script) { return run_program("/bin/bash", {"-euo", "pipefail", "-c", script}); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Four shards of kCampaign run as concurrent processes, and the unsharded run, once per suite.
class DiffCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = imsmc::test::make_temp_dir("diff-cli");
    std::vector<std::future<CommandResult>> shards;
    for (int k = 0; k < 4; ++k) {
      shards.push_back(std::async(std::launch::async, [k] {
        return run_imsmc(with(Args{"diff"}, with(kCampaign, {"--shard", std::to_string(k) + "/4", "--out", shard(k)})));
      }));
    }
    whole_run_ = run_imsmc(with(Args{"diff"}, with(kCampaign, {"--out", dir_ + "/whole.json"})));
    for (auto& s : shards) shard_runs_.push_back(s.get());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string shard(int k) { return dir_ + "/shard" + std::to_string(k) + ".json"; }
  static CommandResult merge(const Args& files) { return run_imsmc(with(Args{"diff", "--merge"}, files)); }
  // Shard 1/4 of a campaign that differs from kCampaign by `change` (option, value).
  static std::string foreign_shard(const std::string& name, const std::string& option, const std::string& value) {
    Args args = kCampaign;
    *(std::find(args.begin(), args.end(), option) + 1) = value;
    const std::string path = dir_ + "/" + name;
    const CommandResult r = run_imsmc(with(Args{"diff"}, with(args, {"--shard", "1/4", "--out", path})));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return path;
  }

  static inline std::string dir_;
  static inline CommandResult whole_run_;
  static inline std::vector<CommandResult> shard_runs_;
};

TEST_F(DiffCli, ConcurrentShardsMergeToTheUnshardedRun) {
  ASSERT_EQ(whole_run_.exit_code, 0) << whole_run_.err;
  for (const CommandResult& r : shard_runs_) ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string merged_path = dir_ + "/merged.json";
  const CommandResult m = merge({shard(2), shard(0), shard(3), shard(1), "--out", merged_path});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const std::string merged = read_text(merged_path), whole = read_text(dir_ + "/whole.json");
  EXPECT_EQ(m.out, merged);
  EXPECT_EQ(whole_run_.out, whole);
  EXPECT_EQ(without_shard_list(merged), without_shard_list(whole));
  const Json mj = Json::parse(merged), wj = Json::parse(whole);
  EXPECT_EQ(mj["shards"], Json::parse(R"(["0/4", "1/4", "2/4", "3/4"])"));
  EXPECT_EQ(wj["shards"], Json::parse(R"(["0/1"])"));
  // Independently of the unsharded run: every one of the 200 cases of each scalar has one verdict.
  ASSERT_EQ(mj["results"].size(), 2u);
  for (const Json& r : mj["results"]) {
    EXPECT_EQ(r["match"].get<std::uint64_t>() + r["boundary"].get<std::uint64_t>() + r["mismatch"].get<std::uint64_t>(), 200u);
    EXPECT_EQ(r["cases_run"], 200);
  }
}

TEST_F(DiffCli, MergeReadsTheExactParsersFormToo) {
  // The same shard with every float turned into a string holding its lexeme.
  const std::string exact = dir_ + "/shard0-exact.json";
  imsmc::test::write_text(exact, imsmc::oracle::read_json_file(shard(0)).dump(2));
  ASSERT_NE(read_text(exact), read_text(shard(0)));
  const CommandResult a = merge({exact, shard(1), shard(2), shard(3)});
  const CommandResult b = merge({shard(0), shard(1), shard(2), shard(3)});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Json ja = Json::parse(a.out), jb = Json::parse(b.out);
  for (std::size_t i = 0; i < jb["results"].size(); ++i) {
    for (const char* key : {"match", "boundary", "mismatch", "max_error_ulps", "worst_case", "cases_run"}) {
      EXPECT_EQ(ja["results"][i][key], jb["results"][i][key]) << key;
    }
  }
}

TEST_F(DiffCli, MissingShardIsRefusedUnlessPartialIsAllowed) {
  const CommandResult refused = merge({shard(0), shard(1), shard(3)});
  expect_one_line_error(refused, "shards 2 of 4 are missing");
  const CommandResult two_missing = merge({shard(3), shard(0)});
  expect_one_line_error(two_missing, "shards 1, 2 of 4 are missing");

  const CommandResult partial = merge({shard(0), shard(1), shard(3), "--allow-partial"});
  ASSERT_EQ(partial.exit_code, 0) << partial.err;
  EXPECT_NE(partial.err.find("partial merge: 1 of 4 shards missing"), std::string::npos) << partial.err;
  const Json j = Json::parse(partial.out);
  EXPECT_EQ(j["partial"], true);
  EXPECT_EQ(j["missing_shards"], Json::parse("[2]"));
  std::uint64_t expected = 0;
  for (int k : {0, 1, 3}) expected += Json::parse(read_text(shard(k)))["results"][0]["cases_run"].get<std::uint64_t>();
  EXPECT_EQ(j["results"][0]["cases_run"], expected);
  // The partial summary plus the missing shard is the whole campaign again.
  const std::string partial_path = dir_ + "/partial.json";
  imsmc::test::write_text(partial_path, partial.out);
  const CommandResult completed = merge({partial_path, shard(2)});
  ASSERT_EQ(completed.exit_code, 0) << completed.err;
  EXPECT_EQ(without_shard_list(completed.out), without_shard_list(read_text(dir_ + "/whole.json")));
}

TEST_F(DiffCli, DuplicateShardIsRefusedNamingTheFile) {
  const std::string copy = dir_ + "/shard1-copy.json";
  fs::copy_file(shard(1), copy, fs::copy_options::overwrite_existing);
  const CommandResult r = merge({shard(0), shard(1), shard(2), shard(3), copy});
  expect_one_line_error(r, copy + ": shard 1/4 is also in " + shard(1));
  EXPECT_EQ(Json::parse(r.out)["error"]["code"], "duplicate_shard");
}

TEST_F(DiffCli, ShardsOfAnotherCampaignAreRefusedNamingTheFile) {
  const std::vector<std::tuple<std::string, std::string, std::string>> changes = {
      {"--seed", "8", "seed 8 differs from 7"},
      {"--cases", "100", "cases 100 differs from 200"},
      {"--law", "pr_sector_continuous", "law pr_sector_continuous differs from pr_sector_discrete"}};
  for (const auto& [option, value, field] : changes) {
    const std::string other = foreign_shard("other" + option + ".json", option, value);
    const CommandResult r = merge({shard(0), other, shard(2), shard(3)});
    expect_one_line_error(r, other + ": " + field);
  }
  // Another tool version: the shard's file as that version would have written it.
  std::string text = read_text(shard(1));
  const std::string version = Json::parse(text)["tool_version"];
  text.replace(text.rfind("\"" + version + "\""), version.size() + 2, "\"0.0.0-other\"");
  const std::string other = dir_ + "/other-version.json";
  imsmc::test::write_text(other, text);
  expect_one_line_error(merge({shard(0), other, shard(2), shard(3)}), other + ": tool_version 0.0.0-other differs");
}

TEST_F(DiffCli, MalformedSummaryIsRefusedNamingFileAndField) {
  std::string text = read_text(shard(2));
  const std::size_t value = text.find("\"match\": ") + 9;
  text.replace(value, text.find_first_not_of("0123456789", value) - value, "\"many\"");
  const std::string bad = dir_ + "/bad.json";
  imsmc::test::write_text(bad, text);
  expect_one_line_error(merge({shard(0), shard(1), bad, shard(3)}), bad + ": results[0].match: expected an unsigned integer");
  imsmc::test::write_text(bad, R"({"cases": 1})");
  expect_one_line_error(merge({bad}), bad + ": not an imsmc diff summary");
}

// Each run below would take hours if it started: exit 2 within seconds shows nothing ran.
template <typename F>
double seconds_of(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST_F(DiffCli, OutOfRangeCasesAreRefusedAtOnce) {
  for (const std::string cases : {"18446744073709551616", "1000000000001", "0", "12x", "1e6"}) {
    CommandResult r;
    EXPECT_LT(seconds_of([&] { r = run_imsmc({"diff", "--law", "pr_sector_discrete", "--cases", cases}); }), 10.0);
    expect_one_line_error(r, "--cases: expected a number of cases per core from 1 to 10^12");
    EXPECT_LT(r.err.size(), 160u) << r.err;
    EXPECT_EQ(Json::parse(r.out)["error"]["field"], "--cases");
  }
  expect_one_line_error(run_imsmc({"diff", "--seed", "18446744073709551616"}), "--seed");
  expect_one_line_error(run_imsmc({"diff", "--threads", "100000"}), "--threads");
  expect_one_line_error(run_imsmc({"diff", "--shard", "4/4"}), "--shard");
}

TEST_F(DiffCli, OutputIntoAMissingDirectoryIsRefusedBeforeAnyWork) {
  const std::string missing = dir_ + "/no-such-dir";
  CommandResult r;
  const double s = seconds_of([&] {
    r = run_imsmc({"diff", "--law", "all", "--cases", "1000000000", "--out", missing + "/x.json"});
  });
  EXPECT_LT(s, 10.0);
  expect_one_line_error(r, missing + "/x.json: directory " + missing + " does not exist");
  EXPECT_EQ(r.err.find("cases per core"), std::string::npos) << "the run started: " << r.err;
  EXPECT_FALSE(fs::exists(missing));
  const CommandResult m = merge({shard(0), shard(1), shard(2), shard(3), "--out", missing + "/merged.json"});
  expect_one_line_error(m, "does not exist");
  EXPECT_FALSE(fs::exists(missing));
  expect_one_line_error(run_imsmc({"diff", "--cases", "1000000000", "--out", dir_}), "exists and is a directory");
}

TEST_F(DiffCli, UnknownLawIsOneStderrLine) {
  const CommandResult r = run_imsmc({"diff", "--law", "nope"});
  expect_one_line_error(r, "--law: unknown law or core \"nope\"");
  EXPECT_EQ(Json::parse(r.out)["error"]["field"], "--law");
}

TEST_F(DiffCli, MergeOptionsAreCheckedAgainstTheMode) {
  expect_one_line_error(merge({shard(0), shard(1), shard(2), shard(3), "--cases", "5"}), "--cases: applies to a campaign run");
  expect_one_line_error(run_imsmc({"diff", "--allow-partial", "--cases", "1"}), "--allow-partial: applies only to --merge");
}

// The ```sh block of docs/cli.md that runs `parallel`, exactly as written, in a scratch directory.
TEST_F(DiffCli, GnuParallelRecipeOfTheDocsMergesToTheUnshardedRun) {
  if (run_bash("command -v parallel >/dev/null").exit_code != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps installs it)";
  }
  const std::string doc = read_text(std::string(IMSMC_SOURCE_DIR) + "/docs/cli.md");
  const std::string recipe = sh_block_with(doc, "parallel imsmc diff");
  ASSERT_FALSE(recipe.empty()) << "no ```sh block with `parallel imsmc diff` in docs/cli.md";
  const std::string work = dir_ + "/parallel";
  fs::create_directories(work);
  const std::string bin = fs::path(IMSMC_EXE).parent_path().string();
  const CommandResult r = run_bash("export PATH=" + quoted(bin) + ":\"$PATH\"; cd " + quoted(work) + "\n" + recipe);
  ASSERT_EQ(r.exit_code, 0) << recipe << "\n" << r.err;
  // The unsharded run of the campaign the recipe's summary records.
  const Json merged = Json::parse(read_text(work + "/campaign.json"));
  EXPECT_GE(merged["shards"].size(), 2u);
  const CommandResult whole = run_imsmc({"diff", "--law", merged["law"].get<std::string>(), "--cases", std::to_string(merged["cases"].get<std::uint64_t>()),
                                         "--seed", std::to_string(merged["seed"].get<std::uint64_t>())});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(without_shard_list(read_text(work + "/campaign.json")), without_shard_list(whole.out));
}

// scripts/slurm-campaign.sbatch with the array simulated: tasks 0..3, then its merge mode.
TEST_F(DiffCli, SlurmScriptWithSimulatedArrayMergesToTheUnshardedRun) {
  const std::string work = dir_ + "/slurm";
  fs::create_directories(work);
  const std::string script = quoted(std::string(IMSMC_SOURCE_DIR) + "/scripts/slurm-campaign.sbatch");
  const CommandResult r = run_bash("cd " + quoted(work) + "\nexport IMSMC=" + quoted(IMSMC_EXE) +
                                   " IMSMC_LAW=pr_sector_discrete IMSMC_CASES=200 IMSMC_SEED=7 SLURM_CPUS_PER_TASK=1\n"
                                   "for id in 0 1 2 3; do\n"
                                   "  SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=4 bash " + script + "\n"
                                   "done\n"
                                   "bash " + script + " merge > merge.out\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(fs::exists(work + "/campaign/shard-" + std::to_string(k) + ".json"));
  const std::string merged = read_text(work + "/campaign/campaign.json");
  EXPECT_EQ(Json::parse(merged)["shards"].size(), 4u);
  EXPECT_EQ(without_shard_list(merged), without_shard_list(read_text(dir_ + "/whole.json")));
}

}  // namespace
