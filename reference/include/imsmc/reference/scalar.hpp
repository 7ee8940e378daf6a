// The supported reference scalars, named once, and their precision queries.
//
// double      : smoke tests only (53 bits).
// Float128    : IEEE binary128 via libquadmath (113 bits), the fast oracle of the diff campaigns.
// Mp50        : 50 decimal digits, cpp_bin_float (inline storage, no heap, thread-safe; measured
//               about 2x faster than MPFR-50 for small matrix products, docs/precision.md).
// MpDyn       : MPFR with precision chosen at run time (`--digits`, 10..1000), the CLI's scalar.
// Expression templates are off for every multiprecision type: Eigen's decompositions and
// .exp() do not compile with them on (Eigen 3.4 with Boost 1.74).
#ifndef IMSMC_REFERENCE_SCALAR_HPP
#define IMSMC_REFERENCE_SCALAR_HPP

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <string>
#include <type_traits>

namespace imsmc::reference {

using Float128 = boost::multiprecision::float128;
using Mp50 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>,
                                           boost::multiprecision::et_off>;
using MpDyn = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>,
                                            boost::multiprecision::et_off>;

/// Applies X(scalar) to every supported reference scalar; used to instantiate templates once
/// per scalar at the end of each reference source file.
#define IMSMC_FOR_EACH_REFERENCE_SCALAR(X) \
  X(double)                                \
  X(::imsmc::reference::Float128)          \
  X(::imsmc::reference::Mp50)              \
  X(::imsmc::reference::MpDyn)

template <typename T>
inline constexpr bool kIsMpDyn = std::is_same_v<T, MpDyn>;

/// Binary precision (significand bits, including the implicit bit) of T as currently set.
template <typename T>
int precision_bits() {
  if constexpr (kIsMpDyn<T>) {
    // The same digits -> bits conversion Boost uses when it initialises an mpfr_t.
    return static_cast<int>(
        boost::multiprecision::detail::digits10_2_2(MpDyn::default_precision()));
  } else {
    return std::numeric_limits<T>::digits;
  }
}

/// Decimal digits printed for T: the number that round-trips at its precision
/// (for MpDyn, the `--digits` value in force).
template <typename T>
int working_digits() {
  if constexpr (kIsMpDyn<T>) {
    return static_cast<int>(MpDyn::default_precision());
  } else if constexpr (std::is_same_v<T, Mp50>) {
    return 50;
  } else {
    return std::numeric_limits<T>::max_digits10;
  }
}

/// Unit roundoff u = 2^-p of T at its current precision.
template <typename T>
T unit_roundoff() {
  return ldexp(T(1), -precision_bits<T>());
}

/// Human-readable name of the scalar ("double", "float128", "mp50", "mpfr<N>").
template <typename T>
std::string scalar_name() {
  if constexpr (std::is_same_v<T, double>) {
    return "double";
  } else if constexpr (std::is_same_v<T, Float128>) {
    return "float128";
  } else if constexpr (std::is_same_v<T, Mp50>) {
    return "mp50";
  } else {
    return "mpfr" + std::to_string(MpDyn::default_precision());
  }
}

/// Sets MpDyn's precision (decimal digits) for the lifetime of the object, then restores it.
/// Boost 1.74 keeps this precision in a process-wide static: set it once, before threads start.
class ScopedDigits {
 public:
  explicit ScopedDigits(unsigned digits) : saved_(MpDyn::default_precision()) {
    MpDyn::default_precision(digits);
  }
  ~ScopedDigits() { MpDyn::default_precision(saved_); }
  ScopedDigits(const ScopedDigits&) = delete;
  ScopedDigits& operator=(const ScopedDigits&) = delete;

 private:
  unsigned saved_;
};

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SCALAR_HPP
