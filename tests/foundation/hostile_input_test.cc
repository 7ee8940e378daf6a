// Hostile input through the real executable: every class of defect an outside black-box
// campaign found (docs/cli.md, "Common rules" and "Limits"). Each case asserts the exit code,
// the error object's code and field, one line on stderr, and that nothing was written or
// destroyed.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

namespace fs = std::filesystem;
using oracle::Json;

const std::string kBlockControlSpec =
    R"({"law":"block_control","motor":{"Rs":"14","Ls":"0.4","M":"0.377","Rr":"10.1","Lr":"0.4128",
        "np":"2","J":"0.01"},"T":"0.001","k1":"0.9","k2":"0.9","u0":"330","g":"1.9","l1":"0.5","l2":"-0.5"})";
const std::string kDiscreteSpec =
    R"({"law":"pr_sector_discrete","A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],"Ts":"0.01",
        "Q":[["100","0"],["0","100"]],"r":"0.91","Kd":"0.012"})";

std::size_t lines_of(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// The contract of an exit-2 answer: the error object on stdout (valid JSON), one stderr line.
Json expect_input_error(const CommandResult& r, const std::string& code, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << "\nstdout: " << r.out << "\nstderr: " << r.err;
  EXPECT_EQ(lines_of(r.err), 1u) << what << ": one line on stderr, got: " << r.err;
  Json out;
  try {
    out = Json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": stdout is not JSON (" << e.what() << "): " << r.out;
    return Json::object();
  }
  EXPECT_EQ(out["error"]["code"], code) << what << ": " << r.out;
  EXPECT_EQ(r.out.find("json.exception"), std::string::npos) << what << ": library internals leak: " << r.out;
  return out["error"];
}

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("hostile"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    write_text(path, text);
    return path;
  }
  std::string dir_;
};

TEST_F(HostileInput, InvalidUtf8InASpecIsAnInputErrorForDesignAndProve) {
  const std::string spec = file("utf8.json", "{\"law\": \"\xff\"}");
  for (const char* sub : {"design", "prove"}) {
    const Json e = expect_input_error(run_imsmc({sub, spec}), "invalid_utf8", sub);
    EXPECT_NE(e["message"].get<std::string>().find("0xff"), std::string::npos) << e;
  }
  // An invalid byte inside a longer valid text, past the first line.
  const std::string later = file("utf8b.json", "{\"law\": \"pr_sector_discrete\",\n \"A\": \"\xc3\x28\"}");
  const Json e = expect_input_error(run_imsmc({"design", later}), "invalid_utf8", "second line");
  EXPECT_NE(e["message"].get<std::string>().find("line 2"), std::string::npos) << e;
}

TEST_F(HostileInput, EvalAnswersALineWithInvalidUtf8WithItsIdAndGoesOn) {
  const CommandResult r = run_imsmc({"eval"}, "{\"id\": 7, \"op\": \"zoh\", \"A\": \"\xff\"}\n{\"id\": 8, \"op\": \"nope\"}\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(lines_of(r.out), 2u) << r.out;
  const Json first = Json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(first["id"], 7);
  EXPECT_EQ(first["ok"], false);
  EXPECT_EQ(first["error"]["code"], "invalid_utf8");
  const Json second = Json::parse(r.out.substr(r.out.find('\n') + 1));
  EXPECT_EQ(second["id"], 8);
  EXPECT_EQ(second["error"]["code"], "unknown_op");
}

TEST_F(HostileInput, WrongTypesDeepInASpecNameTheField) {
  struct Case {
    std::string text, code, field;
  } cases[] = {
      {R"({"law":"block_control","motor":"x","T":"0.001","k1":"0.9","k2":"0.9","u0":"330","g":"1.9","l1":"0.5","l2":"-0.5"})",
       "wrong_type", "motor"},
      {R"({"law":"block_control","motor":{"Rs":[1],"Ls":"0.4","M":"0.377","Rr":"10.1","Lr":"0.4128","np":"2","J":"0.01"},
          "T":"0.001","k1":"0.9","k2":"0.9","u0":"330","g":"1.9","l1":"0.5","l2":"-0.5"})",
       "wrong_type", "motor.Rs"},
      {R"({"law":"pr_sector_discrete","A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],"Ts":"0.01",
          "Q":[["100","0"],[true,"100"]],"r":"0.91","Kd":"0.012"})",
       "wrong_type", "Q[1][0]"},
      {R"({"law":7})", "wrong_type", "law"},
      {R"([1, 2])", "wrong_type", "(top level)"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string spec = file("types" + std::to_string(i++) + ".json", c.text);
    const Json e = expect_input_error(run_imsmc({"design", spec}), c.code, c.text);
    EXPECT_EQ(e["field"], c.field) << c.text;
  }
  // The same through eval: the field path is relative to the request.
  const CommandResult r = run_imsmc({"eval"}, R"({"id":1,"op":"design","spec":{"law":"block_control","motor":"x"}})" "\n");
  const Json answer = Json::parse(r.out);
  EXPECT_EQ(answer["error"]["code"], "wrong_type") << r.out;
  EXPECT_EQ(answer["error"]["field"], "spec.motor") << r.out;
}

