// Named floating-point comparisons for tests: every check states its metric and prints both
// values as hex floats (and decimals) on failure.
#ifndef IMSMC_TESTS_SUPPORT_COMPARE_HPP
#define IMSMC_TESTS_SUPPORT_COMPARE_HPP

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "support/ulp.hpp"

namespace imsmc::test {

/// Zero-aware relative error |a - b| / max(|a|, |b|, floor): `floor` keeps values near zero
/// from turning rounding noise into a huge relative error; it is stated at each call site.
template <typename T>
T relative_error(const T& a, const T& b, const T& floor) {
  using std::abs;
  using std::max;
  const T scale = max(max(abs(a), abs(b)), floor);
  return abs(a - b) / scale;
}

/// Max-norm relative error of two matrices: max|A-B| / max(max|A|, max|B|, floor).
template <typename T>
T relative_error(const reference::Mat<T>& a, const reference::Mat<T>& b, const T& floor) {
  using std::max;
  const T scale = max(max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()), floor);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

/// gtest assertion: relative error of `actual` vs `expected` at most `tol`; prints both values
/// (hex and decimal), the metric and the tolerance.
template <typename T>
::testing::AssertionResult rel_close(const T& actual, const T& expected, const T& tol,
                                     const T& floor, const std::string& what = {}) {
  const T err = relative_error(actual, expected, floor);
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << what << " metric=relative(floor=" << reference::to_decimal(floor, 3) << ")"
         << " error=" << reference::to_decimal(err, 4) << " > tol=" << reference::to_decimal(tol, 4)
         << "\n  actual   = " << reference::to_hex(actual) << " = " << reference::to_decimal(actual)
         << "\n  expected = " << reference::to_hex(expected) << " = " << reference::to_decimal(expected);
}

template <typename T>
::testing::AssertionResult mat_close(const reference::Mat<T>& actual, const reference::Mat<T>& expected,
                                     const T& tol, const T& floor, const std::string& what = {}) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << what << " shape " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  }
  const T err = relative_error(actual, expected, floor);
  if (err <= tol) return ::testing::AssertionSuccess();
  Eigen::Index i = 0, j = 0;
  (actual - expected).cwiseAbs().maxCoeff(&i, &j);
  return ::testing::AssertionFailure()
         << what << " metric=max-norm relative(floor=" << reference::to_decimal(floor, 3) << ")"
         << " error=" << reference::to_decimal(err, 4) << " > tol=" << reference::to_decimal(tol, 4)
         << " worst entry [" << i << "][" << j << "]"
         << "\n  actual   = " << reference::to_hex(actual(i, j)) << " = " << reference::to_decimal(actual(i, j))
         << "\n  expected = " << reference::to_hex(expected(i, j)) << " = "
         << reference::to_decimal(expected(i, j));
}

/// gtest assertion: ulp distance at most `max_ulps`.
template <typename F>
::testing::AssertionResult ulps_close(F actual, F expected, std::uint64_t max_ulps,
                                      const std::string& what = {}) {
  const std::uint64_t d = ulp_distance(actual, expected);
  if (d <= max_ulps) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << what << " metric=ulps distance=" << d << " > tol=" << max_ulps
         << "\n  actual   = " << reference::to_hex(actual) << " = " << reference::to_decimal(actual)
         << "\n  expected = " << reference::to_hex(expected) << " = " << reference::to_decimal(expected);
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_COMPARE_HPP
