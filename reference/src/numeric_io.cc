// Exact number reading and writing; see numeric_io.hpp for the contract.
#include "imsmc/reference/numeric_io.hpp"

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <climits>
#include <cstdio>
#include <limits>

#include "imsmc/reference/errors.hpp"

namespace imsmc::reference {
namespace {

// Decimal exponents up to +-5000 cover float128 with its subnormals (1e-4966); beyond, the exact
// rational of 10^e costs time quadratic in e when it is rounded (1e-100000 took 1.7 s).
constexpr long kMaxDecimalExponent = 5000;
// Longest literal read [characters]: 1000 significant digits (the largest --digits) with sign,
// point and exponent fit; the digit loop is quadratic, so this also bounds the reading time.
constexpr std::size_t kMaxLiteralChars = 1200;
constexpr long kMaxBinaryExponent = 20000;  // float128 subnormals reach 2^-16494

bool is_digit(char c) { return c >= '0' && c <= '9'; }

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Reads an optionally signed decimal exponent; false on junk or magnitude above `limit`.
bool read_exponent(std::string_view s, std::size_t& pos, long limit, long& out) {
  bool negative = false;
  if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) negative = s[pos++] == '-';
  if (pos >= s.size() || !is_digit(s[pos])) return false;
  long value = 0;
  while (pos < s.size() && is_digit(s[pos])) {
    value = value * 10 + (s[pos++] - '0');
    if (value > limit) return false;
  }
  out = negative ? -value : value;
  return true;
}

BigInt pow2(long k) { return BigInt(1) << static_cast<unsigned>(k); }

BigInt pow10(long k) { return boost::multiprecision::pow(BigInt(10), static_cast<unsigned>(k)); }

// floor(log2(n/d)) for positive integers n, d.
long floor_log2(const BigInt& n, const BigInt& d) {
  long e = static_cast<long>(boost::multiprecision::msb(n)) -
           static_cast<long>(boost::multiprecision::msb(d));
  const bool below = e >= 0 ? n < (d << static_cast<unsigned>(e))
                            : (n << static_cast<unsigned>(-e)) < d;
  return below ? e - 1 : e;
}

// Exact integer -> T for |n| < 2^precision(T): chunks of 32 bits, every partial sum exact.
template <typename T>
T from_bigint(const BigInt& n) {
  BigInt magnitude = abs(n);
  const unsigned bits = magnitude == 0 ? 0 : boost::multiprecision::msb(magnitude) + 1;
  T result = 0;
  for (int shift = static_cast<int>((bits + 31) / 32) * 32 - 32; shift >= 0; shift -= 32) {
    const auto chunk =
        static_cast<unsigned long>((magnitude >> static_cast<unsigned>(shift)) & 0xffffffffUL);
    result = ldexp(result, 32) + T(chunk);
  }
  return n < 0 ? T(-result) : result;
}

// The exponents of numeric_limits: a normal T is 2^(e-1) <= |x| < 2^e with min <= e <= max.
struct ExponentRange {
  long min, max;
};

template <typename T>
ExponentRange exponent_range() {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double> ||
                std::is_same_v<T, Float128>) {
    return {std::numeric_limits<T>::min_exponent, std::numeric_limits<T>::max_exponent};
  } else {
    return {LONG_MIN, LONG_MAX};  // MPFR and cpp_bin_float: exponent range far beyond any input literal
  }
}

template <typename T>
int bits_of() {
  if constexpr (std::is_same_v<T, float>) {
    return std::numeric_limits<float>::digits;
  } else {
    return precision_bits<T>();
  }
}

// The digits of a literal from `pos` (base 16 or 10, at most one point, at least one digit),
// then an optional exponent after `marker` (either case, at most max_exponent), to the end of s:
// value = mantissa * radix^scale, each fraction digit lowering scale by point_shift.
struct Numeral {
  BigInt mantissa = 0;
  long scale = 0;
};

std::optional<Numeral> read_numeral(std::string_view s, std::size_t pos, int base, long point_shift, char marker,
                                    long max_exponent) {
  Numeral n;
  std::size_t digits = 0;
  bool seen_point = false;
  for (; pos < s.size(); ++pos) {
    if (s[pos] == '.' && !seen_point) {
      seen_point = true;
      continue;
    }
    const int d = base == 16 ? hex_value(s[pos]) : (is_digit(s[pos]) ? s[pos] - '0' : -1);
    if (d < 0) break;
    n.mantissa = n.mantissa * base + d;
    ++digits;
    if (seen_point) n.scale -= point_shift;
  }
  if (digits == 0) return std::nullopt;
  const char upper = static_cast<char>(marker - 'a' + 'A');
  if (pos < s.size() && (s[pos] == marker || s[pos] == upper)) {
    long e = 0;
    if (!read_exponent(s, ++pos, max_exponent, e)) return std::nullopt;
    n.scale += e;
  }
  if (pos != s.size()) return std::nullopt;
  return n;
}

