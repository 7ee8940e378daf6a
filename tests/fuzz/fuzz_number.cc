// Fuzz target `number`: a number literal as the spec and trace readers see it —
// reference::parse_exact and parse_scalar at every supported scalar. parse_exact must agree
// with parse_scalar on what is a literal, and a literal must read as a finite value.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::fuzz::number_target {

namespace {

constexpr const char* kTarget = "number";
namespace ref = imsmc::reference;

template <typename T>
void parse_as(std::string_view text, bool is_literal, const char* scalar) {
  std::string rejected;  // the InputError code, when parse_scalar rejects the text
  imsmc::fuzz::expect_success_or_input_error(kTarget, [&] {
    try {
      const T value = ref::parse_scalar<T>(text, "x");
      using std::isfinite;  // ADL finds the Boost multiprecision overloads
      if (!isfinite(value)) {
        imsmc::fuzz::report_finding(kTarget, std::string("parse_scalar<") + scalar + "> returned a non-finite value");
      }
      (void)ref::to_decimal(value);
      (void)ref::to_hex(value);
    } catch (const imsmc::InputError& e) {
      rejected = e.code();
      throw;
    }
  });
  // parse_exact and parse_scalar must agree on what a literal is; a literal may only be
  // rejected because it overflows the scalar.
  if (rejected.empty() && !is_literal) {
    imsmc::fuzz::report_finding(kTarget, std::string("parse_scalar<") + scalar + "> accepted text parse_exact rejects");
  }
  if (!rejected.empty() && is_literal && rejected != "out_of_range") {
    imsmc::fuzz::report_finding(kTarget, std::string("parse_scalar<") + scalar + "> rejected a literal with code " + rejected);
  }
}

}  // namespace

IMSMC_FUZZ_TARGET(kTarget) {
  const std::string text = imsmc::fuzz::text_input_at_default_digits(data, size);
  bool is_literal = false;
  imsmc::fuzz::expect_success_or_input_error(kTarget, [&] { is_literal = ref::parse_exact(text).has_value(); });
  parse_as<float>(text, is_literal, "float");
  parse_as<double>(text, is_literal, "double");
  parse_as<ref::Float128>(text, is_literal, "float128");
  parse_as<ref::Mp50>(text, is_literal, "mp50");
  parse_as<ref::MpDyn>(text, is_literal, "mpdyn");
  return 0;
}

}  // namespace imsmc::fuzz::number_target
