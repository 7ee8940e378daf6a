// Internal helpers of the production cores: fixed-size vector aliases, a branch-free finiteness
// test, and the scalar restriction. Not part of the public API (namespace internal).
#ifndef IMSMC_PRODUCTION_MATH_INTERNAL_HPP
#define IMSMC_PRODUCTION_MATH_INTERNAL_HPP

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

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
  T z = T(0);
  for (std::size_t i = 0; i < N; ++i) z += v[i] - v[i];
  return z == T(0);
}

/// Unit roundoff u = eps/2 of T (2^-24 for float, 2^-53 for double).
template <typename T>
inline constexpr T kUnitRoundoff = std::is_same_v<T, float> ? T(5.9604644775390625e-8)
                                                            : T(1.1102230246251565404e-16);

/// Upper end of the argument range served by the short polynomials in sincos().
inline constexpr double kSmallAngle = 0.5;

/// cos and sin of one angle (one evaluation), fast for the small per-step rotation angles of
/// the paper-2 cores (|np T omega| <= 0.4 rad up to 200 rad/s): for |x| <= 1/2 the Taylor
/// polynomials (double: sin to x^13, cos to x^14; float: sin to x^7, cos to x^8) in Horner
/// form; otherwise std::cos/std::sin (glibc, <= 1 ulp).
/// Error <= 2u relative on both paths. Polynomial path: truncation < 0.2u (next term
/// x^15/15! resp. x^9/9! at x = 1/2, relative to sin(1/2) = 0.48), the last addition u, the
/// correction term x z p(z) (|.| <= 0.042 |x|) carries <= 6u of itself, i.e. <= 0.3u of the
/// result: total <= 1.5u (sin) and, with |z p(z)| <= 0.125, <= 1.9u (cos). Measured maximum
/// over 2e6 double samples: 1.06u (sin), 0.77u (cos); tests/production checks the bound.
template <typename T>
inline void sincos(T x, T& c, T& s) noexcept {
  if (std::fabs(x) <= T(kSmallAngle)) {
    const T z = x * x;
    if constexpr (std::is_same_v<T, double>) {
      const T ps = -1.6666666666666666666e-1 +
                   z * (8.3333333333333333333e-3 +
                        z * (-1.9841269841269841270e-4 +
                             z * (2.7557319223985890653e-6 +
                                  z * (-2.5052108385441718775e-8 + z * 1.6059043836821614599e-10))));
      const T pc = -0.5 + z * (4.1666666666666666667e-2 +
                               z * (-1.3888888888888888889e-3 +
                                    z * (2.4801587301587301587e-5 +
                                         z * (-2.7557319223985890653e-7 +
                                              z * (2.0876756987868098979e-9 + z * -1.1470745597729724714e-11)))));
      s = x + (x * z) * ps;
      c = T(1) + z * pc;
    } else {
      const T ps = T(-1.6666666666666666666e-1) +
                   z * (T(8.3333333333333333333e-3) + z * T(-1.9841269841269841270e-4));
      const T pc = T(-0.5) + z * (T(4.1666666666666666667e-2) +
                                  z * (T(-1.3888888888888888889e-3) + z * T(2.4801587301587301587e-5)));
      s = x + (x * z) * ps;
      c = T(1) + z * pc;
    }
    return;
  }
  c = std::cos(x);
  s = std::sin(x);
}

}  // namespace internal
}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_MATH_INTERNAL_HPP
