// One check of the `eval` service's error answers, shared by the op tests: a request that must
// be refused is answered {"ok": false, "error": {"code", "field"}} naming the offending field
// (docs/cli.md "eval"), evaluated in process at the CLI's default 50 digits.
#ifndef IMSMC_TESTS_SUPPORT_EVAL_ERRORS_HPP
#define IMSMC_TESTS_SUPPORT_EVAL_ERRORS_HPP

#include <gtest/gtest.h>

#include <string>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::test {

/// Expects `request` to be refused with error `code` naming `field`.
inline void expect_eval_error(const oracle::Json& request, const std::string& code, const std::string& field) {
  const reference::ScopedDigits digits(50);
  const oracle::Json out = oracle::evaluate_line(request.dump());
  ASSERT_EQ(out.at("ok"), false) << out.dump();
  EXPECT_EQ(out.at("error").at("code"), code) << out.dump();
  EXPECT_EQ(out.at("error").at("field"), field) << out.dump();
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_EVAL_ERRORS_HPP