using std::abs;
using std::floor;
using std::frexp;
using std::isfinite;
using std::ldexp;
using std::signbit;

}  // namespace

std::optional<Rational> parse_exact(std::string_view s) {
  if (s.size() > kMaxLiteralChars) return std::nullopt;
  std::size_t pos = 0;
  bool negative = false;
  if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) negative = s[pos++] == '-';
  Rational value;
  if (s.size() - pos >= 2 && s[pos] == '0' && (s[pos + 1] == 'x' || s[pos + 1] == 'X')) {
    const auto n = read_numeral(s, pos + 2, 16, 4, 'p', kMaxBinaryExponent);  // mantissa * 2^scale
    if (!n) return std::nullopt;
    value = n->scale >= 0 ? Rational(n->mantissa * pow2(n->scale)) : Rational(n->mantissa, pow2(-n->scale));
  } else {
    const auto n = read_numeral(s, pos, 10, 1, 'e', kMaxDecimalExponent);  // mantissa * 10^scale
    if (!n) return std::nullopt;
    const long max_scale = kMaxDecimalExponent + static_cast<long>(kMaxLiteralChars);
    if (n->scale > max_scale || n->scale < -max_scale) return std::nullopt;
    value = n->scale >= 0 ? Rational(n->mantissa * pow10(n->scale)) : Rational(n->mantissa, pow10(-n->scale));
  }
  return negative ? Rational(-value) : value;
}

BinaryValue round_to_binary(const Rational& value, int precision, long min_exponent) {
  if (value == 0) return {BigInt(0), 0};
  const BigInt n = abs(boost::multiprecision::numerator(value));
  const BigInt d = boost::multiprecision::denominator(value);
  const long e = floor_log2(n, d);  // 2^e <= |value| < 2^(e+1)
  long shift = e - precision + 1;   // exponent of the last kept bit
  if (min_exponent != LONG_MIN) shift = std::max(shift, min_exponent - precision);
  BigInt num = shift < 0 ? BigInt(n << static_cast<unsigned>(-shift)) : n;
  BigInt den = shift > 0 ? BigInt(d << static_cast<unsigned>(shift)) : d;
  BigInt q, r;
  boost::multiprecision::divide_qr(num, den, q, r);
  const BigInt twice_r = r << 1;
  if (twice_r > den || (twice_r == den && boost::multiprecision::bit_test(q, 0))) ++q;
  if (value < 0) q = -q;
  return {q, shift};
}

template <typename T>
T from_rational(const Rational& value, const std::string& field) {
  const ExponentRange range = exponent_range<T>();
  const BinaryValue b = round_to_binary(value, bits_of<T>(), range.min);
  if (b.significand == 0) return value < 0 ? T(-T(0)) : T(0);
  const long top = b.exponent + static_cast<long>(boost::multiprecision::msb(abs(b.significand)));
  if (top >= range.max) {
    throw InputError("out_of_range", field, "magnitude overflows the working precision");
  }
  return ldexp(from_bigint<T>(b.significand), static_cast<int>(b.exponent));
}

template <typename T>
T parse_scalar(std::string_view text, const std::string& field) {
  if (text.size() > kMaxLiteralChars) {
    throw InputError("too_long", field,
                     "number literal of " + std::to_string(text.size()) + " characters exceeds the limit of " +
                         std::to_string(kMaxLiteralChars));
  }
  const std::optional<Rational> exact = parse_exact(text);
  if (!exact) {
    throw InputError("not_a_number", field,
                     "expected a finite decimal or hex-float literal, got \"" +
                         std::string(text.substr(0, 64)) + "\"");
  }
  T result = from_rational<T>(*exact, field);
  if (result == 0 && !text.empty() && text[0] == '-') result = -T(0);
  return result;
}

template <typename T>
Rational to_rational(const T& value, const std::string& field) {
  if (!isfinite(value)) throw InputError("not_finite", field, "value is NaN or infinite");
  if (value == 0) return Rational(0);
  int e = 0;
  T f = frexp(value, &e);  // |f| in [0.5, 1)
  const int p = bits_of<T>();
  T m = ldexp(abs(f), p);  // an integer below 2^p, exact
  BigInt n = 0;
  int chunk_index = 0;
  while (m != 0) {
    const T hi = floor(ldexp(m, -32));
    const T lo = m - ldexp(hi, 32);  // exact: the low 32 bits
    n += BigInt(static_cast<unsigned long>(lo)) << (32 * chunk_index++);
    m = hi;
  }
  if (f < 0) n = -n;
  const long exponent = static_cast<long>(e) - p;
  return exponent >= 0 ? Rational(n * pow2(exponent)) : Rational(n, pow2(-exponent));
}

