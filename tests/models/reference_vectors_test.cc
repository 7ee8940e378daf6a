// motor.* eval ops against the independent reference vectors.
//
// Provenance of the expected values: tests/data/reference-vectors.jsonl, computed by a
// 60-digit mpmath transcription of [P2 (4)] (derived torque factor, no printed
// M), independent of this project; each line carries its own relative tolerance (1e-30 for
// rhs and discrete step, 1e-28 for the integrated flow), applied here per component with the
// floor 1e-30 (no expected component is smaller than 1e-3, so the floor never decides).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/compare.hpp"
#include "support/test_data.hpp"

namespace {

using imsmc::oracle::Json;
using imsmc::reference::MpDyn;

/// Compares every leaf of `expected` (nested objects of decimal strings) with `actual`.
void expect_close(const Json& actual, const Json& expected, const MpDyn& tol,
                  const std::string& path) {
  if (expected.is_object()) {
    ASSERT_TRUE(actual.is_object()) << path;
    for (const auto& [key, value] : expected.items()) {
      ASSERT_TRUE(actual.contains(key)) << path << "." << key << " missing in " << actual.dump();
      expect_close(actual.at(key), value, tol, path + "." + key);
    }
    return;
  }
  ASSERT_TRUE(actual.is_string()) << path << " = " << actual.dump();
  const auto a = imsmc::reference::parse_scalar<MpDyn>(actual.get<std::string>());
  const auto e = imsmc::reference::parse_scalar<MpDyn>(expected.get<std::string>());
  EXPECT_TRUE(imsmc::test::rel_close(a, e, tol, MpDyn("1e-30"), path));
}

TEST(MotorReferenceVectors, AllMotorOpsMatchIndependentValues) {
  const imsmc::reference::ScopedDigits digits(50);  // the eval service's default precision
  int checked = 0;
  for (const imsmc::test::DataLine& line : imsmc::test::reference_vector_lines()) {
    const Json entry = imsmc::oracle::parse_json_exact(line.text);
    const std::string op = entry.at("request").at("op").get<std::string>();
    if (op.rfind("motor.", 0) != 0) continue;
    const Json result = imsmc::oracle::evaluate_line(entry.at("request").dump());
    ASSERT_TRUE(result.value("ok", false)) << op << ": " << result.dump();
    const MpDyn tol = imsmc::reference::parse_scalar<MpDyn>(entry.at("tolerance").get<std::string>());
    expect_close(result, entry.at("expected"), tol, op);
    ++checked;
  }
  // 4 discrete steps, 4 right-hand sides, 1 flow in the file as delivered.
  EXPECT_EQ(checked, 9);
}

TEST(MotorOps, InvalidInputNamesTheField) {
  const imsmc::reference::ScopedDigits digits(50);
  const std::string motor =
      R"("motor": {"Rs": "14", "Ls": "0.4", "M": "0.377", "Rr": "10.1", "Lr": "0.4128", "np": "2", "J": "0.01"})";
  const std::string state =
      R"("x": {"omega": "1", "psi_alpha": "0.1", "psi_beta": "0", "i_alpha": "1", "i_beta": "0", "theta": "0"}, "u": {"u_alpha": "1", "u_beta": "0"}, "TL": "0")";
  struct Case {
    std::string request, field;
  };
  const Case cases[] = {
      {R"({"op": "motor.continuous_flow", )" + motor + R"(, "T": "0", )" + state + "}", "T"},
      {R"({"op": "motor.discrete_step", )" + motor + R"(, "T": "-1e-3", )" + state + "}", "T"},
      {R"({"op": "motor.discrete_step", "motor": {"Rs": "14", "Ls": "0", "M": "0.377", "Rr": "10.1", "Lr": "0.4128", "np": "2", "J": "0.01"}, "T": "1e-3", )" +
           state + "}",
       "motor.Ls"},
      {R"({"op": "motor.continuous_rhs", "motor": {"Rs": "14", "Ls": "0.4", "M": "0.41", "Rr": "10.1", "Lr": "0.4128", "np": "2", "J": "0.01"}, )" +
           state + "}",
       "motor.M"},
      {R"({"op": "motor.continuous_rhs", )" + motor +
           R"(, "x": {"omega": "1", "psi_alpha": "0.1", "psi_beta": "0", "i_alpha": "1", "i_beta": "0"}, "u": {"u_alpha": "1", "u_beta": "0"}, "TL": "0"})",
       "x.theta"},
      {R"({"op": "motor.continuous_rhs", )" + motor +
           R"(, "x": {"omega": "1", "psi_alpha": "0.1", "psi_beta": "0", "i_alpha": "1", "i_beta": "0", "theta": "0"}, "u": {"u_alpha": "nan", "u_beta": "0"}, "TL": "0"})",
       "u.u_alpha"},
  };
  for (const Case& c : cases) {
    const Json result = imsmc::oracle::evaluate_line(c.request);
    EXPECT_FALSE(result.value("ok", true)) << c.request;
    ASSERT_TRUE(result.contains("error")) << result.dump();
    EXPECT_EQ(result.at("error").value("field", std::string()), c.field) << result.dump();
  }
}

}  // namespace
