// The command-line contract (docs/cli.md, README.md "Exit codes"): subcommands, usage errors (exit 2
// with usage), the JSON error object with the field named, the eval service's error recovery.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

using oracle::Json;

const char* kSubcommands[] = {"design", "eval", "simulate", "check", "diff", "prove", "evidence", "version", "help"};

Json last_json_line(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto start = out.rfind('\n', end);
  return Json::parse(out.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1));
}

TEST(Cli, HelpListsEverySubcommand) {
  const CommandResult r = run_imsmc({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : kSubcommands) EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* name : kSubcommands) {
    const CommandResult r = run_imsmc({name, "--help"});
    EXPECT_EQ(r.exit_code, 0) << name;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << name;
  }
}

TEST(Cli, UnknownSubcommandOrOptionIsAUsageError) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"frobnicate"}, {"design", "--no-such-option", "x.json"},
        {"eval", "--digits", "5"}, {"eval", "--digits", "abc"}, {}, {"--bogus"}}) {
    const CommandResult r = run_imsmc(args);
    EXPECT_EQ(r.exit_code, 2) << (args.empty() ? "(none)" : args[0]);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line on stderr: " << r.err;
    EXPECT_NE(r.err.find("--help"), std::string::npos) << "the line points at the usage: " << r.err;
    EXPECT_EQ(last_json_line(r.out)["error"]["code"], "usage");
  }
}

TEST(Cli, InvalidSpecIsAJsonErrorNamingTheField) {
  const std::string dir = make_temp_dir("cli");
  struct Case {
    const char* text;
    const char* code;
    const char* field;
  } cases[] = {
      {R"({"law":"pr_sector_continuous","A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],
          "Q":[["100","0"],["0","100"]],"r":"1","alpha":"0.28","K":"45"})", "out_of_range", "r"},
      {R"({"law":"pr_sector_continuous","A":[["0","1","0"],["0","-0.1","0"]],"B":[["0"],["1"]],
          "Q":[["1","0"],["0","1"]],"r":"0.5","alpha":"0.28","K":"45"})", "bad_dimension", "A"},
      {R"({"law":"pr_sector_discrete","A":[["0","1"],["0","-0.1"]],"B":[["0"],["1"]],"Ts":"0.01",
          "Q":[["1","2"],["2","1"]],"r":"0.5","Kd":"0.01"})", "not_positive_definite", "Q"},
      {R"({"law":"pr_sector_discrete","A":[["0","1"],["0","-0.1"]],"B":[["0"],["1"]],"Ts":"0.01",
          "Q":[["1","0"],["0","1"]],"r":"0.5","Kd":"1.5"})", "out_of_range", "Kd"},
      {R"({"law":"block_control","motor":{"Rs":"14","Ls":"0.4","M":"0.377","Rr":"10.1","Lr":"0.4128",
          "np":"2","J":"0.01"},"T":"0","k1":"0.9","k2":"0.9","u0":"330","g":"1.9","l1":"0.5","l2":"-0.5"})",
       "out_of_range", "T"},
      {R"({"law":"pr_sector_continuous", "A": 1.5e+})", "invalid_json", "A"},
      {R"({"law":"pr_sector_continuous","A":[["0","1"],["0","nan"]]})", "not_a_number", "A[1][1]"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string path = dir + "/spec" + std::to_string(i++) + ".json";
    write_text(path, c.text);
    const CommandResult r = run_imsmc({"design", path});
    EXPECT_EQ(r.exit_code, 2) << c.text;
    const Json out = Json::parse(r.out);
    EXPECT_EQ(out["error"]["code"], c.code) << c.text;
    EXPECT_EQ(out["error"]["field"], c.field) << c.text;
    EXPECT_FALSE(out["error"]["message"].get<std::string>().empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line on stderr: " << r.err;
  }
  const CommandResult missing = run_imsmc({"design", dir + "/does-not-exist.json"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(Json::parse(missing.out)["error"]["code"], "io_error");
  std::filesystem::remove_all(dir);
}

TEST(Cli, EvalAnswersEveryLineInOrderAndSurvivesBadLines) {
  const CommandResult r = run_imsmc(
      {"eval"}, "{\"op\":\"nope\",\"id\":1}\nthis is not json\n\n[1,2]\n{\"id\":\"x\"}\n{\"op\":\"design\",\"id\":5,\"spec\":{\"law\":\"q\"}}\n");
  EXPECT_EQ(r.exit_code, 0);
  std::vector<Json> lines;
  std::size_t pos = 0;
  while (pos < r.out.size()) {
    const auto nl = r.out.find('\n', pos);
    lines.push_back(Json::parse(r.out.substr(pos, nl - pos)));
    pos = nl + 1;
  }
  ASSERT_EQ(lines.size(), 5u) << "blank lines are skipped, every other line is answered";
  EXPECT_EQ(lines[0]["id"], 1);
  EXPECT_EQ(lines[0]["error"]["code"], "unknown_op");
  EXPECT_EQ(lines[1]["error"]["code"], "invalid_json");
  EXPECT_TRUE(lines[1]["id"].is_null());
  EXPECT_EQ(lines[2]["error"]["code"], "wrong_type");
  EXPECT_EQ(lines[3]["id"], "x");
  EXPECT_EQ(lines[3]["error"]["field"], "op");
  EXPECT_EQ(lines[4]["id"], 5);
  EXPECT_EQ(lines[4]["error"]["field"], "spec.law");
  for (const Json& l : lines) EXPECT_EQ(l["ok"], false);
}

TEST(Cli, VersionFlagAndHelpSubcommand) {
  const CommandResult version = run_imsmc({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  const CommandResult json = run_imsmc({"version"});
  const Json v = Json::parse(json.out);
  EXPECT_EQ(version.out, "imsmc " + v["imsmc"].get<std::string>() + "\n") << "the same version, one line";
  for (const char* name : kSubcommands) {
    if (std::string(name) == "help") continue;
    const CommandResult help = run_imsmc({"help", name});
    EXPECT_EQ(help.exit_code, 0) << name;
    EXPECT_EQ(help.out, run_imsmc({name, "--help"}).out) << "imsmc help " << name << " = imsmc " << name << " --help";
  }
  EXPECT_EQ(run_imsmc({"help"}).out, run_imsmc({"--help"}).out);
  const CommandResult unknown = run_imsmc({"help", "frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(Json::parse(unknown.out)["error"]["field"], "help");
}

TEST(Cli, VersionIsJson) {
  const CommandResult r = run_imsmc({"version"});
  EXPECT_EQ(r.exit_code, 0);
  const Json v = Json::parse(r.out);
  for (const char* k : {"imsmc", "eigen", "boost", "mpfr", "gmp"}) EXPECT_TRUE(v.contains(k)) << k;
}

}  // namespace
}  // namespace imsmc::test
