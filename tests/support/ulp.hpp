// Ulp distance and bit equality of floats and doubles: the compiled half of the comparators
// (support/compare.cc), in the core test support (no project library needed).
#ifndef IMSMC_TESTS_SUPPORT_ULP_HPP
#define IMSMC_TESTS_SUPPORT_ULP_HPP

#include <cstdint>

namespace imsmc::test {

/// Distance in units in the last place between two finite floats/doubles (0 for equal values,
/// +0 and -0 are 0 apart). Counts representable numbers between a and b.
std::uint64_t ulp_distance(double a, double b);
std::uint64_t ulp_distance(float a, float b);

/// Bit-exact equality: NaN equals NaN (same payload), +0 differs from -0.
bool bit_equal(double a, double b);
bool bit_equal(float a, float b);

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_ULP_HPP