TEST_F(HostileInput, EvalNeverAnswersOkWithANonFiniteResult) {
  const CommandResult r = run_imsmc({"eval"},
                                    R"({"id":1,"op":"zoh","A":[["1e20","1"],["0","-0.1"]],"B":[["0"],["1"]],"Ts":"0.01"})"
                                    "\n");
  const Json answer = Json::parse(r.out);
  EXPECT_EQ(answer["ok"], false) << r.out;
  EXPECT_EQ(answer["error"]["code"], "not_finite") << r.out;
  EXPECT_NE(answer["error"]["message"].get<std::string>().find("zoh"), std::string::npos) << r.out;
}

TEST_F(HostileInput, OversizedInputsAreRefusedQuickly) {
  const auto timed = [](const std::vector<std::string>& args, const std::string& input = {}) {
    const auto start = std::chrono::steady_clock::now();
    CommandResult r = run_imsmc(args, input);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0) << args[0] << " took " << seconds << " s";
    return r;
  };
  // A 30,000-digit literal.
  std::string spec = kDiscreteSpec;
  spec.replace(spec.find("\"0.91\""), 6, "\"0." + std::string(30000, '9') + "\"");
  const Json e = expect_input_error(timed({"design", file("digits.json", spec)}), "too_long", "30,000 digits");
  EXPECT_EQ(e["field"], "r");
  // A sampling period of 10^6 s and a flow over 10^30 s.
  std::string slow = kBlockControlSpec;
  slow.replace(slow.find("\"T\":\"0.001\""), 11, "\"T\":\"1e6\"");
  EXPECT_EQ(expect_input_error(timed({"design", file("period.json", slow)}), "out_of_range", "T = 1e6")["field"], "T");
  const CommandResult flow = timed(
      {"eval"}, R"({"id":1,"op":"motor.continuous_flow","motor":{"Rs":"14","Ls":"0.4","M":"0.377","Rr":"10.1",)"
                R"("Lr":"0.4128","np":"2","J":"0.01"},"T":"1e30","x":{"omega":"0","psi_alpha":"0.1","psi_beta":"0",)"
                R"("i_alpha":"0","i_beta":"0","theta":"0"},"u":{"u_alpha":"1","u_beta":"0"},"TL":"0"})"
                "\n");
  EXPECT_EQ(Json::parse(flow.out)["error"]["field"], "T") << flow.out;
  // A 100-state design.
  std::string big = R"({"law":"pr_sector_continuous","A":[)";
  for (int i = 0; i < 100; ++i) big += std::string(i ? "," : "") + "[\"0\"]";
  big += R"(],"B":[["1"]],"Q":[["1"]],"r":"0.5","alpha":"0.5","K":"1"})";
  EXPECT_EQ(expect_input_error(timed({"design", file("big.json", big)}), "bad_dimension", "n = 100")["field"], "A");
}

