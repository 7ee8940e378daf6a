// The laws' eval ops (docs/cli.md `imsmc eval`, field names binding) against the independent
// reference vectors (tests/data/reference-vectors.jsonl, 60-digit mpmath transcription made
// outside the project): every law line is streamed through evaluate_line at 50 digits (the CLI
// default) and each expected field compared at the line's stated tolerance (relative, max-norm
// per field; booleans, integers and strings exactly). The sector ops design from the spec
// with the design core, so these lines check design + law end to end. Plus the input errors.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <sstream>

#include "imsmc/oracle/eval/eval.hpp"
#include "law_vectors.hpp"
#include "support/eval_errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::test::laws {
namespace {

void check_op(const std::string& op, std::size_t expected_count) {
  const reference::ScopedDigits digits(50);
  const auto vectors = load_vectors(op);
  ASSERT_EQ(vectors.size(), expected_count) << op;
  for (const auto& v : vectors) {
    Json request = v.request;
    request["id"] = v.line_number;
    const Json out = oracle::evaluate_line(request.dump());
    ASSERT_EQ(out.at("ok"), true) << "line " << v.line_number << ": " << out.dump();
    EXPECT_EQ(out.at("id"), v.line_number);
    expect_fields_match(out, v.expected, v.tolerance, op + " line " + std::to_string(v.line_number));
  }
}

TEST(LawOps, PrSectorDiscreteStepMatchesVectors) { check_op("pr_sector_discrete.step", 5); }
TEST(LawOps, PrSectorContinuousStepMatchesVectors) { check_op("pr_sector_continuous.step", 5); }
TEST(LawOps, BlockControlStepMatchesVectors) { check_op("block_control.step", 4); }
TEST(LawOps, FluxLoadObserverStepMatchesVectors) { check_op("flux_load_observer.step", 3); }

// The comparison itself must be able to fail: a last-digit-scale change at 1e-25 relative is
// caught at the 1e-30 tolerance, a flipped boolean and a different region string too.
TEST(LawOps, ComparisonDetectsMismatches) {
  const reference::ScopedDigits digits(50);
  const Json expected{{"u", "1.0"}, {"in_sector", true}, {"region", "outer"}};
  EXPECT_NONFATAL_FAILURE(
      expect_fields_match(Json{{"u", "1.00000000000000000000000001"}, {"in_sector", true}, {"region", "outer"}},
                          expected, "1e-30", "t"),
      "max-norm relative error");
  EXPECT_NONFATAL_FAILURE(
      expect_fields_match(Json{{"u", "1.0"}, {"in_sector", false}, {"region", "outer"}}, expected, "1e-30", "t"),
      "exact");
  EXPECT_NONFATAL_FAILURE(
      expect_fields_match(Json{{"u", "1.0"}, {"in_sector", true}, {"region", "inner"}}, expected, "1e-30", "t"),
      "exact");
}

Json request_of(const std::string& op) {
  auto vectors = load_vectors(op);
  return vectors.empty() ? Json::object() : vectors.front().request;
}

TEST(LawOps, InputErrorsNameTheField) {
  Json r = request_of("pr_sector_continuous.step");
  r.erase("sigma_prev");
  expect_eval_error(r, "missing_field", "sigma_prev");
  r = request_of("pr_sector_continuous.step");
  r["sigma_prev"] = 2;
  expect_eval_error(r, "out_of_range", "sigma_prev");
  r = request_of("pr_sector_continuous.step");
  r["x"] = Json::array({"1", "2", "3"});
  expect_eval_error(r, "wrong_dimension", "x");
  r = request_of("pr_sector_continuous.step");
  r["spec"] = request_of("pr_sector_discrete.step").at("spec");
  expect_eval_error(r, "wrong_law", "spec.law");
  r = request_of("pr_sector_discrete.step");
  r["sigma_prev"] = 0;  // meaningless without spec.alpha
  expect_eval_error(r, "unexpected_field", "sigma_prev");
  r = request_of("pr_sector_discrete.step");
  r["spec"]["alpha"] = "0.28";  // hysteresis needs the previous sigma
  expect_eval_error(r, "missing_field", "sigma_prev");
  r = request_of("pr_sector_discrete.step");
  r["xx"] = 1;
  expect_eval_error(r, "unknown_field", "xx");

  r = request_of("block_control.step");
  r["refs"]["omega_r"] = Json::array({"1", "2"});
  expect_eval_error(r, "wrong_dimension", "refs.omega_r");
  r = request_of("block_control.step");
  r["x"]["psi_alpha"] = "0";
  r["x"]["psi_beta"] = "0";
  expect_eval_error(r, "singular_flux", "x");
  r = request_of("block_control.step");
  r["x"].erase("theta");
  expect_eval_error(r, "missing_field", "x.theta");
  r = request_of("block_control.step");
  r["spec"]["u0"] = "-1";  // (k_i outside (0, 1) is deliberately not an input error: validate.cc)
  expect_eval_error(r, "out_of_range", "spec.u0");

  r = request_of("flux_load_observer.step");
  r["psi_hat"] = Json::array({"1"});
  expect_eval_error(r, "wrong_dimension", "psi_hat");
  r = request_of("flux_load_observer.step");
  r["u"].erase("u_beta");
  expect_eval_error(r, "missing_field", "u.u_beta");
}

// With spec.alpha the discrete op reports sigma and holds it in the band between alpha delta and
// delta. Vector line 23's state is in S_d with |s|/delta = 0.993 > 0.28: sigma_prev decides.
TEST(LawOps, DiscreteHysteresisHoldsSigmaInTheBand) {
  const reference::ScopedDigits digits(50);
  Json r;
  for (const auto& v : load_vectors("pr_sector_discrete.step")) {
    if (v.expected.at("in_sector") == true) r = v.request;
  }
  ASSERT_FALSE(r.is_null());
  r["spec"]["alpha"] = "0.28";
  r["sigma_prev"] = 1;
  const Json on = oracle::evaluate_line(r.dump());
  r["sigma_prev"] = 0;
  const Json off = oracle::evaluate_line(r.dump());
  ASSERT_EQ(on.at("ok"), true) << on.dump();
  ASSERT_EQ(off.at("ok"), true) << off.dump();
  EXPECT_EQ(on.at("sigma"), 1);
  EXPECT_EQ(off.at("sigma"), 0);
  EXPECT_EQ(on.at("in_sector"), true);
  EXPECT_EQ(oracle::read_scalar<reference::MpDyn>(off.at("u"), "u"), 0);
  EXPECT_NE(oracle::read_scalar<reference::MpDyn>(on.at("u"), "u"), 0);
}

// The same vectors through the installed command: `imsmc eval` with default digits.
TEST(LawOps, CliEvalServesTheLawOps) {
  std::string input;
  for (const char* op : {"pr_sector_discrete.step", "block_control.step", "flux_load_observer.step"}) {
    input += request_of(op).dump() + "\n";
  }
  const auto result = run_imsmc({"eval"}, input);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::istringstream lines(result.out);
  std::string line;
  int ok = 0;
  while (std::getline(lines, line)) ok += oracle::parse_json_exact(line).at("ok") == true ? 1 : 0;
  EXPECT_EQ(ok, 3) << result.out;
}

}  // namespace
}  // namespace imsmc::test::laws
