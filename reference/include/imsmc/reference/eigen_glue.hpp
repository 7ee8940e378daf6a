// Eigen <-> Boost.Multiprecision glue: NumTraits for the reference scalars.
//
// Boost 1.74's boost/multiprecision/eigen.hpp is broken for Eigen 3.4 (no infinity()/quiet_NaN(),
// wrong lowest()), so this header provides its own small NumTraits. dummy_precision() is the
// threshold Eigen uses for rank and convergence decisions: 2^(-p+8) keeps the usual Eigen ratio
// (double: ~1e-12 vs eps 2e-16 is 2^-40; we use a tighter 256 ulps so the reference keeps digits).
// Tested with exactly the decompositions the reference calls (tests/reference/eigen_glue_test.cc).
#ifndef IMSMC_REFERENCE_EIGEN_GLUE_HPP
#define IMSMC_REFERENCE_EIGEN_GLUE_HPP

#include <Eigen/Core>
#include <limits>

#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference::internal {

template <typename Real>
struct MultiprecisionNumTraits : Eigen::GenericNumTraits<Real> {
  using NonInteger = Real;
  using Literal = Real;
  using Nested = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 4,
    MulCost = 8
  };
  static Real epsilon() { return std::numeric_limits<Real>::epsilon(); }
  static Real dummy_precision() { return epsilon() * 256; }
  static Real highest() { return (std::numeric_limits<Real>::max)(); }
  static Real lowest() { return -(std::numeric_limits<Real>::max)(); }
  static Real infinity() { return std::numeric_limits<Real>::infinity(); }
  static Real quiet_NaN() { return std::numeric_limits<Real>::quiet_NaN(); }
  static int digits10() { return std::numeric_limits<Real>::digits10; }
  static int digits() { return precision_bits<Real>(); }
};

}  // namespace imsmc::reference::internal

namespace Eigen {
template <>
struct NumTraits<imsmc::reference::Float128>
    : imsmc::reference::internal::MultiprecisionNumTraits<imsmc::reference::Float128> {
  using Real = imsmc::reference::Float128;
};
template <>
struct NumTraits<imsmc::reference::Mp50>
    : imsmc::reference::internal::MultiprecisionNumTraits<imsmc::reference::Mp50> {
  using Real = imsmc::reference::Mp50;
};
template <>
struct NumTraits<imsmc::reference::MpDyn>
    : imsmc::reference::internal::MultiprecisionNumTraits<imsmc::reference::MpDyn> {
  using Real = imsmc::reference::MpDyn;
  static int digits10() { return static_cast<int>(Real::default_precision()); }
};
}  // namespace Eigen

namespace imsmc::reference {

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <typename T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using RowVec = Eigen::Matrix<T, 1, Eigen::Dynamic>;

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_EIGEN_GLUE_HPP
