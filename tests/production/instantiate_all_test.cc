// Explicit instantiation of every production template for both scalars:
// every member of every core and Gains record is compiled, for float and for double.
#include <gtest/gtest.h>

#include "imsmc/production.hpp"

namespace imsmc::production {

template struct PrSectorDiscreteGains<float, 2>;
template struct PrSectorDiscreteGains<double, 2>;
template struct PrSectorDiscreteGains<float, 3>;
template struct PrSectorDiscreteGains<double, 3>;
template class PrSectorDiscrete<float, 2>;
template class PrSectorDiscrete<double, 2>;
template class PrSectorDiscrete<float, 3>;
template class PrSectorDiscrete<double, 3>;

template struct PrSectorContinuousGains<float, 2>;
template struct PrSectorContinuousGains<double, 2>;
template struct PrSectorContinuousGains<float, 1>;
template struct PrSectorContinuousGains<double, 1>;
template class PrSectorContinuous<float, 2>;
template class PrSectorContinuous<double, 2>;
template class PrSectorContinuous<float, 1>;
template class PrSectorContinuous<double, 1>;

template struct BlockControlGains<float>;
template struct BlockControlGains<double>;
template class BlockControl<float>;
template class BlockControl<double>;

template struct FluxLoadObserverGains<float>;
template struct FluxLoadObserverGains<double>;
template class FluxLoadObserver<float>;
template class FluxLoadObserver<double>;

template struct MotorDiscreteGains<float>;
template struct MotorDiscreteGains<double>;
template class MotorDiscrete<float>;
template class MotorDiscrete<double>;

template struct FieldOrientationGains<float>;
template struct FieldOrientationGains<double>;
template class FieldOrientation<float>;
template class FieldOrientation<double>;
template struct Rotation<float>;
template struct Rotation<double>;

// Builders are member templates on the design scalar: instantiate the three design scalars.
#define IMSMC_PROD_INSTANTIATE_BUILDERS(T, D)                                                        \
  template BuildResult<PrSectorDiscreteGains<T, 2>> PrSectorDiscreteGains<T, 2>::from_design<D>(   \
      const Matrix<D, 2>&, const Vector<D, 2>&, const Vector<D, 2>&, const Matrix<D, 2>&, D, D, bool) noexcept; \
  template BuildResult<PrSectorDiscreteGains<T, 2>> PrSectorDiscreteGains<T, 2>::from_riccati<D>(  \
      const Matrix<D, 2>&, const Vector<D, 2>&, const Matrix<D, 2>&, const Matrix<D, 2>&, D, D, bool) noexcept; \
  template BuildResult<PrSectorContinuousGains<T, 2>> PrSectorContinuousGains<T, 2>::from_design<D>( \
      const Matrix<D, 2>&, const Vector<D, 2>&, const Vector<D, 2>&, const Matrix<D, 2>&, D, D) noexcept; \
  template BuildResult<PrSectorContinuousGains<T, 2>> PrSectorContinuousGains<T, 2>::from_riccati<D>( \
      const Matrix<D, 2>&, const Vector<D, 2>&, const Matrix<D, 2>&, const Matrix<D, 2>&, D, D) noexcept; \
  template BuildResult<BlockControlGains<T>> BlockControlGains<T>::from_motor<D>(                  \
      const MotorParameters<D>&, D, D, D, D, D, BlockControlMode, D) noexcept;                       \
  template BuildResult<FluxLoadObserverGains<T>> FluxLoadObserverGains<T>::from_motor<D>(          \
      const MotorParameters<D>&, D, D, D) noexcept;                                                  \
  template BuildResult<MotorDiscreteGains<T>> MotorDiscreteGains<T>::from_motor<D>(                \
      const MotorParameters<D>&, D) noexcept;                                                        \
  template BuildResult<FieldOrientationGains<T>> FieldOrientationGains<T>::from_motor<D>(          \
      D, D, D, D, D, D) noexcept;

IMSMC_PROD_INSTANTIATE_BUILDERS(float, float)
IMSMC_PROD_INSTANTIATE_BUILDERS(float, double)
IMSMC_PROD_INSTANTIATE_BUILDERS(float, long double)
IMSMC_PROD_INSTANTIATE_BUILDERS(double, float)
IMSMC_PROD_INSTANTIATE_BUILDERS(double, double)
IMSMC_PROD_INSTANTIATE_BUILDERS(double, long double)
#undef IMSMC_PROD_INSTANTIATE_BUILDERS

// The free function templates of transforms.hpp.
template Vec2<float> clarke<float>(float, float, float) noexcept;
template Vec2<double> clarke<double>(double, double, double) noexcept;
template Vector<float, 3> inverse_clarke<float>(const Vec2<float>&) noexcept;
template Vector<double, 3> inverse_clarke<double>(const Vec2<double>&) noexcept;
template Vec2<float> clarke_power_invariant<float>(float, float, float) noexcept;
template Vec2<double> clarke_power_invariant<double>(double, double, double) noexcept;
template Vec2<float> park<float>(const Vec2<float>&, const Rotation<float>&) noexcept;
template Vec2<double> park<double>(const Vec2<double>&, const Rotation<double>&) noexcept;
template Vec2<float> park<float>(const Vec2<float>&, float) noexcept;
template Vec2<double> park<double>(const Vec2<double>&, double) noexcept;
template Vec2<float> inverse_park<float>(const Vec2<float>&, const Rotation<float>&) noexcept;
template Vec2<double> inverse_park<double>(const Vec2<double>&, const Rotation<double>&) noexcept;
template Vec2<float> inverse_park<float>(const Vec2<float>&, float) noexcept;
template Vec2<double> inverse_park<double>(const Vec2<double>&, double) noexcept;
// field_weakening.hpp
template FluxReference<float> field_weakening_flux_reference<float>(float, float, float) noexcept;
template FluxReference<double> field_weakening_flux_reference<double>(double, double, double) noexcept;

}  // namespace imsmc::production

