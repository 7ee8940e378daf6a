// Exact number reading/writing (reference/numeric_io.hpp). Expected values come from
// independent correctly rounded converters: glibc strtod, libquadmath strtoflt128 and MPFR's
// mpfr_set_str, and from hand-derived ties (round half to even).
#include <gtest/gtest.h>
#include <mpfr.h>
#include <quadmath.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "support/compare.hpp"
#include "support/generators.hpp"

namespace imsmc::reference {
namespace {

// The exact rational value of an mpfr_t (independent of numeric_io's own conversion).
Rational rational_of(const mpfr_t x) {
  mpz_t z;
  mpz_init(z);
  const long e = mpfr_get_z_2exp(z, x);
  char* digits = mpz_get_str(nullptr, 10, z);
  Rational r{BigInt(digits)};
  free(digits);
  mpz_clear(z);
  if (e >= 0) return r * Rational(BigInt(1) << static_cast<unsigned>(e));
  return r / Rational(BigInt(1) << static_cast<unsigned>(-e));
}

// MPFR's correctly rounded decimal conversion at `bits`.
Rational mpfr_reads(const char* text, long bits) {
  mpfr_t x;
  mpfr_init2(x, bits);
  mpfr_set_str(x, text, 0, MPFR_RNDN);
  Rational r = rational_of(x);
  mpfr_clear(x);
  return r;
}

TEST(NumericIo, DecimalToDoubleMatchesStrtod) {
  for (const char* s : {"0.1", "-1.5e-3", "182.655", "0.91", "1e-320", "4.9406564584124654e-324",
                        "2.4703282292062327e-324", "2.2250738585072011e-308", "1.7976931348623157e308",
                        "123456789012345678901234567890", "9007199254740993", "9007199254740995",
                        "0.000000000000000000000000000000000000001"}) {
    EXPECT_TRUE(test::bit_equal(parse_scalar<double>(s), std::strtod(s, nullptr))) << s;
  }
}

TEST(NumericIo, TiesRoundToEven) {
  // 2^53 + 1 lies halfway between 2^53 and 2^53 + 2: the even significand (2^53) wins.
  EXPECT_EQ(parse_scalar<double>("9007199254740993"), 9007199254740992.0);
  // 2^53 + 3 lies halfway between 2^53 + 2 and 2^53 + 4: 2^53 + 4 has the even significand.
  EXPECT_EQ(parse_scalar<double>("9007199254740995"), 9007199254740996.0);
  // Same in hex: 1 + 2^-53 is a tie -> 1; 1 + 3 * 2^-53 is a tie -> 1 + 2^-51.
  EXPECT_EQ(parse_scalar<double>("0x1.00000000000008p+0"), 1.0);
  EXPECT_EQ(parse_scalar<double>("0x1.00000000000018p+0"), 1.0 + std::ldexp(1.0, -51));
}

TEST(NumericIo, DecimalToFloat128MatchesStrtoflt128) {
  for (const char* s : {"0.1", "-1.5e-3", "182.655", "3.141592653589793238462643383279502884197",
                        "1e-4960", "6.4751751194380251109244389582276465524996e-4966", "1e4932"}) {
    const __float128 expected = strtoflt128(s, nullptr);
    const Float128 got = parse_scalar<Float128>(s);
    EXPECT_EQ(std::memcmp(&expected, &got.backend().value(), sizeof expected), 0) << s;
  }
}

TEST(NumericIo, FiftyDigitsOfOneTenthMatchMpfr) {
  // "0.1" is not a double; at 50 digits it must be the nearest 50-digit binary value, not
  // double(0.1) widened (which is off by ~5.55e-18).
  ScopedDigits digits(50);
  const MpDyn tenth = parse_scalar<MpDyn>("0.1");
  EXPECT_EQ(to_rational(tenth), mpfr_reads("0.1", precision_bits<MpDyn>()));
  EXPECT_NE(tenth, MpDyn(0.1));
  const Rational error = abs(to_rational(tenth) - Rational(1, 10));
  // Correct rounding: |x - 1/10| <= u |1/10| with u = 2^-p.
  EXPECT_LE(error, Rational(1, 10) / Rational(BigInt(1) << static_cast<unsigned>(precision_bits<MpDyn>())));
}

TEST(NumericIo, FortyDigitLiteralIsReadExactlyAtEveryPrecision) {
  const char* forty = "3.141592653589793238462643383279502884197";  // 40 significant digits
  EXPECT_EQ(to_rational(parse_scalar<Mp50>(forty)), mpfr_reads(forty, precision_bits<Mp50>()));
  for (unsigned d : {50u, 100u, 200u}) {
    ScopedDigits digits(d);
    EXPECT_EQ(to_rational(parse_scalar<MpDyn>(forty)), mpfr_reads(forty, precision_bits<MpDyn>())) << d;
  }
  // At 200 digits the literal is held with room to spare: the rounding error is below 1e-190.
  ScopedDigits digits(200);
  const Rational exact = *parse_exact(forty);
  const Rational err = abs(to_rational(parse_scalar<MpDyn>(forty)) - exact);
  EXPECT_LT(err, *parse_exact("1e-190"));
}

TEST(NumericIo, HexFloatsAreExact) {
  EXPECT_EQ(parse_scalar<double>("0x1.8p+1"), 3.0);
  EXPECT_EQ(parse_scalar<double>("-0x1.fffffffffffffp+1023"), -1.7976931348623157e308);
  EXPECT_EQ(parse_scalar<double>("0x1p-1074"), std::ldexp(1.0, -1074));
  EXPECT_EQ(parse_scalar<float>("0x1.8p+1"), 3.0f);
  ScopedDigits digits(60);
  EXPECT_EQ(to_rational(parse_scalar<MpDyn>("0x1.0000000000000000000000000001p+0")),
            Rational(1) + Rational(1, BigInt(1) << 112));
}

TEST(NumericIo, NegativeZeroKeepsItsSign) {
  EXPECT_TRUE(std::signbit(parse_scalar<double>("-0.0")));
  EXPECT_TRUE(std::signbit(parse_scalar<double>("-0x0p+0")));
  EXPECT_FALSE(std::signbit(parse_scalar<double>("0")));
}

TEST(NumericIo, RejectsWhatIsNotAFiniteLiteral) {
  for (const char* s : {"", "-", "1e", "e5", "nan", "NaN", "inf", "-Infinity", "0x", "0xp1", "1.2.3",
                        " 1", "1 ", "1e+", "0x1p", "1,5", "1e999999999", "--1", "+-1"}) {
    try {
      (void)parse_scalar<double>(s, "spec.K");
      ADD_FAILURE() << "accepted \"" << s << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), "not_a_number") << s;
      EXPECT_EQ(e.field(), "spec.K");
    }
  }
}

