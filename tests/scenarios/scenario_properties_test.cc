// Closed-loop properties of the papers' scenarios (docs/scenarios.md):
// paper 1 position step, paper 2 full-state tracking, isolated hysteresis switches.
// Expected values are the papers' claims and the project's stated bounds, not numbers from a
// previous run.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "imsmc/oracle/scenarios/scenarios.hpp"

namespace imsmc::oracle {
namespace {

constexpr double kStep = 3.14;  // paper 1's position step [rad]

// Rounding allowance for L = x^T P x in double: the quadratic form of a 2-vector is a sum of 4
// products (gamma_4 = 4u/(1-4u) relative to |x|^T |P| |x|). For the designs here P's off-diagonal
// is < 0.06 sqrt(P11 P22), so |x|^T|P||x| <= 1.06 x^T P x; add 4u for each of the two consecutive
// plant steps x+ = Phi x + Gamma u (2-term dot products, relative gamma_2 each, squared in L):
// total < 16 u = 1.8e-15 relative. An increase above 16 u * L_k is a real increase of L.
constexpr double kLRoundingRel = 16.0 * std::numeric_limits<double>::epsilon() / 2.0;

struct Paper1Check {
  double first_time_within_1pct_for_good = -1.0;  // earliest t after which |x1| < 1 % of the step
  double max_L_increase_rel = 0.0;
  std::size_t zero_u_samples = 0;
};

Paper1Check check_paper1(const ScenarioResult& r, double step) {
  Paper1Check c;
  const auto t = r.trace.values("t [s]");
  const auto x1 = r.trace.values("x1 [rad]");
  const auto u = r.trace.values("u [A]");
  const auto L = r.trace.values("L [-]");
  for (std::size_t k = x1.size(); k-- > 0;) {
    if (!(std::abs(x1[k]) < 0.01 * step)) {
      c.first_time_within_1pct_for_good = k + 1 < t.size() ? t[k + 1] : -1.0;
      break;
    }
    if (k == 0) c.first_time_within_1pct_for_good = 0.0;
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (u[k] == 0.0) ++c.zero_u_samples;
    if (k > 0) c.max_L_increase_rel = std::max(c.max_L_increase_rel, (L[k] - L[k - 1]) / L[k - 1]);
  }
  return c;
}

ScenarioResult run_step(const std::string& name, double step, Impl impl = Impl::kReference) {
  ScenarioConfig c = builtin_scenario(name);
  c.x0 = {-step, 0.0};
  c.position_step = step;
  return run_scenario(c, impl, 34);
}

class Paper1Step : public ::testing::TestWithParam<const char*> {};

TEST_P(Paper1Step, SettlesWithin1PercentIn3sWithIdleIntervalsAndNonIncreasingPNorm) {
  const ScenarioResult r = run_step(GetParam(), kStep);
  ASSERT_EQ(r.trace.rows.size(), 300u);  // 3 s at Ts = 0.01 s
  const Paper1Check c = check_paper1(r, kStep);
  EXPECT_GE(c.first_time_within_1pct_for_good, 0.0) << "|x1| not below 1 % of the step by t = 3 s";
  EXPECT_LT(c.first_time_within_1pct_for_good, 3.0);
  EXPECT_GT(c.zero_u_samples, 0u) << "the control is never inactive (paper: 'sometimes inactive')";
  EXPECT_LE(c.max_L_increase_rel, kLRoundingRel) << "x^T P x increased along the sampled trajectory";
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Paper1Step,
                         ::testing::Values("paper1-continuous", "paper1-continuous-certified", "paper1-discrete"));

// The same with the production cores (deployment gains rounded to double / float): the claims
// are about the closed loop, which rounding of the gains must not break.
TEST(Paper1StepProduction, DoubleAndFloatCoresSettleWithIdleIntervals) {
  for (const char* name : {"paper1-continuous-certified", "paper1-discrete"}) {
    for (Impl impl : {Impl::kDouble, Impl::kFloat}) {
      const Paper1Check c = check_paper1(run_step(name, kStep, impl), kStep);
      EXPECT_GE(c.first_time_within_1pct_for_good, 0.0) << name << " " << impl_name(impl);
      EXPECT_LT(c.first_time_within_1pct_for_good, 3.0) << name << " " << impl_name(impl);
      EXPECT_GT(c.zero_u_samples, 0u) << name << " " << impl_name(impl);
    }
  }
}

// The continuous law evaluated continuously (switching events located by integrate_hybrid,
// exact flows per mode): the same claims hold along the continuous trajectory sampled at Ts, and
// the located events are few (a chattering loop would hit max_events).
TEST(Paper1ContinuousEventLocated, SettlesWithIdleIntervalsNonIncreasingPNormAndFewEvents) {
  for (const char* name : {"paper1-continuous", "paper1-continuous-certified"}) {
    ScenarioConfig c = builtin_scenario(name);
    c.evaluation = "event_located";
    const ScenarioResult r = run_scenario(c, Impl::kReference, 34);
    const Paper1Check chk = check_paper1(r, kStep);
    EXPECT_GE(chk.first_time_within_1pct_for_good, 0.0) << name;
    EXPECT_LT(chk.first_time_within_1pct_for_good, 3.0) << name;
    EXPECT_GT(chk.zero_u_samples, 0u) << name;
    EXPECT_LE(chk.max_L_increase_rel, kLRoundingRel) << name;
    const auto events = r.summary.at("events").get<std::size_t>();
    EXPECT_GE(events, 1u) << name;
    EXPECT_LE(events, 30u) << name;
  }
}

TEST(Paper1Continuous, SummaryFlagsTheGainCondition) {
  const ScenarioResult bad = run_scenario(builtin_scenario("paper1-continuous"), Impl::kReference, 34);
  EXPECT_FALSE(bad.summary.at("K_ok").get<bool>());  // K = 45 < SB/2 = 913.7 ([P1 (40)])
  EXPECT_TRUE(bad.summary.contains("warning"));
  const ScenarioResult good = run_scenario(builtin_scenario("paper1-continuous-certified"), Impl::kReference, 34);
  EXPECT_TRUE(good.summary.at("K_ok").get<bool>());  // K = 45 > K_min = max(30.4, 8.56)
}

// Property over step sizes (and both step signs): the laws' s and delta are homogeneous of
// degree 1 in x, so the claims must hold for any step, not just 3.14 rad.
RC_GTEST_PROP(Paper1StepProperty, AnyStepSettlesAndPNormNeverIncreases, ()) {
  const double magnitude = *rc::gen::inRange(5, 400) / 100.0;  // 0.05 .. 4 rad
  const double step = *rc::gen::element(1.0, -1.0) * magnitude;
  const auto name = *rc::gen::element(std::string("paper1-continuous"), std::string("paper1-continuous-certified"),
                                      std::string("paper1-discrete"));
  const Paper1Check c = check_paper1(run_step(name, step), std::abs(step));
  RC_ASSERT(c.first_time_within_1pct_for_good >= 0.0);
  RC_ASSERT(c.first_time_within_1pct_for_good < 3.0);
  RC_ASSERT(c.zero_u_samples > 0u);
  RC_ASSERT(c.max_L_increase_rel <= kLRoundingRel);
}

// Hysteresis: along simulated trajectories the switches of sigma are isolated. Chattering at
// the sector boundary would toggle sigma on consecutive samples; the inner sector (alpha = 0.28)
// must keep every on/off pair apart by at least 2 samples, and the number of switches on
// [0, 3 s] must stay small (a chattering loop would switch O(100) times in 300 samples).
TEST(Paper1Hysteresis, SwitchesAreIsolatedOnZeroToThreeSeconds) {
  for (const char* name : {"paper1-continuous", "paper1-continuous-certified"}) {
    const ScenarioResult r = run_scenario(builtin_scenario(name), Impl::kReference, 34);
    const auto t = r.trace.values("t [s]");
    const auto sigma = r.trace.values("sigma");
    std::size_t switches = 0;
    double last = -1.0, min_gap = std::numeric_limits<double>::infinity();
    int prev = 0;  // sigma(0-) = 0 ([P1 (38)])
    for (std::size_t k = 0; k < t.size() && t[k] <= 3.0; ++k) {
      const int s = static_cast<int>(sigma[k]);
      if (s != prev) {
        ++switches;
        if (last >= 0.0) min_gap = std::min(min_gap, t[k] - last);
        last = t[k];
      }
      prev = s;
    }
    EXPECT_GE(switches, 1u) << name << ": starts outside S, so sigma must switch on";
    EXPECT_LE(switches, 30u) << name;
    EXPECT_GE(min_gap, 0.02 - 1e-12) << name << ": two switches on consecutive samples";
  }
}

// Paper 2 full state (the project's bounds in docs/scenarios.md; paper 2 Figs. 4-7): over
// t in [2, 4] s the speed error is <= 0.2 rad/s and the squared-flux error <= 0.01 Wb^2, and
// ||u|| <= u0 = 330 V always. The
// saturated u = u0 u_eq/||u_eq|| has norm u0 up to a few roundings (2-norm: sqrt and a division,
// < 4u relative), hence the 330 (1 + 4u) bound.
TEST(Paper2FullState, TracksSpeedAndFluxWithinBoundsAndRespectsVoltageLimit) {
  for (Impl impl : {Impl::kReference, Impl::kDouble}) {
    const ScenarioResult r = run_scenario(builtin_scenario("paper2-full-state"), impl, 34);
    const auto t = r.trace.values("t [s]");
    const auto ew = r.trace.values("e_omega [rad/s]");
    const auto ep = r.trace.values("e_psi2 [Wb^2]");
    const auto un = r.trace.values("u_norm [V]");
    ASSERT_EQ(t.size(), 4000u);
    double max_ew = 0.0, max_ep = 0.0, max_u = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      max_u = std::max(max_u, un[k]);
      if (t[k] >= 2.0) {
        max_ew = std::max(max_ew, std::abs(ew[k]));
        max_ep = std::max(max_ep, std::abs(ep[k]));
      }
    }
    EXPECT_LE(max_ew, 0.2) << impl_name(impl);
    EXPECT_LE(max_ep, 0.01) << impl_name(impl);
    EXPECT_LE(max_u, 330.0 * (1.0 + 4.0 * std::numeric_limits<double>::epsilon())) << impl_name(impl);
  }
}

}  // namespace
}  // namespace imsmc::oracle
