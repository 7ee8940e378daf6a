// Exact reading and faithful writing of numbers at the working precision.
//
// Reading never goes through double: a decimal literal ("-1.5e-3", "0.1") or a hex-float literal
// ("0x1.8p+1", C99 %a syntax) is first turned into an exact rational, then rounded once, to
// nearest with ties to even, to the precision of the target scalar (IEEE subnormals included for
// double and Float128). Writing prints a decimal with the scalar's working digits.
#ifndef IMSMC_REFERENCE_NUMERIC_IO_HPP
#define IMSMC_REFERENCE_NUMERIC_IO_HPP

#include <boost/multiprecision/cpp_int.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference {

using Rational = boost::multiprecision::cpp_rational;
using BigInt = boost::multiprecision::cpp_int;

/// Parses a finite decimal or hex-float literal into an exact rational.
/// Accepted: optional sign, digits with optional '.', optional exponent (e/E decimal, p/P
/// binary for hex); decimal exponents are limited to |e| <= 100000.
/// Returns std::nullopt when the text is not such a literal (NaN, Inf, empty, junk).
std::optional<Rational> parse_exact(std::string_view text);

/// Rounds an exact rational to nearest (ties to even) at `precision` significand bits, with
/// `min_exponent` the exponent of the smallest normal number as in std::numeric_limits
/// (values below it lose precision gradually, as IEEE subnormals do; pass INT_MIN for none).
/// Returns the signed significand m and exponent e with value m * 2^e.
/// Overflow is the caller's business (check the exponent against the target's range).
struct BinaryValue {
  BigInt significand;  ///< signed, |significand| < 2^precision (or exactly 2^precision)
  long exponent;       ///< value = significand * 2^exponent
};
BinaryValue round_to_binary(const Rational& value, int precision, long min_exponent);

/// Converts an exact rational to T, correctly rounded to T's current precision.
/// @throws InputError("out_of_range", field, ...) when |value| overflows T.
template <typename T>
T from_rational(const Rational& value, const std::string& field = {});

/// Parses a literal (as parse_exact) and rounds it to T.
/// @throws InputError("not_a_number", field, ...) for text that is not a finite literal.
template <typename T>
T parse_scalar(std::string_view text, const std::string& field = {});

/// The exact rational value of a finite T (every binary floating-point value is one).
/// @throws InputError("not_finite", field, ...) for NaN or Inf.
template <typename T>
Rational to_rational(const T& value, const std::string& field = {});

/// Decimal rendering with `digits` significant digits (0: the scalar's working digits),
/// scientific notation, e.g. "1.0005473319348264987073393707107682815909534e+02".
/// NaN and infinities render as "nan", "inf", "-inf".
template <typename T>
std::string to_decimal(const T& value, int digits = 0);

/// Exact hex-float rendering ("0x1.8p+1", "-0x0p+0"); exact for every finite value.
template <typename T>
std::string to_hex(const T& value);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_NUMERIC_IO_HPP
