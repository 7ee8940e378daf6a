// Matrix exponential and ZOH by scaling and squaring on e^X - I (expm.hpp). Light module
// (products and sums only), so all four reference scalars are instantiated in this one unit.
#include "imsmc/reference/expm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "imsmc/reference/errors.hpp"
#include "matrix_norms.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {
namespace internal {

namespace {
// Paterson-Stockmeyer cost of a degree-m polynomial: q - 1 powers plus floor(m/q) Horner steps.
int ps_block(int m) { return std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(m))))); }
int ps_products(int m) {
  const int q = ps_block(m);
  return (q - 1) + m / q;
}
}  // namespace

ExpmPlan plan_expm1(double log2_norm, int precision_bits) {
  // Target: relative truncation <= 2^-(p+1). log2 of the bound without theta:
  // -log2((m+1)!) - log2(0.70) - log2(7/8); we need m*log2(theta) + that <= -(p+1).
  const double fixed = -std::log2(0.70) - std::log2(7.0 / 8.0);
  ExpmPlan best;
  best.products = std::numeric_limits<int>::max();
  double log2_fact = 0.0;  // log2((m+1)!)
  for (int k = 2; k <= 2; ++k) log2_fact += std::log2(static_cast<double>(k));
  for (int m = 2; m <= 400; ++m) {
    log2_fact += std::log2(static_cast<double>(m + 1));
    // Largest log2(theta) admitted by the bound, capped at -1 (theta <= 1/2).
    const double log2_theta_max =
        std::min(-1.0, (-(precision_bits + 1) + log2_fact - fixed) / static_cast<double>(m));
    const int s = std::max(0, static_cast<int>(std::ceil(log2_norm - log2_theta_max)));
    const int cost = ps_products(m) + s;
    if (cost < best.products) {
      best.degree = m;
      best.squarings = s;
      best.products = cost;
      const double log2_theta = std::min(log2_norm - s, log2_theta_max);
      best.log2_bound = m * log2_theta - log2_fact + fixed;
    }
  }
  return best;
}

}  // namespace internal

namespace {

// sum_{k=1}^{m} X^k / k! by Paterson-Stockmeyer: p(X) = sum_j B_j(X) (X^q)^j, Horner in X^q.
template <typename T>
Mat<T> taylor_expm1(const Mat<T>& X, int m) {
  const Eigen::Index n = X.rows();
  const int q = internal::ps_block(m);
  std::vector<Mat<T>> power(static_cast<std::size_t>(q) + 1);
  power[0] = Mat<T>::Identity(n, n);
  power[1] = X;
  for (int i = 2; i <= q; ++i) power[static_cast<std::size_t>(i)] = power[static_cast<std::size_t>(i) - 1] * X;
  std::vector<T> coeff(static_cast<std::size_t>(m) + 1);
  coeff[0] = T(0);  // e^X - I: no constant term
  coeff[1] = T(1);
  for (int k = 2; k <= m; ++k) coeff[static_cast<std::size_t>(k)] = coeff[static_cast<std::size_t>(k) - 1] / T(k);
  auto block = [&](int j) {
    Mat<T> b = Mat<T>::Zero(n, n);
    for (int i = q - 1; i >= 0; --i) {  // small terms first
      const int k = j * q + i;
      if (k >= 1 && k <= m) b += coeff[static_cast<std::size_t>(k)] * power[static_cast<std::size_t>(i)];
    }
    return b;
  };
  const int top = m / q;
  Mat<T> p = block(top);
  for (int j = top - 1; j >= 0; --j) {
    Mat<T> next = p * power[static_cast<std::size_t>(q)];
    next += block(j);
    p = std::move(next);
  }
  return p;
}

}  // namespace

template <typename T>
Mat<T> expm1(const Mat<T>& X) {
  check_square(X, "A");
  check_finite(X, "A");
  const Eigen::Index n = X.rows();
  const T norm = internal::norm1(X);
  if (norm == 0) return Mat<T>::Zero(n, n);
  int exponent = 0;
  using std::frexp;
  const T mantissa = frexp(norm, &exponent);  // norm = mantissa 2^exponent, mantissa in [1/2, 1)
  const double log2_norm = exponent + std::log2(static_cast<double>(mantissa));
  const internal::ExpmPlan plan = internal::plan_expm1(log2_norm, precision_bits<T>());
  using std::ldexp;
  const Mat<T> scaled = X * ldexp(T(1), -plan.squarings);  // exact: power-of-two scaling
  Mat<T> E = taylor_expm1(scaled, plan.degree);
  // e^{2Y} - I = (e^Y - I)(e^Y - I) + 2 (e^Y - I).
  for (int i = 0; i < plan.squarings; ++i) {
    Mat<T> next = E * E;
    next += T(2) * E;
    E = std::move(next);
  }
  return E;
}

template <typename T>
Mat<T> expm(const Mat<T>& A) {
  Mat<T> E = expm1(A);
  E += Mat<T>::Identity(A.rows(), A.cols());
  return E;
}

template <typename T>
Zoh<T> zoh(const Mat<T>& A, const Mat<T>& B, const T& Ts) {
  check_finite(A, "A");
  check_square(A, "A");
  check_finite(B, "B");
  check_rows(B, A.rows(), "B");
  using std::isfinite;
  if (!isfinite(Ts)) throw InputError("not_finite", "Ts", "value must be finite");
  if (!(Ts > 0)) throw InputError("out_of_range", "Ts", "sampling period must be > 0");
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  // exp(Ts [[A, B], [0, 0]]) = [[Phi, Gamma], [0, I]]; e^W - I has blocks Phi - I and Gamma.
  Mat<T> W = Mat<T>::Zero(n + m, n + m);
  W.topLeftCorner(n, n) = A * Ts;
  W.topRightCorner(n, m) = B * Ts;
  const Mat<T> E = expm1(W);
  Zoh<T> out;
  out.Phi_minus_I = E.topLeftCorner(n, n);
  out.Gamma = E.topRightCorner(n, m);
  out.Phi = out.Phi_minus_I + Mat<T>::Identity(n, n);
  return out;
}

#define IMSMC_EXPM_INSTANTIATE(T)            \
  template Mat<T> expm1<T>(const Mat<T>&);   \
  template Mat<T> expm<T>(const Mat<T>&);    \
  template Zoh<T> zoh<T>(const Mat<T>&, const Mat<T>&, const T&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_EXPM_INSTANTIATE)

}  // namespace imsmc::reference