TEST_F(HostileInput, MessagesSpeakTheUsersTerms) {
  const Json nan = expect_input_error(run_imsmc({"design", file("nan.json", R"({"law": "pr_sector_discrete", "r": NaN})")}),
                                      "invalid_json", "bare NaN");
  EXPECT_NE(nan["message"].get<std::string>().find("NaN"), std::string::npos) << nan;
  EXPECT_NE(nan["message"].get<std::string>().find("line 1"), std::string::npos) << nan;
  const Json directory = expect_input_error(run_imsmc({"design", dir_}), "io_error", "a directory as SPEC");
  EXPECT_NE(directory["message"].get<std::string>().find("directory"), std::string::npos) << directory;
  const Json truncated = expect_input_error(run_imsmc({"design", file("cut.json", R"({"law": "pr_sec)")}),
                                            "invalid_json", "truncated");
  EXPECT_NE(truncated["message"].get<std::string>().find("line 1"), std::string::npos) << truncated;
}

// `diff --merge` reads summaries with nlohmann's double reader (docs/cli.md, "diff"): a float
// literal beyond double range overflowed it into an internal error (exit 3).
TEST_F(HostileInput, AMergedSummaryWithAnOutOfRangeOrUndecodableNumberNamesTheFile) {
  const std::string valid = read_text(IMSMC_SOURCE_DIR "/tests/fuzz/corpus/diff_summary/valid-closed-loop-block-control.json");
  const std::string ratio = "\"max_error_over_tolerance\": ";
  const std::size_t at = valid.find(ratio);
  ASSERT_NE(at, std::string::npos);
  std::string overflow = valid, undecodable = valid;
  overflow.insert(at + ratio.size(), "1e999999, \"x\": ");
  undecodable.insert(at + ratio.size(), "\"\xFF\", \"x\": ");
  const std::string path = file("overflow.json", overflow);
  EXPECT_EQ(expect_input_error(run_imsmc({"diff", "--merge", path}), "out_of_range", "1e999999 in a summary")["field"], path);
  expect_input_error(run_imsmc({"diff", "--merge", file("utf8.json", undecodable)}), "invalid_utf8", "0xFF in a summary");
  EXPECT_EQ(run_imsmc({"diff", "--merge", file("valid.json", valid)}).exit_code, 0) << "the unmodified summary merges";
}

TEST_F(HostileInput, UsageGapsAreErrors) {
  const std::string spec = file("d.json", kDiscreteSpec);
  EXPECT_EQ(expect_input_error(run_imsmc({"design", spec, "--emit-gains", ""}), "usage", "--emit-gains ''")["field"],
            "--emit-gains");
  const Json keyword = expect_input_error(
      run_imsmc({"design", spec, "--emit-header", dir_ + "/g.hpp", "--header-namespace", "fw::int"}), "invalid_value",
      "--header-namespace fw::int");
  EXPECT_EQ(keyword["field"], "--header-namespace");
  EXPECT_FALSE(fs::exists(dir_ + "/g.hpp")) << "nothing written";
  expect_input_error(run_imsmc({"evidence", "--out", ""}), "usage", "evidence --out ''");
  expect_input_error(run_imsmc({"design", spec, "--no-such-option"}), "usage", "an unknown option");
  const CommandResult unknown = run_imsmc({"design", spec, "--no-such-option"});
  EXPECT_NE(unknown.err.find("--no-such-option"), std::string::npos) << "the option is named: " << unknown.err;
}

TEST_F(HostileInput, OutNeverDestroysWhatImsmcDidNotWrite) {
  // A user's directory with a file in it, and a regular file, named by --out: refused, intact.
  fs::create_directory(dir_ + "/mine");
  write_text(dir_ + "/mine/notes.txt", "precious");
  write_text(dir_ + "/file", "precious too");
  for (const char* sub : {"simulate", "evidence"}) {
    std::vector<std::string> args{sub};
    if (std::string(sub) == "simulate") args.push_back("paper1-discrete");
    for (const std::string& out : {dir_ + "/mine", dir_ + "/file"}) {
      std::vector<std::string> a = args;
      a.insert(a.end(), {"--out", out});
      expect_input_error(run_imsmc(a), "output_exists", std::string(sub) + " --out " + out);
    }
  }
  EXPECT_EQ(read_text(dir_ + "/mine/notes.txt"), "precious");
  EXPECT_EQ(read_text(dir_ + "/file"), "precious too");
  // A directory imsmc wrote is replaced by the next run; --force replaces the user's directory.
  const std::string scenario = file("short.json", R"({"scenario": "short", "base": "paper1-discrete", "duration": "0.05"})");
  ASSERT_EQ(run_imsmc({"simulate", scenario, "--out", dir_ + "/run"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ + "/run/.imsmc-output"));
  EXPECT_EQ(run_imsmc({"simulate", scenario, "--out", dir_ + "/run"}).exit_code, 0) << "a re-run replaces its own output";
  EXPECT_EQ(run_imsmc({"simulate", scenario, "--out", dir_ + "/mine", "--force"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ + "/mine/trace.csv"));
}

TEST_F(HostileInput, EmittedFilesNeverReplaceSpecialFilesOrLinks) {
  const std::string spec = file("d.json", kDiscreteSpec);
  const std::string fifo = dir_ + "/fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const char* option : {"--emit-gains", "--emit-header"}) {
    const Json e = expect_input_error(run_imsmc({"design", spec, option, fifo}), "not_a_regular_file", option);
    EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO is still a FIFO";
  }
  // A symbolic link is written through: the link stays, its target gets the content.
  write_text(dir_ + "/target.json", "old");
  fs::create_symlink(dir_ + "/target.json", dir_ + "/link.json");
  ASSERT_EQ(run_imsmc({"design", spec, "--emit-gains", dir_ + "/link.json"}).exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(dir_ + "/link.json"));
  EXPECT_NE(read_text(dir_ + "/target.json").find("\"gains\""), std::string::npos);
  // An existing regular file is replaced atomically, as documented.
  write_text(dir_ + "/plain.json", "old");
  ASSERT_EQ(run_imsmc({"design", spec, "--emit-gains", dir_ + "/plain.json"}).exit_code, 0);
  EXPECT_NE(read_text(dir_ + "/plain.json").find("\"gains\""), std::string::npos);
}

TEST_F(HostileInput, AnInterruptedEvidenceRunLeavesNothingAndExits143) {
  const std::string out = dir_ + "/bundle";
  const CommandResult r = run_imsmc_interrupted({"evidence", "--out", out, "--cases", "100000000"}, SIGTERM, 1.5);
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_NE(r.err.find("SIGTERM"), std::string::npos) << r.err;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".bundle"), std::string::npos) << "left behind: " << entry.path();
  }
  EXPECT_FALSE(fs::exists(out));
  const CommandResult i = run_imsmc_interrupted(
      {"diff", "--law", "pr_sector_discrete", "--cases", "100000000", "--out", dir_ + "/summary.json"}, SIGINT, 1.0);
  EXPECT_EQ(i.exit_code, 130) << i.err;
  EXPECT_FALSE(fs::exists(dir_ + "/summary.json"));
}

}  // namespace
}  // namespace imsmc::test
