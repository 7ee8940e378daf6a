// The design core through the oracle: the reference vectors of tests/data (ops zoh,
// care, dare, design) streamed through evaluate_line, the `imsmc design` records, and the
// failure paths' exit code 2 with the field named (docs/cli.md contract).
//
// Provenance of the expected values: tests/data/reference-vectors.jsonl, "computed
// independently of the project by a 60-digit mpmath transcription" of docs/equations.md
// (file header, 2026-12-12); each line states its relative tolerance (max-norm per field).
// The block-control numbers come from [P2 (1)] and [P2 (16)-(19)] (printed to 6-8 digits).
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/run_command.hpp"
#include "support/test_data.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;

void flatten(const Json& j, std::vector<MpDyn>& out, std::string& shape) {
  if (j.is_array()) {
    shape += "[" + std::to_string(j.size());
    for (const Json& e : j) flatten(e, out, shape);
    shape += "]";
  } else if (j.is_string()) {
    out.push_back(reference::parse_scalar<MpDyn>(j.get<std::string>()));
  } else if (j.is_number()) {
    out.push_back(reference::parse_scalar<MpDyn>(j.dump()));
  } else {
    throw std::runtime_error("unexpected JSON value " + j.dump());
  }
}

// Max-norm relative error of one field: max|a - e| / max|e|.
MpDyn field_error(const Json& actual, const Json& expected) {
  std::vector<MpDyn> a, e;
  std::string shape_a, shape_e;
  flatten(actual, a, shape_a);
  flatten(expected, e, shape_e);
  if (shape_a != shape_e || a.size() != e.size()) return MpDyn(1e300);
  MpDyn diff(0), scale(0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    using std::abs;
    if (abs(a[i] - e[i]) > diff) diff = abs(a[i] - e[i]);
    if (abs(e[i]) > scale) scale = abs(e[i]);
  }
  return scale == 0 ? diff : MpDyn(diff / scale);
}

TEST(DesignReferenceVectors, EveryDesignOpMatches) {
  reference::ScopedDigits digits(50);
  int checked = 0;
  for (const test::DataLine& data : test::reference_vector_lines()) {
    const std::string& line = data.text;
    const Json entry = parse_json_exact(line);
    const std::string op = entry.at("request").at("op").get<std::string>();
    if (op != "zoh" && op != "care" && op != "dare" && op != "design") continue;
    SCOPED_TRACE(line.substr(0, 160));
    const Json result = evaluate_line(entry.at("request").dump());
    ASSERT_TRUE(result.at("ok").get<bool>()) << result.dump();
    const MpDyn tolerance = reference::parse_scalar<MpDyn>(entry.at("tolerance").get<std::string>());
    for (auto it = entry.at("expected").begin(); it != entry.at("expected").end(); ++it) {
      ASSERT_TRUE(result.contains(it.key())) << "missing field " << it.key();
      if (it.value().is_boolean()) {
        EXPECT_EQ(result.at(it.key()), it.value()) << it.key();
        continue;
      }
      const MpDyn err = field_error(result.at(it.key()), it.value());
      EXPECT_LE(err, tolerance) << op << "." << it.key() << " error " << reference::to_decimal(err, 4)
                                << "\n  actual   " << result.at(it.key()).dump()
                                << "\n  expected " << it.value().dump();
    }
    ++checked;
  }
  // 3 design + 2 zoh + 1 care + 1 dare lines in the file as shipped: a silently empty stream
  // must not pass.
  EXPECT_EQ(checked, 7);
}

TEST(DesignEval, ResidualsAndErrorsThroughTheService) {
  reference::ScopedDigits digits(50);
  const Json care = evaluate_line(
      R"({"op":"care","id":7,"A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],"Q":[["100","0"],["0","100"]]})");
  ASSERT_TRUE(care.at("ok").get<bool>()) << care.dump();
  EXPECT_EQ(care.at("id"), 7);
  EXPECT_LE(reference::parse_scalar<MpDyn>(care.at("residual").get<std::string>()), MpDyn("1e-45"));
  const Json bad_q = evaluate_line(R"({"op":"care","A":[["0","1"],["0","0"]],"B":[["0"],["1"]],"Q":[["1","2"],["2","1"]]})");
  ASSERT_FALSE(bad_q.at("ok").get<bool>());
  EXPECT_EQ(bad_q.at("error").at("field"), "Q");
  const Json uncontrollable = evaluate_line(
      R"({"op":"design","spec":{"law":"pr_sector_continuous","A":[["1","0"],["0","2"]],"B":[["1"],["0"]],)"
      R"("Q":[["1","0"],["0","1"]],"r":"0.5","alpha":"0.5","K":"1"}})");
  ASSERT_FALSE(uncontrollable.at("ok").get<bool>());
  EXPECT_EQ(uncontrollable.at("error").at("field"), "spec.B");
  EXPECT_EQ(uncontrollable.at("error").at("code"), "uncontrollable");
  const Json dare_unit = evaluate_line(R"({"op":"dare","Phi":[["1","0"],["0","0.5"]],"Gamma":[["0"],["1"]],"Q":[["1","0"],["0","1"]]})");
  ASSERT_FALSE(dare_unit.at("ok").get<bool>());
  EXPECT_EQ(dare_unit.at("error").at("field"), "Phi");
}

