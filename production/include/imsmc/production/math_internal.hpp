// Internal helpers of the production cores: fixed-size vector aliases, a branch-free finiteness
// test, the dot product and packed quadratic form of the sector laws, the small-angle sincos,
// and the scalar restriction. Not part of the public API (namespace internal).
#ifndef IMSMC_PRODUCTION_MATH_INTERNAL_HPP
#define IMSMC_PRODUCTION_MATH_INTERNAL_HPP

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

/// Branch-weight hint for the hot path (a no-op where the builtin is unknown).
#if defined(__GNUC__) || defined(__clang__)
#define IMSMC_PRODUCTION_LIKELY(condition) __builtin_expect(static_cast<bool>(condition), 1)
#else
#define IMSMC_PRODUCTION_LIKELY(condition) (condition)
#endif

namespace imsmc::production {

/// Fixed-size column vector (inline storage).
template <typename T, std::size_t N>
using Vector = std::array<T, N>;
/// Fixed-size row-major matrix: M[i][j] is row i, column j.
template <typename T, std::size_t R, std::size_t C = R>
using Matrix = std::array<std::array<T, C>, R>;

namespace internal {

/// The production cores are written and budgeted for IEEE binary32 and binary64 only.
template <typename T>
inline constexpr bool kIsProductionScalar = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// True iff every argument is finite. x - x is +0 exactly for finite x and NaN for NaN or
/// +-Inf, so the sum is 0 or NaN; no branch per argument. Valid under IEEE semantics (the
/// cores must not be compiled with -ffast-math / -ffinite-math-only, which would fold this).
template <typename T, typename... Ts>
constexpr bool all_finite(T x, Ts... xs) noexcept {
  const T z = ((x - x) + ... + (xs - xs));
  return z == T(0);
}

template <typename T, std::size_t N>
constexpr bool all_finite_array(const std::array<T, N>& v) noexcept {
  static_assert(N > 0, "no values to test");
  T z = v[0] - v[0];
  for (std::size_t i = 1; i < N; ++i) z += v[i] - v[i];
  return z == T(0);
}

// The sums below start from their first term, not from 0: 0 + y is not a no-op in IEEE
// arithmetic (it turns -0 into +0), so the compiler must emit it, on the latency-critical path.

/// Recursive dot product sum_i a_i x_i, left to right: |error| <= gamma_N sum_i |a_i x_i|.
template <typename T, std::size_t N>
constexpr T dot(const Vector<T, N>& a, const Vector<T, N>& x) noexcept {
  static_assert(N > 0, "empty dot product");
  T sum = a[0] * x[0];
  for (std::size_t i = 1; i < N; ++i) sum += a[i] * x[i];
  return sum;
}

/// Upper triangle of a symmetric M, row by row, with the off-diagonal entries doubled (exact:
/// a power of two), so that x^T M x = sum_i x_i (sum_{j >= i} P_ij x_j).
template <typename T, std::size_t N>
constexpr Vector<T, N*(N + 1) / 2> pack_quadratic_form(const Matrix<T, N>& m) noexcept {
  Vector<T, N*(N + 1) / 2> packed{};
  std::size_t k = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = i; j < N; ++j) packed[k++] = (i == j) ? m[i][i] : T(2) * m[i][j];
  }
  return packed;
}

/// x^T M x from pack_quadratic_form(M). Term i has N - i + 1 roundings, then N - 1 additions:
/// |error| <= gamma_{N+1} |x|^T |M| |x| (|.| entrywise).
template <typename T, std::size_t N>
constexpr T packed_quadratic(const Vector<T, N*(N + 1) / 2>& packed, const Vector<T, N>& x) noexcept {
  T sum = T(0);
  std::size_t k = 0;
  for (std::size_t i = 0; i < N; ++i) {
    T row = packed[k++] * x[i];
    for (std::size_t j = i + 1; j < N; ++j) row += packed[k++] * x[j];
    sum = (i == 0) ? x[0] * row : sum + x[i] * row;
  }
  return sum;
}