template <typename T>
std::string to_decimal(const T& value, int digits) {
  if (digits <= 0) digits = std::is_same_v<T, float> ? 9 : working_digits<T>();
  if (value != value) return "nan";
  if (!isfinite(value)) return value < 0 ? "-inf" : "inf";
  const bool negative = signbit(value);
  const Rational q = abs(to_rational(value));
  std::string mantissa;
  long exponent10 = 0;
  if (q == 0) {
    mantissa.assign(static_cast<std::size_t>(digits), '0');
  } else {
    // Estimate floor(log10 q) from log2, then correct it exactly.
    const BigInt n = boost::multiprecision::numerator(q);
    const BigInt d = boost::multiprecision::denominator(q);
    exponent10 = static_cast<long>(std::floor(static_cast<double>(floor_log2(n, d)) * 0.30102999566398120));
    auto scaled = [&](long e10) {  // q * 10^(digits-1-e10) as a rational
      const long k = digits - 1 - e10;
      return k >= 0 ? Rational(q * pow10(k)) : Rational(q / pow10(-k));
    };
    Rational s = scaled(exponent10);
    while (s >= Rational(pow10(digits))) s = scaled(++exponent10);
    while (s < Rational(pow10(digits - 1))) s = scaled(--exponent10);
    BigInt qi, r;
    boost::multiprecision::divide_qr(boost::multiprecision::numerator(s),
                                     boost::multiprecision::denominator(s), qi, r);
    const BigInt twice_r = r << 1;
    const BigInt den = boost::multiprecision::denominator(s);
    if (twice_r > den || (twice_r == den && boost::multiprecision::bit_test(qi, 0))) ++qi;
    if (qi == pow10(digits)) {  // rounding carried into a new digit
      qi /= 10;
      ++exponent10;
    }
    mantissa = qi.str();
  }
  std::string out = negative ? "-" : "";
  out += mantissa[0];
  if (mantissa.size() > 1) {
    out += '.';
    out.append(mantissa, 1, std::string::npos);
  }
  out += exponent10 < 0 ? "e-" : "e+";
  const long a = exponent10 < 0 ? -exponent10 : exponent10;
  if (a < 10) out += '0';
  out += std::to_string(a);
  return out;
}

template <typename T>
std::string to_hex(const T& value) {
  if (value != value) return "nan";
  const bool negative = signbit(value);
  if (!isfinite(value)) return negative ? "-inf" : "inf";
  std::string out = negative ? "-0x" : "0x";
  if (value == 0) return out + "0p+0";
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    // Fast path: glibc's %a prints normal numbers as 0x1.<hex, trailing zeros trimmed>p<exp>,
    // exactly this function's format (tested); subnormals take the exact path below.
    if (std::fabs(value) >= std::numeric_limits<T>::min()) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%a", static_cast<double>(value));
      return buf;
    }
  }
  const Rational q = abs(to_rational(value));
  const BigInt n = boost::multiprecision::numerator(q);
  const BigInt d = boost::multiprecision::denominator(q);
  const long e = floor_log2(n, d);  // q = 1.f * 2^e, f has at most p-1 bits
  const int p = bits_of<T>();
  const int frac_bits = ((p - 1 + 3) / 4) * 4;
  const Rational scaled = e - frac_bits <= 0 ? Rational(q * pow2(frac_bits - e))
                                             : Rational(q / pow2(e - frac_bits));
  BigInt m = boost::multiprecision::numerator(scaled);  // exact integer: 1 followed by frac_bits
  std::string frac;
  for (int i = 0; i < frac_bits / 4; ++i) {
    frac.insert(frac.begin(), "0123456789abcdef"[static_cast<int>(m & 15)]);
    m >>= 4;
  }
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  out += "1";
  if (!frac.empty()) out += "." + frac;
  out += e < 0 ? "p-" : "p+";
  out += std::to_string(e < 0 ? -e : e);
  return out;
}

#define IMSMC_NUMERIC_IO_INSTANTIATE(T)                                      \
  template T from_rational<T>(const Rational&, const std::string&);        \
  template T parse_scalar<T>(std::string_view, const std::string&);        \
  template Rational to_rational<T>(const T&, const std::string&);          \
  template std::string to_decimal<T>(const T&, int);                       \
  template std::string to_hex<T>(const T&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_NUMERIC_IO_INSTANTIATE)
IMSMC_NUMERIC_IO_INSTANTIATE(float)

}  // namespace imsmc::reference
