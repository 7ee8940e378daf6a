// Tests of the C interface (imsmc/production_c.h, production/src/production_c.cc) on the host:
// every init/step/reset/accessor function of both scalars. The sector laws are checked against
// closed-form values of hand-picked gains; the paper-2 cores against the C++ core they wrap,
// bit for bit (the wrapper converts records field by field and must change no value), with
// both block-control modes and both initial-value forms (NULL and given) of the observer and
// the motor model.
#include "imsmc/production_c.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "imsmc/production.hpp"
#include "production_test_util.hpp"

namespace imsmc::production::test {
namespace {

// The functions of one scalar, so that each test runs for float and double.
#define IMSMC_C_API_TRAITS(Scalar, X)                                                   \
  struct CApi_##X {                                                                     \
    using T = Scalar;                                                                   \
    using DiscreteGains = imsmc_pr_sector_discrete_gains_##X;                           \
    using Discrete = imsmc_pr_sector_discrete_##X;                                      \
    using DiscreteOut = imsmc_pr_sector_discrete_out_##X;                               \
    using ContinuousGains = imsmc_pr_sector_continuous_gains_##X;                       \
    using Continuous = imsmc_pr_sector_continuous_##X;                                  \
    using ContinuousOut = imsmc_pr_sector_continuous_out_##X;                           \
    using BlockGains = imsmc_block_control_gains_##X;                                   \
    using Block = imsmc_block_control_##X;                                              \
    using BlockIn = imsmc_block_control_in_##X;                                         \
    using BlockOut = imsmc_block_control_out_##X;                                       \
    using ObserverGains = imsmc_flux_load_observer_gains_##X;                           \
    using Observer = imsmc_flux_load_observer_##X;                                      \
    using Estimate = imsmc_flux_load_estimate_##X;                                      \
    using MotorGains = imsmc_motor_discrete_gains_##X;                                  \
    using Motor = imsmc_motor_discrete_##X;                                             \
    using MotorStateC = imsmc_motor_state_##X;                                          \
    static constexpr auto discrete_init = imsmc_pr_sector_discrete_##X##_init;          \
    static constexpr auto discrete_step = imsmc_pr_sector_discrete_##X##_step;          \
    static constexpr auto discrete_reset = imsmc_pr_sector_discrete_##X##_reset;        \
    static constexpr auto continuous_init = imsmc_pr_sector_continuous_##X##_init;      \
    static constexpr auto continuous_step = imsmc_pr_sector_continuous_##X##_step;      \
    static constexpr auto continuous_reset = imsmc_pr_sector_continuous_##X##_reset;    \
    static constexpr auto block_init = imsmc_block_control_##X##_init;                  \
    static constexpr auto block_step = imsmc_block_control_##X##_step;                  \
    static constexpr auto block_reset = imsmc_block_control_##X##_reset;                \
    static constexpr auto block_im_hat = imsmc_block_control_##X##_im_hat;              \
    static constexpr auto observer_init = imsmc_flux_load_observer_##X##_init;          \
    static constexpr auto observer_step = imsmc_flux_load_observer_##X##_step;          \
    static constexpr auto observer_reset = imsmc_flux_load_observer_##X##_reset;        \
    static constexpr auto motor_init = imsmc_motor_discrete_##X##_init;                 \
    static constexpr auto motor_step = imsmc_motor_discrete_##X##_step;                 \
    static constexpr auto motor_reset = imsmc_motor_discrete_##X##_reset;               \
  };
IMSMC_C_API_TRAITS(float, f)
IMSMC_C_API_TRAITS(double, d)
#undef IMSMC_C_API_TRAITS

template <typename Api>
class CInterface : public ::testing::Test {};
using Apis = ::testing::Types<CApi_f, CApi_d>;
TYPED_TEST_SUITE(CInterface, Apis);

// S_d = (1, 0), F = (1/2, 1/4), K_d/|S_d Gamma| = 1/2, Delta_d = diag(0, 1), alpha = 1/2:
// s = x0, delta = |x1|, u = -(F x + sign(s) delta/2) outside the sector. All values below are
// exact in float.
template <typename Api>
typename Api::DiscreteGains discrete_gains(bool hysteresis) {
  using T = typename Api::T;
  return {{T(1), T(0)}, {T(0.5), T(0.25)}, T(2), T(0.5), {{T(0), T(0)}, {T(0), T(1)}}, T(0.5), hysteresis};
}

TYPED_TEST(CInterface, DiscreteSectorClosedForm) {
  using Api = TypeParam;
  using T = typename Api::T;
  typename Api::Discrete core;
  const auto g = discrete_gains<Api>(false);
  ASSERT_EQ(Api::discrete_init(&core, &g), IMSMC_OK);
  typename Api::DiscreteOut out;
  const T outside[2] = {T(-1), T(0.5)};  // s = -1, delta = 1/2: u = -(-3/8 - 1/4) = 5/8
  EXPECT_EQ(Api::discrete_step(&core, outside, &out), IMSMC_OK);
  EXPECT_EQ(out.s, T(-1));
  EXPECT_EQ(out.delta, T(0.5));
  EXPECT_EQ(out.u, T(0.625));
  EXPECT_FALSE(out.in_sector);
  EXPECT_TRUE(out.active);
  const T inside[2] = {T(0), T(1)};  // s = 0 <= delta = 1: u = 0
  EXPECT_EQ(Api::discrete_step(&core, inside, &out), IMSMC_OK);
  EXPECT_TRUE(out.in_sector);
  EXPECT_FALSE(out.active);
  EXPECT_EQ(out.u, T(0));
  const T nan_x[2] = {std::numeric_limits<T>::quiet_NaN(), T(0)};
  EXPECT_EQ(Api::discrete_step(&core, nan_x, &out), IMSMC_NON_FINITE_INPUT);
  EXPECT_EQ(out.status, IMSMC_NON_FINITE_INPUT);
  EXPECT_EQ(out.u, T(0));
}

TYPED_TEST(CInterface, DiscreteHysteresisResetTurnsTheLawOff) {
  using Api = TypeParam;
  using T = typename Api::T;
  typename Api::Discrete core;
  const auto g = discrete_gains<Api>(true);
  ASSERT_EQ(Api::discrete_init(&core, &g), IMSMC_OK);
  typename Api::DiscreteOut out;
  const T outside[2] = {T(1), T(0)};
  const T band[2] = {T(0.75), T(1)};  // s = 3/4, delta = 1: alpha delta = 1/2 < |s| <= delta
  Api::discrete_step(&core, outside, &out);
  EXPECT_TRUE(out.active);
  Api::discrete_step(&core, band, &out);
  EXPECT_TRUE(out.active);  // kept in the band
  Api::discrete_reset(&core);
  Api::discrete_step(&core, band, &out);
  EXPECT_FALSE(out.active);  // sigma(0-) = 0 after reset
  EXPECT_EQ(out.u, T(0));
}

TYPED_TEST(CInterface, DiscreteInvalidGainsGiveTheSafeOutput) {
  using Api = TypeParam;
  using T = typename Api::T;
  typename Api::Discrete core;
  auto g = discrete_gains<Api>(false);
  g.S_d_Gamma = T(0);
  EXPECT_EQ(Api::discrete_init(&core, &g), IMSMC_SINGULAR_GAIN);
  typename Api::DiscreteOut out;
  const T x[2] = {T(1), T(0)};
  EXPECT_EQ(Api::discrete_step(&core, x, &out), IMSMC_SINGULAR_GAIN);
  EXPECT_EQ(out.u, T(0));
  EXPECT_FALSE(out.active);
}

// S = (1, 0), G = (2, 1), SB = 1, Delta = diag(0, 1), alpha = 1/2: s = x0, delta = |x1|,
// u = -G x while sigma = 1.
TYPED_TEST(CInterface, ContinuousSectorClosedForm) {
  using Api = TypeParam;
  using T = typename Api::T;
  typename Api::Continuous core;
  const typename Api::ContinuousGains g{{T(1), T(0)}, {T(2), T(1)}, T(1), {{T(0), T(0)}, {T(0), T(1)}}, T(0.5)};
  ASSERT_EQ(Api::continuous_init(&core, &g), IMSMC_OK);
  typename Api::ContinuousOut out;
  const T outside[2] = {T(1), T(0)};
  EXPECT_EQ(Api::continuous_step(&core, outside, &out), IMSMC_OK);
  EXPECT_EQ(out.u, T(-2));
  EXPECT_TRUE(out.sigma);
  EXPECT_EQ(out.region, 2);
  const T band[2] = {T(0.75), T(1)};  // outer band: sigma kept, u = -(3/2 + 1)
  EXPECT_EQ(Api::continuous_step(&core, band, &out), IMSMC_OK);
  EXPECT_EQ(out.region, 1);
  EXPECT_TRUE(out.sigma);
  EXPECT_EQ(out.u, T(-2.5));
  Api::continuous_reset(&core);
  EXPECT_EQ(Api::continuous_step(&core, band, &out), IMSMC_OK);
  EXPECT_FALSE(out.sigma);
  EXPECT_EQ(out.u, T(0));
  const T inner[2] = {T(0), T(1)};
  EXPECT_EQ(Api::continuous_step(&core, inner, &out), IMSMC_OK);
  EXPECT_EQ(out.region, 0);
  typename Api::ContinuousGains bad = g;
  bad.SB = T(0);
  EXPECT_EQ(Api::continuous_init(&core, &bad), IMSMC_SINGULAR_GAIN);
  EXPECT_EQ(Api::continuous_step(&core, outside, &out), IMSMC_SINGULAR_GAIN);
}

template <typename Api>
typename Api::BlockGains c_block_gains(const BlockControlGains<typename Api::T>& g) {
  return {g.T_s, g.a, g.a2, g.c1, g.inv_c1, g.inv_c2, g.T_over_J, g.c_theta, g.c_load_theta, g.np, g.npT,
          g.m_i, g.m2, g.phi_ii, g.phi_ipsi, g.phi_wpsi, g.sigma_over_T, g.k1, g.k2, g.u0, g.u0_sq, g.g,
          g.psi2_min,
          g.mode == BlockControlMode::kObserver ? IMSMC_BLOCK_CONTROL_OBSERVER : IMSMC_BLOCK_CONTROL_FULL_STATE};
}

TYPED_TEST(CInterface, BlockControlEqualsTheCppCoreInBothModes) {
  using Api = TypeParam;
  using T = typename Api::T;
  for (const BlockControlMode mode : {BlockControlMode::kFullState, BlockControlMode::kObserver}) {
    const auto built = BlockControlGains<T>::from_motor(paper2_motor(), 0.001L, 0.9L, 0.9L, 330.0L, 1.9L, mode);
    ASSERT_EQ(built.status, Status::kOk);
    BlockControl<T> cpp(built.gains);
    typename Api::Block core;
    const auto cg = c_block_gains<Api>(built.gains);
    ASSERT_EQ(Api::block_init(&core, &cg), IMSMC_OK);
    const typename Api::BlockIn in{T(10), T(1), T(-2), T(0.5), T(0.3), T(1), {T(12), T(12), T(12)},
                                   {T(0.25), T(0.25), T(0.25)}};
    const BlockControlInput<T> cin{in.omega, in.i_alpha, in.i_beta, in.psi_alpha, in.psi_beta, in.TL,
                                   {T(12), T(12), T(12)}, {T(0.25), T(0.25), T(0.25)}};
    for (int k = 0; k < 2; ++k) {
      typename Api::BlockOut out;
      const auto expected = cpp.step(cin);
      EXPECT_EQ(Api::block_step(&core, &in, &out), static_cast<imsmc_status>(expected.status));
      for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(out.u[i], expected.u[i]);
        EXPECT_EQ(out.u_eq[i], expected.u_eq[i]);
        EXPECT_EQ(out.S[i], expected.S[i]);
      }
      EXPECT_EQ(out.Im_hat_next, expected.Im_hat_next);
      EXPECT_EQ(out.saturated, expected.saturated);
      EXPECT_EQ(Api::block_im_hat(&core), cpp.im_hat());
    }
    EXPECT_NE(Api::block_im_hat(&core), T(0));
    Api::block_reset(&core);
    EXPECT_EQ(Api::block_im_hat(&core), T(0));
  }
}