/// Unit roundoff u = eps/2 of T (2^-24 for float, 2^-53 for double).
template <typename T>
inline constexpr T kUnitRoundoff = std::is_same_v<T, float> ? T(5.9604644775390625e-8)
                                                            : T(1.1102230246251565404e-16);

/// Upper end of the argument range served by the short polynomials in sincos().
inline constexpr double kSmallAngle = 0.5;

/// The large-angle path of sincos(), out of line and cold so that the hot polynomial path keeps
/// its registers. A non-finite angle gives NaN without calling libm (which would set errno).
template <typename T>
[[gnu::noinline, gnu::cold]] void sincos_libm(T x, T& c, T& s) noexcept {
  if (!(x - x == T(0))) {
    c = s = x - x;  // NaN
    return;
  }
  c = std::cos(x);
  s = std::sin(x);
}

/// cos and sin of one angle (one evaluation), fast for the small per-step rotation angles of
/// the paper-2 cores (|np T omega| <= 0.4 rad up to 200 rad/s): for |x| <= 1/2 the Taylor
/// polynomials (double: sin to x^13, cos to x^14; float: sin to x^7, cos to x^8) in z = x^2,
/// evaluated in Estrin's scheme (pairs c_i + c_{i+1} z combined with z^2: half the dependent
/// multiply-add chain of Horner's rule); otherwise std::cos/std::sin (glibc, <= 1 ulp).
/// Error <= 2u relative on both paths. Polynomial path: truncation < 0.45u for sin (next term
/// x^15/15! resp. x^9/9! at x = 1/2, relative to sin(1/2) = 0.48) and < 0.01u for cos. The
/// polynomial p(z), in either scheme, is dominated by its constant term (|c_1 z| <= 0.021 |c_0|,
/// the rest smaller) and carries <= 4u relative (coefficient rounding included); the correction
/// term x z p(z) (sin; |.| <= 0.042 |x|) carries <= 7u of itself, i.e. <= 0.3u of the result,
/// and z p(z) (cos; |.| <= 0.125, c >= cos(1/2) = 0.877) <= 6u of itself, <= 0.86u of c; the
/// last addition u: total <= 1.75u (sin), <= 1.9u (cos). tests/production checks 2u on 4e5
/// angles per scalar.
template <typename T>
inline void sincos(T x, T& c, T& s) noexcept {
  if (IMSMC_PRODUCTION_LIKELY(std::fabs(x) <= T(kSmallAngle))) {
    const T z = x * x;
    const T z2 = z * z;
    if constexpr (std::is_same_v<T, double>) {
      const T ps = (-1.6666666666666666666e-1 + z * 8.3333333333333333333e-3) +
                   z2 * ((-1.9841269841269841270e-4 + z * 2.7557319223985890653e-6) +
                         z2 * (-2.5052108385441718775e-8 + z * 1.6059043836821614599e-10));
      const T pc = (-0.5 + z * 4.1666666666666666667e-2) +
                   z2 * ((-1.3888888888888888889e-3 + z * 2.4801587301587301587e-5) +
                         z2 * ((-2.7557319223985890653e-7 + z * 2.0876756987868098979e-9) +
                               z2 * -1.1470745597729724714e-11));
      s = x + (x * z) * ps;
      c = T(1) + z * pc;
    } else {
      const T ps = (T(-1.6666666666666666666e-1) + z * T(8.3333333333333333333e-3)) +
                   z2 * T(-1.9841269841269841270e-4);
      const T pc = (T(-0.5) + z * T(4.1666666666666666667e-2)) +
                   z2 * (T(-1.3888888888888888889e-3) + z * T(2.4801587301587301587e-5));
      s = x + (x * z) * ps;
      c = T(1) + z * pc;
    }
    return;
  }
  sincos_libm(x, c, s);
}

}  // namespace internal
}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_MATH_INTERNAL_HPP
