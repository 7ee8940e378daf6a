#include "support/ulp.hpp"

#include <cmath>
#include <cstring>

namespace imsmc::test {
namespace {

// Maps a float's bits to an integer line on which adjacent floats are adjacent integers
// (negative numbers mirrored), so the distance is a difference of integers.
template <typename F, typename U>
std::int64_t ordered(F x) {
  U bits;
  std::memcpy(&bits, &x, sizeof x);
  const U sign = U(1) << (sizeof(U) * 8 - 1);
  return (bits & sign) ? -static_cast<std::int64_t>(bits & ~sign) : static_cast<std::int64_t>(bits);
}

template <typename F, typename U>
std::uint64_t distance(F a, F b) {
  if (std::isnan(a) || std::isnan(b)) return (std::isnan(a) && std::isnan(b)) ? 0 : UINT64_MAX;
  const std::int64_t x = ordered<F, U>(a), y = ordered<F, U>(b);
  return x > y ? static_cast<std::uint64_t>(x - y) : static_cast<std::uint64_t>(y - x);
}

}  // namespace

std::uint64_t ulp_distance(double a, double b) { return distance<double, std::uint64_t>(a, b); }
std::uint64_t ulp_distance(float a, float b) { return distance<float, std::uint32_t>(a, b); }

bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool bit_equal(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace imsmc::test