TYPED_TEST(CInterface, ObserverEqualsTheCppCoreWithPaperAndGivenInitialValues) {
  using Api = TypeParam;
  using T = typename Api::T;
  const auto built = FluxLoadObserverGains<T>::from_motor(paper2_motor(), 0.001L, 0.5L, -0.5L);
  ASSERT_EQ(built.status, Status::kOk);
  const auto& g = built.gains;
  const typename Api::ObserverGains cg{g.c1, g.T_over_J, g.l1, g.l2, g.a, g.m_i, g.npT};
  const typename Api::Estimate given{T(3), T(0.5), T(0.2), T(-0.1)};
  for (const bool paper_initial : {true, false}) {
    typename Api::Observer core;
    ASSERT_EQ(Api::observer_init(&core, &cg, paper_initial ? nullptr : &given), IMSMC_OK);
    const FluxLoadEstimate<T> start = paper_initial
                                          ? FluxLoadObserver<T>::kPaperInitial
                                          : FluxLoadEstimate<T>{given.omega_hat, given.TL_hat,
                                                                given.psi_hat_alpha, given.psi_hat_beta};
    const auto expected = FluxLoadObserver<T>::advance(g, start, T(10), T(1), T(-2));
    typename Api::Estimate next;
    EXPECT_EQ(Api::observer_step(&core, T(10), T(1), T(-2), &next), IMSMC_OK);
    EXPECT_EQ(next.omega_hat, expected.omega_hat);
    EXPECT_EQ(next.TL_hat, expected.TL_hat);
    EXPECT_EQ(next.psi_hat_alpha, expected.psi_hat_alpha);
    EXPECT_EQ(next.psi_hat_beta, expected.psi_hat_beta);
    Api::observer_reset(&core);  // back to `start`: the same step gives the same estimate
    typename Api::Estimate again;
    Api::observer_step(&core, T(10), T(1), T(-2), &again);
    EXPECT_EQ(again.psi_hat_alpha, expected.psi_hat_alpha);
    EXPECT_EQ(Api::observer_step(&core, std::numeric_limits<T>::infinity(), T(1), T(-2), &next),
              IMSMC_NON_FINITE_INPUT);
  }
  typename Api::Observer core;
  typename Api::ObserverGains bad = cg;
  bad.a = T(1);
  EXPECT_EQ(Api::observer_init(&core, &bad, nullptr), IMSMC_INVALID_GAINS);
}

