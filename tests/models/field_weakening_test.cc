// Field weakening ([P1 field weakening]): closed-form values, continuity at rated speed and the
// input errors of the reference, the production function's values and faults, and the eval op
// `foc.flux_reference` in process and through the real `imsmc eval`.
// Expected values are closed forms: psi_rated w_r/|w| with quotients exact in binary (150/300)
// or compared with the exact rational 1/3 at 50 digits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/production/field_weakening.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/field_weakening.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/eval_errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::test::models {
namespace {

using oracle::Json;
using production::Status;
using reference::Mp50;
using reference::MpDyn;

Mp50 reference_flux(const char* psi, const char* wr, const char* w) {
  return reference::field_weakening_flux_reference(Mp50(psi), Mp50(wr), Mp50(w));
}

TEST(FieldWeakening, ReferenceClosedForms) {
  EXPECT_EQ(reference_flux("0.9", "150", "0"), Mp50("0.9"));     // standstill
  EXPECT_EQ(reference_flux("0.9", "150", "100"), Mp50("0.9"));   // below rated: held
  EXPECT_EQ(reference_flux("0.9", "150", "-150"), Mp50("0.9"));  // at rated, both signs
  EXPECT_EQ(reference_flux("0.9", "150", "150"), Mp50("0.9"));
  EXPECT_EQ(reference_flux("1", "150", "300"), Mp50("0.5"));     // twice rated: half
  EXPECT_EQ(reference_flux("1", "150", "-300"), Mp50("0.5"));
  using std::abs;
  // 1/3 is not exact in binary: one rounding of the quotient and of the product at 50 digits.
  EXPECT_LE(abs(reference_flux("1", "150", "450") - Mp50(1) / Mp50(3)), Mp50("1e-49"));
}

// Approaching rated speed from above, psi_ref = psi_rated/(1 + e) -> psi_rated, within the
// Lipschitz bound psi_rated e (|d psi/d w| <= psi_rated/w_r).
TEST(FieldWeakening, ReferenceIsContinuousAtRatedSpeed) {
  const Mp50 psi("0.8"), wr("157.07963");
  for (int k = 1; k <= 40; k += 3) {
    const Mp50 e = pow(Mp50(10), -k);
    const Mp50 got = reference::field_weakening_flux_reference(psi, wr, Mp50(wr * (1 + e)));
    using std::abs;
    EXPECT_LE(abs(got - psi / (1 + e)), Mp50("1e-48")) << "e = 1e-" << k;
    EXPECT_LE(psi - got, psi * e + Mp50("1e-48")) << "e = 1e-" << k;  // psi e/(1 + e), rounded
    EXPECT_GT(psi - got, 0) << "e = 1e-" << k;
  }
}

void expect_input_error(const Mp50& psi, const Mp50& wr, const Mp50& w, const std::string& code,
                        const std::string& field) {
  try {
    (void)reference::field_weakening_flux_reference(psi, wr, w);
    ADD_FAILURE() << "no error for field " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), code);
    EXPECT_EQ(e.field(), field);
  }
}

TEST(FieldWeakening, ReferenceRejectsBadParameters) {
  const Mp50 inf = std::numeric_limits<Mp50>::infinity();
  expect_input_error(Mp50(0), Mp50(150), Mp50(1), "out_of_range", "psi_rated");
  expect_input_error(Mp50(-1), Mp50(150), Mp50(1), "out_of_range", "psi_rated");
  expect_input_error(Mp50(1), Mp50(0), Mp50(1), "out_of_range", "omega_rated");
  expect_input_error(Mp50(1), Mp50(-150), Mp50(1), "out_of_range", "omega_rated");
  expect_input_error(inf, Mp50(150), Mp50(1), "not_finite", "psi_rated");
  expect_input_error(Mp50(1), Mp50(150), inf, "not_finite", "omega");
}

