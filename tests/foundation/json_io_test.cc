// Exact JSON reading (oracle/json_io.hpp): float lexemes survive parsing, so numbers are never
// read through double; shapes and duplicate keys are rejected with the field named.
#include <gtest/gtest.h>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;
using reference::parse_scalar;
using reference::ScopedDigits;

template <typename F>
std::pair<std::string, std::string> error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.code(), e.field()};
  }
  return {"(no error)", ""};
}

TEST(JsonIo, FloatNumbersKeepTheirText) {
  const Json j = parse_json_exact(R"({"a": 0.1, "b": -1.5e-3, "c": 7, "d": "0.91"})");
  EXPECT_EQ(j["a"], "0.1");
  EXPECT_EQ(j["b"], "-1.5e-3");
  EXPECT_TRUE(j["c"].is_number_integer());
}

TEST(JsonIo, FortyDigitJsonNumberIsNotReadThroughDouble) {
  ScopedDigits digits(50);
  const Json j = parse_json_exact(R"({"x": 3.141592653589793238462643383279502884197})");
  const MpDyn x = read_scalar<MpDyn>(j["x"], "x");
  EXPECT_EQ(x, parse_scalar<MpDyn>("3.141592653589793238462643383279502884197"));
  EXPECT_NE(x, MpDyn(3.141592653589793));  // what a double detour would give
}

TEST(JsonIo, HugeIntegersAndStringsAreExact) {
  ScopedDigits digits(50);
  const Json j = parse_json_exact(R"([123456789012345678901234567890, "0x1.8p+1", 18446744073709551615])");
  EXPECT_EQ(read_scalar<MpDyn>(j[0], "v"), parse_scalar<MpDyn>("123456789012345678901234567890"));
  EXPECT_EQ(read_scalar<MpDyn>(j[1], "v"), MpDyn(3));
  EXPECT_EQ(read_scalar<MpDyn>(j[2], "v"), parse_scalar<MpDyn>("18446744073709551615"));
}

TEST(JsonIo, MalformedAndDuplicateInputIsRejected) {
  EXPECT_EQ(error_of([] { parse_json_exact("{\"a\": 1,}"); }).first, "invalid_json");
  EXPECT_EQ(error_of([] { parse_json_exact(""); }).first, "invalid_json");
  const auto dup = error_of([] { parse_json_exact(R"({"K": 1, "K": 2})"); });
  EXPECT_EQ(dup.first, "duplicate_key");
  EXPECT_EQ(dup.second, "K");
}

TEST(JsonIo, MatrixShapesAndTypesNameTheField) {
  const Json ragged = parse_json_exact(R"([["1","2"],["3"]])");
  EXPECT_EQ(error_of([&] { read_matrix<double>(ragged, "spec.A"); }),
            (std::pair<std::string, std::string>{"bad_dimension", "spec.A[1]"}));
  const Json bad = parse_json_exact(R"([["1","x"]])");
  EXPECT_EQ(error_of([&] { read_matrix<double>(bad, "A"); }),
            (std::pair<std::string, std::string>{"not_a_number", "A[0][1]"}));
  EXPECT_EQ(error_of([&] { read_scalar<double>(Json(true), "K"); }).first, "wrong_type");
  EXPECT_EQ(error_of([&] { read_vector<double>(Json::array(), "x"); }).first, "wrong_type");
  EXPECT_EQ(error_of([&] { read_flag(Json(2), "sigma_prev"); }).first, "out_of_range");
}

TEST(SpecIo, ValidationNamesTheField) {
  const char* base = R"({"law": "pr_sector_continuous", "A": [["0","1"],["0","-0.1"]],
    "B": [["0"],["182.655"]], "Q": [["100","0"],["0","100"]], "r": "0.91", "alpha": "0.28", "K": "45"})";
  Json ok = parse_json_exact(base);
  EXPECT_NO_THROW(read_spec<double>(ok, "spec"));
  auto with = [&](const char* key, const Json& v) {
    Json j = ok;
    j[key] = v;
    return error_of([&] { read_spec<double>(j, "spec"); });
  };
  EXPECT_EQ(with("r", "1"), (std::pair<std::string, std::string>{"out_of_range", "spec.r"}));
  EXPECT_EQ(with("alpha", "0"), (std::pair<std::string, std::string>{"out_of_range", "spec.alpha"}));
  EXPECT_EQ(with("K", "-1").second, "spec.K");
  EXPECT_EQ(with("Q", parse_json_exact(R"([["1","2"],["2","1"]])")),
            (std::pair<std::string, std::string>{"not_positive_definite", "spec.Q"}));
  EXPECT_EQ(with("Q", parse_json_exact(R"([["1","0.5"],["0.4","1"]])")).first, "not_symmetric");
  EXPECT_EQ(with("A", parse_json_exact(R"([["0","1","2"],["0","1","2"]])")),
            (std::pair<std::string, std::string>{"bad_dimension", "spec.A"}));
  EXPECT_EQ(with("B", parse_json_exact(R"([["0","1"],["1","0"]])")).second, "spec.B");
  EXPECT_EQ(with("alpah", "0.3"), (std::pair<std::string, std::string>{"unknown_field", "spec.alpah"}));
  EXPECT_EQ(with("law", "pr_sector"), (std::pair<std::string, std::string>{"unknown_law", "spec.law"}));
}

TEST(SpecIo, MotorValidation) {
  Json m = parse_json_exact(
      R"({"Rs":"14","Ls":"0.4","M":"0.377","Rr":"10.1","Lr":"0.4128","np":"2","J":"0.01"})");
  EXPECT_NO_THROW(read_motor<double>(m, "motor"));
  Json leak = m;
  leak["M"] = "0.5";  // Ls Lr = 0.165 < M^2 = 0.25
  EXPECT_EQ(error_of([&] { read_motor<double>(leak, "motor"); }).second, "motor.M");
  Json neg = m;
  neg["Ls"] = "-0.4";
  EXPECT_EQ(error_of([&] { read_motor<double>(neg, "motor"); }).second, "motor.Ls");
  Json frac = m;
  frac["np"] = "1.5";
  EXPECT_EQ(error_of([&] { read_motor<double>(frac, "motor"); }).second, "motor.np");
  Json missing = m;
  missing.erase("J");
  EXPECT_EQ(error_of([&] { read_motor<double>(missing, "motor"); }),
            (std::pair<std::string, std::string>{"missing_field", "motor.J"}));
}

}  // namespace
}  // namespace imsmc::oracle