// `imsmc design SPEC.json`: exit 2 and the field for each failure path of the design core.
struct FailureCase {
  const char* name;
  const char* spec;
  const char* field;
};

TEST(DesignCli, FailurePathsExitTwoNamingTheField) {
  const std::string dir = test::make_temp_dir("design-cli");
  const FailureCase cases[] = {
      {"uncontrollable",
       R"({"law":"pr_sector_continuous","A":[["1","0"],["0","2"]],"B":[["1"],["0"]],"Q":[["1","0"],["0","1"]],"r":"0.91","alpha":"0.28","K":"45"})",
       "B"},
      {"uncontrollable_discrete",
       R"({"law":"pr_sector_discrete","A":[["-1","0"],["0","-1"]],"B":[["1"],["1"]],"Ts":"0.01","Q":[["1","0"],["0","1"]],"r":"0.91","Kd":"0.012"})",
       "B"},
      {"indefinite_q",
       R"({"law":"pr_sector_continuous","A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],"Q":[["1","2"],["2","1"]],"r":"0.91","alpha":"0.28","K":"45"})",
       "Q"},
      {"r_one",
       R"({"law":"pr_sector_continuous","A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],"Q":[["100","0"],["0","100"]],"r":"1","alpha":"0.28","K":"45"})",
       "r"},
      {"a_2x3",
       R"({"law":"pr_sector_continuous","A":[["0","1","0"],["0","-0.1","0"]],"B":[["0"],["182.655"]],"Q":[["100","0"],["0","100"]],"r":"0.91","alpha":"0.28","K":"45"})",
       "A"},
  };
  for (const FailureCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir + "/" + c.name + ".json";
    test::write_text(path, c.spec);
    const test::CommandResult r = test::run_imsmc({"design", path});
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    const Json out = Json::parse(r.out);
    EXPECT_EQ(out.at("error").at("field"), c.field) << r.out;
  }
}

// The fuzz finding "DARE stalls with B = 1e153" (tests/fuzz/corpus/eval_line): a controllable
// spec whose Riccati data spans more orders of magnitude than the working digits resolve was an
// internal error (exit 3), and from b = 1e28 on a false "not stabilisable". It is exit 2 naming
// the digits needed, and `--digits` with that number designs it.
TEST(DesignCli, RiccatiDataBeyondTheDigitsNamesTheDigitsThatSuffice) {
  const std::string dir = test::make_temp_dir("design-cli-scale");
  const std::string path = dir + "/spec.json";
  test::write_text(path,
                   R"({"law":"pr_sector_discrete","A":[["0","1"],["5","-0.1"]],"B":[["1e153"],["182.655"]],)"
                   R"("Ts":"0.01","Q":[["100","0"],["0","109"]],"r":"0.91","Kd":"0.011"})");
  const test::CommandResult refused = test::run_imsmc({"design", path});
  ASSERT_EQ(refused.exit_code, 2) << refused.out << refused.err;
  const Json error = Json::parse(refused.out).at("error");
  EXPECT_EQ(error.at("code"), "precision_insufficient");
  EXPECT_EQ(error.at("field"), "Gamma");
  const std::string message = error.at("message");
  const std::size_t at = message.find("needs at least ");
  ASSERT_NE(at, std::string::npos) << message;
  const std::string digits = std::to_string(std::stoi(message.substr(at + 15)));
  const test::CommandResult designed = test::run_imsmc({"design", path, "--digits", digits});
  EXPECT_EQ(designed.exit_code, 0) << designed.out << designed.err;
}