TYPED_TEST(CInterface, MotorEqualsTheCppCoreFromZeroAndGivenStates) {
  using Api = TypeParam;
  using T = typename Api::T;
  const auto built = MotorDiscreteGains<T>::from_motor(paper2_motor(), 0.001L);
  ASSERT_EQ(built.status, Status::kOk);
  const auto& g = built.gains;
  const typename Api::MotorGains cg{g.T_s, g.c1, g.T_over_J, g.c_theta, g.c_load_theta, g.np,
                                    g.a, g.m_i, g.phi_ii, g.phi_ipsi, g.phi_wpsi, g.T_over_sigma};
  const typename Api::MotorStateC given{T(5), T(0.3), T(-0.2), T(1), T(2), T(0.1)};
  for (const bool zero_state : {true, false}) {
    typename Api::Motor core;
    ASSERT_EQ(Api::motor_init(&core, &cg, zero_state ? nullptr : &given), IMSMC_OK);
    const MotorState<T> start = zero_state ? MotorState<T>{}
                                           : MotorState<T>{given.omega, given.psi_alpha, given.psi_beta,
                                                           given.i_alpha, given.i_beta, given.theta};
    const auto expected = MotorDiscrete<T>::advance(g, start, T(100), T(-50), T(2));
    typename Api::MotorStateC next;
    EXPECT_EQ(Api::motor_step(&core, T(100), T(-50), T(2), &next), IMSMC_OK);
    EXPECT_EQ(next.omega, expected.omega);
    EXPECT_EQ(next.psi_alpha, expected.psi_alpha);
    EXPECT_EQ(next.psi_beta, expected.psi_beta);
    EXPECT_EQ(next.i_alpha, expected.i_alpha);
    EXPECT_EQ(next.i_beta, expected.i_beta);
    EXPECT_EQ(next.theta, expected.theta);
    Api::motor_reset(&core);
    typename Api::MotorStateC again;
    Api::motor_step(&core, T(100), T(-50), T(2), &again);
    EXPECT_EQ(again.i_alpha, expected.i_alpha);
  }
  typename Api::Motor core;
  typename Api::MotorGains bad = cg;
  bad.T_s = T(0);
  EXPECT_EQ(Api::motor_init(&core, &bad, nullptr), IMSMC_INVALID_GAINS);
}

}  // namespace
}  // namespace imsmc::production::test
