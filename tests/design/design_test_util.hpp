// Small helpers for the design-core tests: matrices from decimal literals, exact conversion
// between reference scalars (through the exact rational value), and the closed forms used as
// independent expected values.
#ifndef IMSMC_TESTS_DESIGN_DESIGN_TEST_UTIL_HPP
#define IMSMC_TESTS_DESIGN_DESIGN_TEST_UTIL_HPP

#include <Eigen/Core>
#include <initializer_list>

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::test {

/// A matrix read exactly from decimal literals at T's current precision.
template <typename T>
reference::Mat<T> mat(std::initializer_list<std::initializer_list<const char*>> rows) {
  reference::Mat<T> m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (const char* s : row) m(i, j++) = reference::parse_scalar<T>(s);
    ++i;
  }
  return m;
}

template <typename T>
T num(const char* s) {
  return reference::parse_scalar<T>(s);
}

/// Exact value of `x` rounded once to To (exact whenever To is at least as precise as From).
template <typename To, typename From>
To convert(const From& x) {
  return reference::from_rational<To>(reference::to_rational(x));
}
template <typename To, typename From>
reference::Mat<To> convert(const reference::Mat<From>& m) {
  reference::Mat<To> out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = convert<To>(m(i, j));
  return out;
}
template <typename To>
reference::Mat<To> from_double(const Eigen::MatrixXd& m) {
  reference::Mat<To> out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = To(m(i, j));  // exact: To has >= 53 bits
  return out;
}

/// Closed-form stabilising CARE solution of the 2nd-order position model (paper 1 eq. 6):
/// A = [[0, 1], [0, -a]], B = [0; b], Q = diag(q1, q2). Writing P = [[p1, p2], [p2, p3]], the
/// entries of A^T P + P A - P B B^T P + Q = 0 read
///   (1,1)  q1 - b^2 p2^2 = 0                    -> p2 = sqrt(q1) / b (p2 > 0 for P > 0)
///   (2,2)  2 p2 - 2 a p3 - b^2 p3^2 + q2 = 0    -> p3 = (2 p2 + q2) / (a + sqrt(a^2 + b^2 (2 p2 + q2)))
///                                                  (the positive root, written without cancellation)
///   (1,2)  p1 - a p2 - b^2 p2 p3 = 0            -> p1 = a p2 + b^2 p2 p3.
/// Then S = B^T P = [sqrt(q1), b p3] and SB = b^2 p3.
template <typename T>
reference::Mat<T> position_model_care(const T& a, const T& b, const T& q1, const T& q2) {
  using std::sqrt;
  const T p2 = sqrt(q1) / b;
  const T c = T(2) * p2 + q2;
  const T p3 = c / (a + sqrt(a * a + b * b * c));
  const T p1 = a * p2 + b * b * p2 * p3;
  reference::Mat<T> P(2, 2);
  P << p1, p2, p2, p3;
  return P;
}

/// sum_{k >= j} (-x)^{k-j} / k! to working precision (j = 1: (1 - e^{-x})/x; j = 2:
/// (x - 1 + e^{-x})/x^2). The alternating series is summed directly, so tiny x costs nothing.
template <typename T>
T phi_series(const T& x, int j) {
  using std::abs;
  T term(1);
  for (int k = 2; k <= j; ++k) term /= T(k);
  T sum = term;
  const T eps = reference::unit_roundoff<T>();
  for (int k = j + 1; k < 100000; ++k) {
    term *= -x / T(k);
    sum += term;
    if (abs(term) <= eps * abs(sum) / T(16)) break;
  }
  return sum;
}

/// Max-norm relative error max|a - e| / max(max|e|, floor).
template <typename T>
T max_rel(const reference::Mat<T>& actual, const reference::Mat<T>& expected, const T& floor = T(0)) {
  using std::max;
  const T scale = max(expected.cwiseAbs().maxCoeff(), floor);
  return (actual - expected).cwiseAbs().maxCoeff() / scale;
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_DESIGN_DESIGN_TEST_UTIL_HPP
