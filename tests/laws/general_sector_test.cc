// The general PR-sliding sector ([P1 (11)-(24)]): the eval op `sector.general` in process and
// through the real `imsmc eval`, against a 2 x 2 closed form, and its input errors.
//
// Closed form (independent of any eigensolver): a symmetric 2 x 2 Omega with eigenvalues
// l+ > 0 > l- has the spectral projectors E+ = (Omega - l- I)/(l+ - l-), E- = (l+ I - Omega)/(l+ - l-),
// so P1 = l+ E+ and P2 = -l- E-. The example A = [[0, 1/2], [1, -1]], P = diag(2, 1),
// R = diag(1, 0) gives Omega = P A + A^T P + R = [[1, 2], [2, -2]], l = -1/2 -+ sqrt(9/4 + 4) =
// {-3, 2}, P1 = (2/5) [[4, 2], [2, 1]] = [[1.6, 0.8], [0.8, 0.4]],
// P2 = (3/5) [[1, -2], [-2, 4]] = [[0.6, -1.2], [-1.2, 2.4]]: every value is an exact decimal.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/reference/general_sector.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/eval_errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::test::laws {
namespace {

using oracle::Json;
using reference::MpDyn;

/// A JSON matrix of decimal strings (nlohmann would read nested pairs of strings as an object).
Json matrix(const std::vector<std::vector<const char*>>& rows) {
  Json out = Json::array();
  for (const auto& row : rows) {
    Json r = Json::array();
    for (const char* v : row) r.push_back(v);
    out.push_back(r);
  }
  return out;
}

Json example_request() {
  return Json{{"id", 1},
              {"op", "sector.general"},
              {"A", matrix({{"0", "0.5"}, {"1", "-1"}})},
              {"P", matrix({{"2", "0"}, {"0", "1"}})},
              {"R", matrix({{"1", "0"}, {"0", "0"}})}};
}

MpDyn value(const Json& j) { return oracle::read_scalar<MpDyn>(j, "answer"); }

// The answer is printed with 50 digits; the closed-form values are exact decimals of magnitude
// <= 3, and the eigensolver's error is a few n u ||Omega|| ~ 1e-49, so 1e-45 is ample and still
// 40 orders below any wrong split.
constexpr const char* kTolerance = "1e-45";

void expect_matrix(const Json& got, const std::vector<std::vector<const char*>>& expected, const std::string& what) {
  ASSERT_EQ(got.size(), expected.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(got[i].size(), expected[i].size()) << what;
    for (std::size_t j = 0; j < expected[i].size(); ++j) {
      using std::abs;
      EXPECT_LE(abs(value(got[i][j]) - MpDyn(expected[i][j])), MpDyn(kTolerance))
          << what << "[" << i << "][" << j << "] = " << got[i][j];
    }
  }
}

void expect_closed_form(const Json& out) {
  ASSERT_EQ(out.at("ok"), true) << out.dump();
  expect_matrix(out.at("Omega"), {{"1", "2"}, {"2", "-2"}}, "Omega");
  expect_matrix(Json::array({out.at("eigenvalues")}), {{"-3", "2"}}, "eigenvalues");  // ascending
  expect_matrix(out.at("P1"), {{"1.6", "0.8"}, {"0.8", "0.4"}}, "P1");
  expect_matrix(out.at("P2"), {{"0.6", "-1.2"}, {"-1.2", "2.4"}}, "P2");
}

TEST(GeneralSector, TwoByTwoSplitMatchesTheClosedForm) {
  const reference::ScopedDigits digits(50);
  expect_closed_form(oracle::evaluate_line(example_request().dump()));
}

// x = e1: s^2 = P1[0][0] = 1.6 > delta^2 = 0.6 (x^T Omega x = 1 > 0, outside (11));
// x = e2: 0.4 < 2.4 (x^T Omega x = -2 < 0, inside).
TEST(GeneralSector, MembershipFollowsTheQuadraticForms) {
  const reference::ScopedDigits digits(50);
  Json r = example_request();
  r["x"] = Json::array({"1", "0"});
  Json out = oracle::evaluate_line(r.dump());
  ASSERT_EQ(out.at("ok"), true) << out.dump();
  EXPECT_EQ(out.at("in_sector"), false);
  expect_matrix(Json::array({Json::array({out.at("s2"), out.at("delta2")})}), {{"1.6", "0.6"}}, "s2, delta2");
  r["x"] = Json::array({"0", "1"});
  out = oracle::evaluate_line(r.dump());
  ASSERT_EQ(out.at("ok"), true) << out.dump();
  EXPECT_EQ(out.at("in_sector"), true);
  expect_matrix(Json::array({Json::array({out.at("s2"), out.at("delta2")})}), {{"0.4", "2.4"}}, "s2, delta2");
}

// The same request through the installed command, at its default 50 digits.
TEST(GeneralSector, CliEvalServesTheOp) {
  Json r = example_request();
  r["x"] = Json::array({"0", "1"});
  const auto result = run_imsmc({"eval"}, r.dump() + "\n");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  const reference::ScopedDigits digits(50);
  const Json out = oracle::parse_json_exact(result.out.substr(0, result.out.find('\n')));
  EXPECT_EQ(out.at("id"), 1);
  expect_closed_form(out);
  EXPECT_EQ(out.at("in_sector"), true);
}

TEST(GeneralSector, InputErrorsNameTheField) {
  Json r = example_request();
  r["A"] = matrix({{"0", "1"}});
  expect_eval_error(r, "bad_dimension", "A");  // 1 x 2, not square
  r = example_request();
  r["P"] = matrix({{"1"}});
  expect_eval_error(r, "bad_dimension", "P");  // 1 x 1 against a 2 x 2 A
  r = example_request();
  r["P"][0][1] = "0.1";
  expect_eval_error(r, "not_symmetric", "P");
  r = example_request();
  r["P"][1][1] = "-1";
  expect_eval_error(r, "not_positive_definite", "P");
  r = example_request();
  r["R"] = matrix({{"1", "0", "0"}, {"0", "0", "0"}, {"0", "0", "0"}});
  expect_eval_error(r, "bad_dimension", "R");
  r = example_request();
  r["R"][1][0] = "0.5";
  expect_eval_error(r, "not_symmetric", "R");
  r = example_request();
  r["R"][1][1] = "-1e-10";  // far above the rounding level 64 n u ||R||_F ~ 1e-47
  expect_eval_error(r, "not_positive_semidefinite", "R");
  r = example_request();
  r["x"] = Json::array({"1", "2", "3"});
  expect_eval_error(r, "wrong_dimension", "x");
  r = example_request();
  r["C"] = matrix({{"1", "0"}});
  expect_eval_error(r, "unknown_field", "C");
  r = example_request();
  r.erase("R");
  expect_eval_error(r, "missing_field", "R");
}

// A negative eigenvalue of R at the rounding level is accepted (R is PSD to working precision).
TEST(GeneralSector, RoundingLevelNegativeEigenvalueOfRIsAccepted) {
  Json r = example_request();
  r["R"][1][1] = "-1e-60";
  const reference::ScopedDigits digits(50);
  EXPECT_EQ(oracle::evaluate_line(r.dump()).at("ok"), true);
}

// The error answer through the binary: one JSON line, the service exits 0 and goes on.
TEST(GeneralSector, CliAnswersAnInvalidRequestWithTheErrorObject) {
  Json bad = example_request();
  bad["P"][1][1] = "-1";
  const auto result = run_imsmc({"eval"}, bad.dump() + "\n" + example_request().dump() + "\n");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::istringstream lines(result.out);
  std::string first, second;
  ASSERT_TRUE(std::getline(lines, first));
  ASSERT_TRUE(std::getline(lines, second));
  const Json e = oracle::parse_json_exact(first);
  EXPECT_EQ(e.at("ok"), false);
  EXPECT_EQ(e.at("error").at("code"), "not_positive_definite");
  EXPECT_EQ(e.at("error").at("field"), "P");
  EXPECT_EQ(oracle::parse_json_exact(second).at("ok"), true);
}

}  // namespace
}  // namespace imsmc::test::laws
