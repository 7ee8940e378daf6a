// `imsmc eval` with "enclose": true through the real binary: intervals that contain the
// 100-digit MPFR value of the deployed law (tolerance derivation in
// enclosure_property_test.cc), the width bound, exact ties decided by the law's rule, and
// hostile requests answered by an error object naming the field.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "laws_at_100_digits.hpp"
#include "support/run_command.hpp"

namespace imsmc::test::rigorous {
namespace {

namespace rig = oracle::rigorous;
using oracle::Json;

/// One answer line per request line, parsed; the service exits 0 whatever it answered.
std::vector<Json> eval_lines(const std::vector<Json>& requests) {
  std::string input;
  for (const Json& r : requests) input += r.dump() + "\n";
  const CommandResult r = run_imsmc({"eval"}, input);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<Json> out;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) out.push_back(Json::parse(line));
  EXPECT_EQ(out.size(), requests.size()) << r.out;
  return out;
}

Json spec_of(const char* text) { return oracle::parse_json_exact(text); }

/// lo <= v <= hi within 1e-85 max(1, |v|) and hi - lo <= 1e-40 max(1, |v|), on the decimal
/// texts the binary wrote (read at 100 digits: their own rounding is below the tolerance).
void expect_contains(const Json& interval, const Mp& v, const std::string& what) {
  ASSERT_TRUE(interval.is_object() && interval.contains("lo") && interval.contains("hi")) << what << ": " << interval.dump();
  const Mp lo(interval.at("lo").get<std::string>().c_str()), hi(interval.at("hi").get<std::string>().c_str());
  const Mp scale = abs(v) > 1 ? Mp(abs(v)) : Mp(1);
  EXPECT_TRUE(lo - Mp("1e-85") * scale <= v && v <= hi + Mp("1e-85") * scale)
      << what << ": " << v.str(50) << " outside " << interval.dump();
  EXPECT_LE(hi - lo, Mp("1e-40") * scale) << what << ": " << interval.dump();
}

TEST(RigorousEvalCli, DiscreteStepIntervalsContainTheDeployedLaw) {
  for (const char* gains : {"double", "float"}) {
    const Json request{{"op", "pr_sector_discrete.step"}, {"id", 1}, {"spec", spec_of(oracle::kPaper1DiscreteSpec)},
                       {"x", {"0.5", "-0x1.8p-3"}}, {"enclose", true}, {"gains", gains}};
    const Json out = eval_lines({request}).at(0);
    ASSERT_EQ(out.at("ok"), true) << out.dump();
    const reference::ScopedDigits digits(50);  // the design precision of `imsmc eval`
    const auto g = rig::deployed_coefficients(request.at("spec"), "spec",
                                              std::string(gains) == "float" ? rig::GainsScalar::kFloat : rig::GainsScalar::kDouble,
                                              oracle::Core::kPrSectorDiscrete);
    const MpStep ref = mp_sector(MpCoefficients(g), {0.5, -0.1875}, true, 0);
    for (const char* k : {"u", "s", "delta"}) expect_contains(out.at(k), ref.values.at(k), std::string(gains) + " " + k);
    EXPECT_EQ(out.at("in_sector"), ref.decisions.at("in_sector")) << out.dump();
  }
}

TEST(RigorousEvalCli, ExactTieAtTheOriginIsDecidedByTheLawsRule) {
  // x = 0: |s| = delta = 0 exactly. |s| <= delta holds (in the sector), |s| <= alpha delta
  // holds (inner region: sigma := 0), and u = 0 exactly (a zero-width interval).
  const Json zero = Json::array({"0", "0"});
  const auto out = eval_lines(
      {Json{{"op", "pr_sector_discrete.step"}, {"spec", spec_of(oracle::kPaper1DiscreteSpec)}, {"x", zero},
            {"enclose", true}, {"gains", "double"}},
       Json{{"op", "pr_sector_continuous.step"}, {"spec", spec_of(oracle::kPaper1ContinuousSpec)}, {"x", zero},
            {"sigma_prev", 1}, {"enclose", true}, {"gains", "float"}}});
  EXPECT_EQ(out[0].at("in_sector"), true) << out[0].dump();
  EXPECT_EQ(out[0].at("u"), (Json{{"lo", "0"}, {"hi", "0"}})) << out[0].dump();
  EXPECT_EQ(out[1].at("region"), "inner") << out[1].dump();
  EXPECT_EQ(out[1].at("sigma"), false) << out[1].dump();
  EXPECT_EQ(out[1].at("delta"), (Json{{"lo", "0"}, {"hi", "0"}})) << out[1].dump();
}

TEST(RigorousEvalCli, Paper2StepsContainTheDeployedLaw) {
  const Json spec = spec_of(oracle::kPaper2BlockControlSpec);
  const Json x{{"omega", "10"}, {"psi_alpha", "0.5"}, {"psi_beta", "-0.25"}, {"i_alpha", "1.5"}, {"i_beta", "-2"}, {"theta", "0"}};
  const auto out = eval_lines(
      {Json{{"op", "block_control.step"}, {"spec", spec}, {"x", x}, {"TL", "0.5"}, {"Im_hat", "1"},
            {"refs", {{"omega_r", {"20", "20", "20"}}, {"psi_r", {"0.25", "0.25", "0.25"}}}}, {"enclose", true}, {"gains", "double"}},
       Json{{"op", "motor.discrete_step"}, {"spec", spec}, {"x", x}, {"u", {{"u_alpha", "100"}, {"u_beta", "-50"}}},
            {"TL", "0.5"}, {"enclose", true}, {"gains", "float"}}});
  ASSERT_EQ(out[0].at("ok"), true) << out[0].dump();
  ASSERT_EQ(out[1].at("ok"), true) << out[1].dump();
  const reference::ScopedDigits digits(50);
  const auto gb = rig::deployed_coefficients(spec, "spec", rig::GainsScalar::kDouble, oracle::Core::kBlockControl);
  rig::BlockInput bin;
  bin.omega = 10, bin.psi_alpha = 0.5, bin.psi_beta = -0.25, bin.i_alpha = 1.5, bin.i_beta = -2, bin.TL = 0.5, bin.Im_hat = 1;
  bin.omega_r = {20, 20, 20};
  bin.psi_r = {0.25, 0.25, 0.25};
  const MpStep rb = mp_block(MpCoefficients(gb), bin);
  for (int k = 0; k < 2; ++k) {
    for (const char* name : {"u", "u_eq", "S"}) {
      expect_contains(out[0].at(name).at(k), rb.values.at(std::string(name) + "[" + std::to_string(k) + "]"), name);
    }
  }
  expect_contains(out[0].at("Im_hat_next"), rb.values.at("Im_hat_next"), "Im_hat_next");
  EXPECT_EQ(out[0].at("saturated"), rb.decisions.at("saturated"));
  const auto gm = rig::deployed_coefficients(spec, "spec", rig::GainsScalar::kFloat, oracle::Core::kMotorDiscrete);
  const MpStep rm = mp_motor(MpCoefficients(gm), rig::MotorInput{10, 0.5, -0.25, 1.5, -2, 0, 100, -50, 0.5});
  for (const char* k : {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"}) {
    expect_contains(out[1].at("x").at(k), rm.values.at(k), k);
  }
}

TEST(RigorousEvalCli, HostileRequestsNameTheField) {
  const Json base{{"op", "pr_sector_discrete.step"}, {"spec", spec_of(oracle::kPaper1DiscreteSpec)}, {"x", {"0.5", "1"}},
                  {"enclose", true}, {"gains", "double"}};
  struct Case {
    const char* key;
    Json value;
    const char* code;
    const char* field;
  };
  const std::vector<Case> cases{{"gains", "half", "invalid_value", "gains"},
                                {"gains", 64, "invalid_value", "gains"},
                                {"enclose", "yes", "wrong_type", "enclose"},
                                {"x", {"0.1", "1"}, "inexact_input", "x[0]"},
                                {"x", {"0.5", "0x1.000001p0"}, "inexact_input", "x[1]"},
                                {"sigma_prev", 1, "unexpected_field", "sigma_prev"}};
  std::vector<Json> requests;
  for (const Case& c : cases) {
    Json r = base;
    r[c.key] = c.value;
    if (std::string(c.field) == "x[1]") r["gains"] = "float";  // 1 + 2^-24 is a double, not a float
    requests.push_back(r);
  }
  Json missing = base;
  missing.erase("gains");
  requests.push_back(missing);
  const auto out = eval_lines(requests);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    EXPECT_EQ(out[k].at("ok"), false) << out[k].dump();
    EXPECT_EQ(out[k].at("error").at("code"), cases[k].code) << out[k].dump();
    EXPECT_EQ(out[k].at("error").at("field"), cases[k].field) << out[k].dump();
  }
  EXPECT_EQ(out.back().at("error").at("code"), "missing_field") << out.back().dump();
  EXPECT_EQ(out.back().at("error").at("field"), "gains") << out.back().dump();
}

}  // namespace
}  // namespace imsmc::test::rigorous