template <typename T>
void expect_production_values() {
  using production::field_weakening_flux_reference;
  const auto below = field_weakening_flux_reference<T>(T(0.9), T(150), T(-100));
  EXPECT_EQ(below.status, Status::kOk);
  EXPECT_EQ(below.psi_ref, T(0.9));  // returned exactly
  const auto twice = field_weakening_flux_reference<T>(T(1), T(150), T(300));
  EXPECT_EQ(twice.status, Status::kOk);
  EXPECT_EQ(twice.psi_ref, T(0.5));  // 150/300 and 1 * 0.5 are exact
  // Just above rated speed: psi_rated (1 - 2u) up to two roundings, never above psi_rated.
  const T wr = T(157.07963);
  const T psi = T(0.8);
  const auto next = field_weakening_flux_reference<T>(psi, wr, std::nextafter(wr, T(1e9)));
  EXPECT_EQ(next.status, Status::kOk);
  EXPECT_LE(next.psi_ref, psi);
  EXPECT_GE(next.psi_ref, psi - T(4) * std::numeric_limits<T>::epsilon() * psi);
}

TEST(FieldWeakening, ProductionValuesFloatAndDouble) {
  expect_production_values<float>();
  expect_production_values<double>();
}

template <typename T>
void expect_production_faults() {
  using production::field_weakening_flux_reference;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  for (const auto& [psi, wr] : {std::pair<T, T>{T(0), T(150)}, {T(-1), T(150)}, {T(1), T(0)}, {T(1), T(-150)},
                                {nan, T(150)}, {T(1), nan}, {inf, T(150)}, {T(1), inf}}) {
    const auto out = field_weakening_flux_reference<T>(psi, wr, T(10));
    EXPECT_EQ(out.status, Status::kInvalidGains) << psi << " " << wr;
    EXPECT_EQ(out.psi_ref, T(0));
  }
  for (const T w : {nan, inf, -inf}) {
    const auto out = field_weakening_flux_reference<T>(T(1), T(150), w);
    EXPECT_EQ(out.status, Status::kNonFiniteInput);
    EXPECT_EQ(out.psi_ref, T(0));
  }
}

TEST(FieldWeakening, ProductionFaultsGiveTheSafeOutput) {
  expect_production_faults<float>();
  expect_production_faults<double>();
  static_assert(noexcept(production::field_weakening_flux_reference<float>(1.f, 1.f, 1.f)));
}

Json request(const char* psi, const char* wr, const char* w) {
  return Json{{"id", 1}, {"op", "foc.flux_reference"}, {"psi_rated", psi}, {"omega_rated", wr}, {"omega", w}};
}

TEST(FieldWeakening, EvalOpInputErrorsNameTheField) {
  expect_eval_error(request("0", "150", "1"), "out_of_range", "psi_rated");
  expect_eval_error(request("1", "-150", "1"), "out_of_range", "omega_rated");
  expect_eval_error(request("1", "150", "x"), "not_a_number", "omega");
  Json r = request("1", "150", "1");
  r.erase("omega");
  expect_eval_error(r, "missing_field", "omega");
  r = request("1", "150", "1");
  r["psi"] = "1";
  expect_eval_error(r, "unknown_field", "psi");
}

// Through the binary at its default 50 digits: 0.5 at twice rated speed, psi_rated below it,
// 1/3 at three times rated (compared with the exact rational), and an error line.
TEST(FieldWeakening, CliEvalServesTheOp) {
  const std::string input = request("1", "150", "300").dump() + "\n" + request("0.9", "150", "-100").dump() + "\n" +
                            request("1", "150", "-450").dump() + "\n" + request("1", "0", "1").dump() + "\n";
  const auto result = run_imsmc({"eval"}, input);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  std::istringstream lines(result.out);
  std::string line[4];
  for (auto& l : line) ASSERT_TRUE(std::getline(lines, l)) << result.out;
  const reference::ScopedDigits digits(50);
  auto psi_of = [](const std::string& l) {
    const Json j = oracle::parse_json_exact(l);
    EXPECT_EQ(j.at("ok"), true) << l;
    return oracle::read_scalar<MpDyn>(j.at("psi_ref"), "psi_ref");
  };
  EXPECT_EQ(psi_of(line[0]), MpDyn("0.5"));
  using std::abs;  // 50 printed digits do not round-trip every binary digit of 0.9: 1e-49
  EXPECT_LE(abs(psi_of(line[1]) - MpDyn("0.9")), MpDyn("1e-49"));
  EXPECT_LE(abs(psi_of(line[2]) - MpDyn(1) / MpDyn(3)), MpDyn("1e-49"));
  const Json e = oracle::parse_json_exact(line[3]);
  EXPECT_EQ(e.at("ok"), false);
  EXPECT_EQ(e.at("error").at("field"), "omega_rated");
}

}  // namespace
}  // namespace imsmc::test::models
