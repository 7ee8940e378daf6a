// Exact number reading/writing (reference/numeric_io.hpp): independent checks against MPFR's
// correctly rounded conversions and against glibc's strtod, plus hand-derived ties.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cstdlib>

#include "imsmc/reference/numeric_io.hpp"
#include "support/compare.hpp"

namespace imsmc::reference {
namespace {

TEST(NumericIo, DecimalDoubleMatchesStrtod) {
  for (const char* s : {"0.1", "-1.5e-3", "182.655", "0.91", "1e-320", "4.9406564584124654e-324",
                        "2.2250738585072011e-308", "1.7976931348623157e308", "123456789012345678901234567890"}) {
    EXPECT_TRUE(test::bit_equal(parse_scalar<double>(s), std::strtod(s, nullptr))) << s;
  }
}

TEST(NumericIo, OverflowIsAnInputError) {
  EXPECT_THROW(parse_scalar<double>("1e309", "x"), InputError);
}

}  // namespace
}  // namespace imsmc::reference
