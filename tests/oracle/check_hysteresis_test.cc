// `imsmc check` of a discrete PR-sector trace whose spec has `alpha`: the production core with
// the inner-sector hysteresis of [P1 (38)] keeps its previous active flag in the outer band
// alpha delta < |s| <= delta, so the trace records that flag as `sigma_prev` (docs/cli.md,
// "Traces for `imsmc check`"). The external side is the production core in closed loop on the
// discrete design model of [P1 (41)]; the judge is the reference at Float128 (plain) and the
// enclosure of the deployed law (--rigorous), two implementations independent of it.
#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "discrete_law_trace.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

// Paper 1's discrete design ([P1 (47)]) with hysteresis. Kd = 0.6 puts |s_{k+1}| = Kd delta_k
// after an active step into the outer band, where the core stays active: the case the trace's
// sigma_prev decides.
constexpr const char* kHysteresisSpec = R"({"law": "pr_sector_discrete", "A": [["0", "1"], ["0", "-0.1"]],
    "B": [["0"], ["182.655"]], "Ts": "0.01", "Q": [["100", "0"], ["0", "100"]], "r": "0.91", "Kd": "0.6",
    "alpha": "0.28"})";

struct HysteresisTrace {
  std::string csv;                      // k,x1,x2,sigma_prev,u
  std::string csv_without_sigma_prev;   // k,x1,x2,u
  int outer_band_kept_active = 0;       // rows in the sector, active because sigma_prev = 1
  int first_kept_active_k = -1;
};

// Closed loop on Paper1DiscretePlant from x0 = (-3.14, 0), the production core at F on the
// deployed gains.
template <typename F>
HysteresisTrace hysteresis_trace(int steps) {
  reference::ScopedDigits digits(50);
  const Deployment d = deploy(parse_json_exact(kHysteresisSpec), "");
  production::PrSectorDiscrete<F, 2> law(discrete_sector_gains<F, 2>(d.record(Core::kPrSectorDiscrete)));
  const test::Paper1DiscretePlant plant;
  std::ostringstream with, without;
  with << "k,x1,x2,sigma_prev,u\n";
  without << "k,x1,x2,u\n";
  HysteresisTrace t;
  double x1 = -3.14, x2 = 0;
  for (int k = 0; k < steps; ++k) {
    const std::array<F, 2> x{static_cast<F>(x1), static_cast<F>(x2)};
    const int sigma_prev = law.active() ? 1 : 0;
    const auto out = law.step(x);
    if (out.in_sector && out.active && out.u != F(0)) {
      if (t.outer_band_kept_active++ == 0) t.first_kept_active_k = k;
    }
    const std::string xs = reference::to_hex(x[0]) + "," + reference::to_hex(x[1]);
    with << k << "," << xs << "," << sigma_prev << "," << reference::to_hex(out.u) << "\n";
    without << k << "," << xs << "," << reference::to_hex(out.u) << "\n";
    const auto next = plant.next(x[0], x[1], out.u);
    x1 = next[0], x2 = next[1];
  }
  t.csv = with.str();
  t.csv_without_sigma_prev = without.str();
  return t;
}

// The row of sample k with its sigma_prev cell replaced by `value`.
std::string with_sigma_prev(const std::string& csv, int k, const char* value) {
  std::istringstream in(csv);
  std::ostringstream out;
  std::string line;
  const std::string key = std::to_string(k) + ",";
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) {
      std::size_t comma = line.size();
      for (int i = 0; i < 2; ++i) comma = line.rfind(',', comma - 1);  // before sigma_prev
      const std::size_t end = line.find(',', comma + 1);
      line = line.substr(0, comma + 1) + value + line.substr(end);
    }
    out << line << "\n";
  }
  return out.str();
}

TEST(CheckHysteresis, AFaithfulProductionTraceWithSigmaPrevPassesPlainAndRigorous) {
  test::TempDir dir("check-hysteresis");
  const std::string spec = dir.put("spec.json", kHysteresisSpec);
  for (const char* scalar : {"double", "float"}) {
    const bool is_float = std::string(scalar) == "float";
    const HysteresisTrace t = is_float ? hysteresis_trace<float>(300) : hysteresis_trace<double>(300);
    ASSERT_GT(t.outer_band_kept_active, 0) << scalar << ": the loop never keeps the law on in the outer band";
    const std::string trace = dir.put(std::string("t_") + scalar + ".csv", t.csv);
    for (bool rigorous : {false, true}) {
      std::vector<std::string> args{"check", "--spec", spec, "--trace", trace, "--scalar", scalar};
      if (rigorous) args.push_back("--rigorous");
      const auto r = test::run_imsmc(args);
      EXPECT_EQ(r.exit_code, 0) << scalar << (rigorous ? " rigorous\n" : "\n") << r.out << r.err;
      const Json report = Json::parse(r.out);
      EXPECT_EQ(report["rows"], 300);
      EXPECT_EQ(report["mismatch"], 0) << r.out;
      if (rigorous) {
        EXPECT_EQ(report["rigorous"]["proved_mismatch"], 0) << r.out;
      }
    }
  }
}

TEST(CheckHysteresis, AWrongSigmaPrevInTheOuterBandIsAMismatchOfThatRow) {
  test::TempDir dir("check-hysteresis-wrong");
  const std::string spec = dir.put("spec.json", kHysteresisSpec);
  const HysteresisTrace t = hysteresis_trace<double>(300);
  ASSERT_GE(t.first_kept_active_k, 0);
  // The recorded flag says "off" where the core was on: the reference keeps the law off there,
  // the core's u is not 0.
  const std::string trace = dir.put("t.csv", with_sigma_prev(t.csv, t.first_kept_active_k, "0"));
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--rigorous"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["mismatch"], 1) << r.out;
  EXPECT_EQ(report["first_mismatch"]["k"], t.first_kept_active_k);
  EXPECT_EQ(report["first_mismatch"]["sigma_prev"], 0);
  EXPECT_EQ(report["first_mismatch"]["reference_active"], false);
  EXPECT_EQ(report["rigorous"]["proved_mismatch"], 1) << r.out;
  EXPECT_EQ(report["rigorous"]["proved_mismatches"][0]["k"], t.first_kept_active_k);
}

TEST(CheckHysteresis, ATraceWithoutSigmaPrevOrWithAnotherValueExits2NamingIt) {
  test::TempDir dir("check-hysteresis-bad");
  const std::string spec = dir.put("spec.json", kHysteresisSpec);
  const HysteresisTrace t = hysteresis_trace<double>(20);
  const std::string bare = dir.put("bare.csv", t.csv_without_sigma_prev);
  for (bool rigorous : {false, true}) {
    std::vector<std::string> args{"check", "--spec", spec, "--trace", bare};
    if (rigorous) args.push_back("--rigorous");
    const auto r = test::run_imsmc(args);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    const Json error = Json::parse(r.out.substr(0, r.out.find('\n')));
    EXPECT_EQ(error["error"]["code"], "missing_column") << r.out;
    EXPECT_NE(error["error"]["message"].get<std::string>().find("sigma_prev"), std::string::npos) << r.out;
  }
  const std::string two = dir.put("two.csv", with_sigma_prev(t.csv, 3, "2"));
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", two});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  const Json error = Json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(error["error"]["code"], "out_of_range") << r.out;
  EXPECT_EQ(error["error"]["field"], two + ":5:sigma_prev") << r.out;  // row k = 3 is line 5
}

}  // namespace
}  // namespace imsmc::oracle