TEST(DesignCli, RecordsOfThePaperSpecs) {
  const std::string dir = test::make_temp_dir("design-cli-ok");
  const std::string continuous = dir + "/continuous.json";
  test::write_text(continuous,
                   R"({"law":"pr_sector_continuous","A":[["0","1"],["0","-0.1"]],"B":[["0"],["182.655"]],)"
                   R"("Q":[["100","0"],["0","100"]],"r":"0.91","alpha":"0.28","K":"45"})");
  const test::CommandResult rc = test::run_imsmc({"design", continuous, "--digits", "60"});
  ASSERT_EQ(rc.exit_code, 0) << rc.out << rc.err;
  const Json c = Json::parse(rc.out);
  EXPECT_EQ(c.at("law"), "pr_sector_continuous");
  EXPECT_EQ(c.at("K_ok"), false);  // [P1 (40)]: K = 45 < SB/2 = 913.7
  for (const char* key : {"P", "S", "SB", "Delta", "R", "K0", "K_min", "riccati_residual"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  // --digits 60: residual at the 60-digit level (u = 2^-203 = 7.8e-62; 1e-55 leaves the
  // n-dependent rounding margin of the residual evaluation).
  EXPECT_LE(std::stod(c.at("riccati_residual").get<std::string>()), 1e-55);

  const std::string block = dir + "/block.json";
  test::write_text(block,
                   R"({"law":"block_control","motor":{"Rs":"14","Ls":"0.4","M":"0.377","Rr":"10.1","Lr":"0.4128",)"
                   R"("np":"2","J":"0.01"},"T":"0.001","k1":"0.9","k2":"0.9","u0":"330","g":"1.9","l1":"0.5","l2":"-0.5"})");
  const test::CommandResult rb = test::run_imsmc({"design", block});
  ASSERT_EQ(rb.exit_code, 0) << rb.out << rb.err;
  const Json b = Json::parse(rb.out);
  auto number = [](const Json& j) { return std::stod(j.get<std::string>()); };
  EXPECT_EQ(b.at("law"), "block_control");
  // [P2 (1)] table (printed to 5-8 significant digits; tolerance half a last unit).
  const Json& k = b.at("constants");
  EXPECT_NEAR(number(k.at("alpha")), 24.467054, 0.5e-6);
  EXPECT_NEAR(number(k.at("sigma")), 0.055695, 0.5e-6);
  EXPECT_NEAR(number(k.at("beta")), 16.397721, 0.5e-6);
  EXPECT_NEAR(number(k.at("gamma")), 402.6218, 0.5e-4);
  EXPECT_NEAR(number(k.at("mu")), 273.9826, 0.5e-4);
  EXPECT_NEAR(number(k.at("a")), 0.97582984, 0.5e-8);
  // c1 = (mu/alpha)(1 - a), c2 = 2 a (1 - a) M from the printed constants (6 digits).
  EXPECT_NEAR(number(k.at("c1")), 273.9826 / 24.467054 * (1 - 0.97582984), 1e-5);
  EXPECT_NEAR(number(k.at("c2")), 2 * 0.97582984 * (1 - 0.97582984) * 0.377, 1e-7);
  // [P2 (16)-(19)]: z = 0.965891 and -0.465891, Jury conditions hold, 1 - g = -0.9.
  const Json& o = b.at("observer");
  ASSERT_EQ(o.at("eigenvalues").size(), 2u);
  EXPECT_NEAR(number(o.at("eigenvalues")[0].at("re")), 0.965891, 0.5e-6);
  EXPECT_NEAR(number(o.at("eigenvalues")[1].at("re")), -0.465891, 0.5e-6);
  EXPECT_EQ(number(o.at("eigenvalues")[0].at("im")), 0.0);
  EXPECT_EQ(o.at("jury_ok"), true);
  EXPECT_NEAR(number(o.at("flux_contraction")), 0.97582984, 0.5e-8);
  EXPECT_EQ(number(o.at("im_eigenvalue")), -0.9);
}

// Complex observer roots and a violated Jury condition: l1 = 0.5, l2 = -10 (T/J = 0.1) gives
// z^2 - 0.5 z + 0.5: roots 0.25 +- i sqrt(0.4375), |a2| = 0.5 < 1, P(1) = 1 > 0, P(-1) = 2 > 0
// (stable); l2 = +1 gives P(1) = -0.1 < 0 (unstable, jury_ok false).
TEST(DesignEval, ObserverRootsComplexAndJuryViolation) {
  reference::ScopedDigits digits(50);
  auto request = [](const char* l2) {
    return std::string(R"({"op":"design","spec":{"law":"block_control","motor":{"Rs":"14","Ls":"0.4","M":"0.377",)") +
           R"("Rr":"10.1","Lr":"0.4128","np":"2","J":"0.01"},"T":"0.001","k1":"0.9","k2":"0.9","u0":"330",)" +
           R"("g":"1.9","l1":"0.5","l2":")" + l2 + R"("}})";
  };
  const Json complex_roots = evaluate_line(request("-10"));
  ASSERT_TRUE(complex_roots.at("ok").get<bool>()) << complex_roots.dump();
  const Json& e = complex_roots.at("observer").at("eigenvalues");
  EXPECT_NEAR(std::stod(e[0].at("re").get<std::string>()), 0.25, 1e-15);
  EXPECT_NEAR(std::stod(e[0].at("im").get<std::string>()), std::sqrt(0.4375), 1e-15);
  EXPECT_NEAR(std::stod(e[1].at("im").get<std::string>()), -std::sqrt(0.4375), 1e-15);
  EXPECT_EQ(complex_roots.at("observer").at("jury_ok"), true);
  const Json unstable = evaluate_line(request("1"));
  ASSERT_TRUE(unstable.at("ok").get<bool>()) << unstable.dump();
  EXPECT_EQ(unstable.at("observer").at("jury_ok"), false);
}

}  // namespace
}  // namespace imsmc::oracle