TEST(NumericIo, OverflowIsAnInputErrorAndUnderflowGoesToZero) {
  try {
    (void)parse_scalar<double>("1e309", "x");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), "out_of_range");
  }
  EXPECT_THROW((void)parse_scalar<float>("3.5e38", "x"), InputError);
  EXPECT_EQ(parse_scalar<double>("1e-400"), 0.0);
}

TEST(NumericIo, DecimalRenderingIsCorrectlyRounded) {
  EXPECT_EQ(to_decimal(0.1, 17), "1.0000000000000001e-01");  // 0.1000000000000000055511...
  EXPECT_EQ(to_decimal(1.0, 3), "1.00e+00");
  EXPECT_EQ(to_decimal(9.995, 3), "9.99e+00");   // 9.9949999999999992184... rounds down
  EXPECT_EQ(to_decimal(9.9951, 3), "1.00e+01");  // carries into a new digit
  EXPECT_EQ(to_decimal(-0.0, 3), "-0.00e+00");
  EXPECT_EQ(to_decimal(std::ldexp(1.0, -1074), 5), "4.9407e-324");
  EXPECT_EQ(to_decimal(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(to_decimal(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumericIo, HexRenderingMatchesPrintfForNormalDoubles) {
  for (double x : {3.0, -0.1, 1.0, 1.7976931348623157e308, 2.2250738585072014e-308, 182.655}) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", x);
    EXPECT_EQ(to_hex(x), buf);
  }
  EXPECT_EQ(to_hex(-0.0), "-0x0p+0");
  EXPECT_EQ(to_hex(std::ldexp(1.0, -1074)), "0x1p-1074");  // normalised, unlike glibc's 0x0.0...1p-1022
}

// Round trips, at the scalar's working digits, for generated values across many decades.
RC_GTEST_PROP(NumericIoProperty, DoubleDecimalAndHexRoundTrip, ()) {
  const double x = *test::gen_log_real(-300, 300);
  RC_ASSERT(test::bit_equal(parse_scalar<double>(to_decimal(x)), x));
  RC_ASSERT(test::bit_equal(parse_scalar<double>(to_hex(x)), x));
  RC_ASSERT(test::bit_equal(std::strtod(to_hex(x).c_str(), nullptr), x));
}

RC_GTEST_PROP(NumericIoProperty, Mp50DecimalRoundTripAndMpfrAgreement, ()) {
  const double m = *test::gen_log_real(-30, 30);
  const int k = *rc::gen::inRange(1, 7);
  // A value with more digits than double: m / k^k, computed at 50 digits.
  const Mp50 x = Mp50(m) / pow(Mp50(k), k);
  // max_digits10 (52 for 168 bits) round-trips exactly and agrees with MPFR's reading.
  const std::string full = to_decimal(x, std::numeric_limits<Mp50>::max_digits10);
  RC_ASSERT(parse_scalar<Mp50>(full) == x);
  RC_ASSERT(to_rational(parse_scalar<Mp50>(full)) == mpfr_reads(full.c_str(), precision_bits<Mp50>()));
  // The contract's 50 working digits are correctly rounded: within half a unit of the 50th
  // significant digit, i.e. relative error <= 5e-50.
  const Rational printed = *parse_exact(to_decimal(x));
  RC_ASSERT(abs(printed - to_rational(x)) <= abs(to_rational(x)) * *parse_exact("5e-50"));
}

}  // namespace
}  // namespace imsmc::reference
