// Selectable precision: the laws instantiated at double and float128 reproduce the independent
// reference vectors (tests/data/reference-vectors.jsonl) to their own precision, and the eval
// ops give the same values at --digits 30 and 80.
// Tolerances: the laws' worst amplification of rounding on these vectors is below ~1e6 (the
// division by |Psi|^2 >= 0.1 Wb^2, the (sigma/T)(x2d - phi) cancellation, |u| ~ 1e1 from terms ~ 1e3
// in S Phi x + Kd delta); so the relative error is below 1e6 * u: double (u = 1.1e-16) -> 1e-9,
// float128 (u = 9.6e-35) -> 1e-27, 30 digits (u ~ 1e-30) -> 1e-23.
// The paper-1 design data are the vectors' 45-digit values, rounded once to the scalar.
#include <gtest/gtest.h>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/observers.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "law_vectors.hpp"

namespace imsmc::test::laws {
namespace {

template <typename T>
void check_all_laws_at(const std::string& tol) {
  const reference::ScopedDigits digits(50);  // for reading the expectations
  {
    const auto d = discrete_design_from<T>(design_vector("pr_sector_discrete", "100"));
    for (const auto& v : load_vectors("pr_sector_discrete.step")) {
      const auto step = reference::pr_sector_discrete_step(d, oracle::read_vector<T>(v.request.at("x"), "x"));
      expect_fields_match(pr_sector_discrete_outputs(step), v.expected, tol, reference::scalar_name<T>() + " line " + std::to_string(v.line_number));
    }
  }
  {
    const auto d = continuous_design_from<T>(design_vector("pr_sector_continuous", "0.1"));
    for (const auto& v : load_vectors("pr_sector_continuous.step")) {
      const auto step = reference::pr_sector_continuous_step(d, oracle::read_vector<T>(v.request.at("x"), "x"),
                                                             oracle::read_flag(v.request.at("sigma_prev"), "sigma_prev"));
      expect_fields_match(pr_sector_continuous_outputs(step), v.expected, tol, reference::scalar_name<T>() + " line " + std::to_string(v.line_number));
    }
  }
  for (const auto& v : load_vectors("block_control.step")) {
    const auto r = read_block_control_request<T>(v.request);
    expect_fields_match(block_control_outputs(reference::block_control_step(r.spec, r.in, r.refs)), v.expected, tol,
                        reference::scalar_name<T>() + " line " + std::to_string(v.line_number));
  }
  for (const auto& v : load_vectors("flux_load_observer.step")) {
    expect_fields_match(flux_load_observer_outputs<T>(v.request), v.expected, tol,
                        reference::scalar_name<T>() + " line " + std::to_string(v.line_number));
  }
}

TEST(LawPrecision, DoubleMatchesVectors) { check_all_laws_at<double>("1e-9"); }
TEST(LawPrecision, Float128MatchesVectors) { check_all_laws_at<reference::Float128>("1e-27"); }

TEST(LawPrecision, EvalOpsAgreeAcrossDigits) {
  for (const char* op : {"pr_sector_discrete.step", "pr_sector_continuous.step", "block_control.step",
                         "flux_load_observer.step"}) {
    for (const auto& v : load_vectors(op)) {
      Json low, high;
      {
        const reference::ScopedDigits digits(30);
        low = oracle::evaluate_line(v.request.dump());
      }
      {
        const reference::ScopedDigits digits(80);
        high = oracle::evaluate_line(v.request.dump());
      }
      ASSERT_EQ(low.at("ok"), true) << low.dump();
      ASSERT_EQ(high.at("ok"), true) << high.dump();
      const reference::ScopedDigits digits(80);
      expect_fields_match(low, v.expected, "1e-23", std::string(op) + " @30 line " + std::to_string(v.line_number));
      expect_fields_match(high, v.expected, "1e-30", std::string(op) + " @80 line " + std::to_string(v.line_number));
      high.erase("id");
      high.erase("ok");
      expect_fields_match(low, high, "1e-23", std::string(op) + " @30 vs @80");
    }
  }
}

}  // namespace
}  // namespace imsmc::test::laws