namespace {

// Every step is noexcept and every record is trivially copyable (firmware can memcpy gains).
static_assert(noexcept(std::declval<imsmc::production::BlockControl<float>&>().step({})));
static_assert(noexcept(std::declval<imsmc::production::PrSectorDiscrete<double, 2>&>().step({})));
static_assert(noexcept(std::declval<imsmc::production::PrSectorContinuous<double, 2>&>().step({})));
static_assert(noexcept(std::declval<imsmc::production::FluxLoadObserver<float>&>().step(0.f, 0.f, 0.f)));
static_assert(noexcept(std::declval<imsmc::production::MotorDiscrete<double>&>().step(0., 0., 0.)));
static_assert(std::is_trivially_copyable_v<imsmc::production::BlockControlGains<double>>);
static_assert(std::is_trivially_copyable_v<imsmc::production::PrSectorDiscreteGains<float, 2>>);
static_assert(std::is_trivially_copyable_v<imsmc::production::BlockControl<float>>);

TEST(ProductionInstantiation, StatusNamesAreDistinct) {
  using imsmc::production::Status;
  const Status all[] = {Status::kOk, Status::kSaturated, Status::kNonFiniteInput, Status::kFluxTooSmall,
                        Status::kSingularGain, Status::kInvalidGains, Status::kOverflow};
  for (const Status a : all) {
    for (const Status b : all) {
      if (a != b) {
        EXPECT_STRNE(to_string(a), to_string(b));
      }
    }
    EXPECT_EQ(imsmc::production::is_fault(a), a != Status::kOk && a != Status::kSaturated);
  }
  EXPECT_STREQ(imsmc::production::kVersion, "0.1.0");
}

TEST(ProductionInstantiation, AllFiniteDetectsEveryNonFinite) {
  using imsmc::production::internal::all_finite;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double big = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_TRUE(all_finite(0.0, -0.0, big, -big, tiny, 1.0));
  EXPECT_FALSE(all_finite(0.0, nan));
  EXPECT_FALSE(all_finite(inf, 0.0));
  EXPECT_FALSE(all_finite(1.0, -inf, 2.0));
  EXPECT_TRUE(all_finite(std::numeric_limits<float>::max(), 1.0f));
  EXPECT_FALSE(all_finite(std::numeric_limits<float>::infinity()));
}

}  // namespace

namespace {

/// internal::sincos: <= 2u relative on the polynomial path (|x| <= 1/2) and the libm path
/// (math_internal.hpp derives <= 1.9u); long double sinl/cosl as the reference (2^-64).
template <typename T>
void sincos_bound() {
  const long double u = std::numeric_limits<T>::epsilon() / 2.0L;
  long double worst = 0;
  for (int k = -200000; k <= 200000; ++k) {
    const T x = T(k) * T(1.25e-5) + T(k % 7) * T(1e-9);  // [-2.5, 2.5], both paths, dense near 0
    T c, s;
    imsmc::production::internal::sincos(x, c, s);
    const long double ls = std::sin(static_cast<long double>(x)), lc = std::cos(static_cast<long double>(x));
    if (ls != 0) worst = std::fmax(worst, std::fabs(s - ls) / std::fabs(ls));
    worst = std::fmax(worst, std::fabs(c - lc) / std::fabs(lc));
  }
  EXPECT_LE(worst, 2 * u) << "worst relative error " << static_cast<double>(worst / u) << " u";
}
TEST(ProductionInternal, SincosWithinTwoUDouble) { sincos_bound<double>(); }
TEST(ProductionInternal, SincosWithinTwoUFloat) { sincos_bound<float>(); }

}  // namespace
