// Internal helpers of the production cores: fixed-size vector aliases, a branch-free finiteness
// test, and the scalar restriction. Not part of the public API (namespace internal).
#ifndef IMSMC_PRODUCTION_MATH_INTERNAL_HPP
#define IMSMC_PRODUCTION_MATH_INTERNAL_HPP

#include <array>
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

}  // namespace internal
}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_MATH_INTERNAL_HPP
