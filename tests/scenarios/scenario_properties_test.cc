// Closed-loop properties of the papers' scenarios (docs/scenarios.md):
// paper 1 position step, paper 2 full-state tracking, isolated hysteresis switches.
// Expected values are the papers' claims, identities of the laws (homogeneity in the state), and
// measured values with a stated margin where no closed form exists; each says which.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "scenario_constants.hpp"

namespace imsmc::oracle {
namespace {

using test::scenario_constants::kStep;
using test::scenario_constants::kTs;

// The time from which |x1| stays below 1 % of the step (3 s runs, reference laws), measured:
// paper1-continuous 1.74 s, paper1-continuous-certified 0.67 s, paper1-discrete 2.10 s (the
// papers' 2 % settling 1.54 s, 0.56 s, 1.74 s in docs/scenarios.md). Margin one sample Ts: the
// time is a sample instant, and after it the largest |x1| is 0.99783 %, 0.99053 %, 0.98962 % of
// the step (2e-3 to 1e-2 relative below the band), while the production cores differ from the
// reference by 4e-6 relative (float) in x1; so rounding of the gains can move the time by at
// most the sample at which a tie would sit, and a law or design regression that slows the
// settling by more than one sample fails.
double one_percent_time(const std::string& name) {
  if (name == "paper1-continuous") return 1.74;
  if (name == "paper1-continuous-certified") return 0.67;
  if (name == "paper1-discrete") return 2.10;
  throw std::invalid_argument("no measured 1 % time for " + name);
}
constexpr double kOneSample = kTs * (1.0 + 1e-9);  // one sample, above the rounding of t_k = k Ts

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
  EXPECT_LE(c.first_time_within_1pct_for_good, one_percent_time(GetParam()) + kOneSample);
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
      EXPECT_LE(c.first_time_within_1pct_for_good, one_percent_time(name) + kOneSample) << name << " " << impl_name(impl);
      EXPECT_GT(c.zero_u_samples, 0u) << name << " " << impl_name(impl);
    }
  }
}

// The continuous law evaluated continuously (switching events located by integrate_hybrid,
// exact flows per mode): the same claims hold along the continuous trajectory sampled at Ts, and
// the located events are few. Measured: 5 events (paper1-continuous) and 18 (certified), the
// 1 % times 1.79 s and 0.63 s (the 2 % settling 1.60 s and 0.54 s of docs/scenarios.md). Margins:
// one extra on/off pair (+2 events; a trajectory grazing |s| = delta or alpha delta within the
// locator's tolerance can add or drop a pair, as the float core's one extra sampled pair shows),
// and one sample on the 1 % time (see one_percent_time). A chattering loop would add O(100).
TEST(Paper1ContinuousEventLocated, SettlesWithIdleIntervalsNonIncreasingPNormAndFewEvents) {
  for (const char* name : {"paper1-continuous", "paper1-continuous-certified"}) {
    ScenarioConfig c = builtin_scenario(name);
    c.evaluation = "event_located";
    const ScenarioResult r = run_scenario(c, Impl::kReference, 34);
    const Paper1Check chk = check_paper1(r, kStep);
    const bool paper = std::string(name) == "paper1-continuous";
    EXPECT_GE(chk.first_time_within_1pct_for_good, 0.0) << name;
    EXPECT_LE(chk.first_time_within_1pct_for_good, (paper ? 1.82 : 0.63) + kOneSample) << name;
    EXPECT_GT(chk.zero_u_samples, 0u) << name;
    EXPECT_LE(chk.max_L_increase_rel, kLRoundingRel) << name;
    const auto events = r.summary.at("events").get<std::size_t>();
    EXPECT_GE(events, 1u) << name;
    EXPECT_LE(events, (paper ? 5u : 18u) + 2u) << name;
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
// degree 1 in x and u is odd and homogeneous of degree 1 (continuous (39) and discrete (47)), the
// plant is linear, so x(t; c x0) = c x(t; x0) for every real c != 0 and every sigma decision is
// the same: the time from which |x1| < 1 % of the step is the nominal step's, exactly, unless a
// sample of |x1|/step or of |s|/delta sat within rounding (1e-15 relative) of its threshold; the
// nominal runs keep 2e-3 relative away (see one_percent_time). Steps from 0.05 to 4 rad at
// RapidCheck's nominal size (spread over the whole range from the first case).
RC_GTEST_PROP(Paper1StepProperty, AnyStepSettlesAndPNormNeverIncreases, ()) {
  const double magnitude = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(5, 401)) / 100.0;  // 0.05 .. 4 rad
  const double step = *rc::gen::element(1.0, -1.0) * magnitude;
  const auto name = *rc::gen::element(std::string("paper1-continuous"), std::string("paper1-continuous-certified"),
                                      std::string("paper1-discrete"));
  static std::map<std::string, double> nominal;  // the 3.14 rad step's 1 % time, per scenario
  if (nominal.count(name) == 0) nominal[name] = check_paper1(run_step(name, kStep), kStep).first_time_within_1pct_for_good;
  const Paper1Check c = check_paper1(run_step(name, step), std::abs(step));
  RC_TAG(name);
  RC_ASSERT(c.first_time_within_1pct_for_good >= 0.0);
  RC_ASSERT(std::abs(c.first_time_within_1pct_for_good - nominal[name]) <= 1e-12);
  RC_ASSERT(c.zero_u_samples > 0u);
  RC_ASSERT(c.max_L_increase_rel <= kLRoundingRel);
}

// Hysteresis: along simulated trajectories the switches of sigma are isolated. Chattering at
// the sector boundary would toggle sigma on consecutive samples; the inner sector (alpha = 0.28)
// must keep every on/off pair apart by at least 2 samples, and the number of switches on
// [0, 3 s] must stay small (a chattering loop would switch O(100) times in 300 samples).
// Measured 6 (paper1-continuous) and 19 (certified) switches; margin one on/off pair (+2): a
// sample with |s| within rounding of delta or alpha delta can add or drop a pair, as the float
// core does for the certified design (20).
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
    EXPECT_LE(switches, (std::string(name) == "paper1-continuous" ? 6u : 19u) + 2u) << name;
    EXPECT_GE(min_gap, 0.02 - 1e-12) << name << ": two switches on consecutive samples";
  }
}

// Paper 2 full state (paper 2 Figs. 4-7: the speed "exactly tracks", the flux "with a slight
// amount of error"): over t in [2, 4] s, measured max |e_omega| = 0.154415 rad/s and max |e_psi|
// = 0.00557966 Wb^2 (reference and double agree to 1e-13 relative, float to 3e-5). Bounds: 0.155
// rad/s and 0.0056 Wb^2, 0.4 % above the measured values: more than 100 times the spread between
// the impls, so that libm or compiler differences (1e-16 relative per call, not amplified by the
// contracting loop to 1e-3) pass while a law or design regression worsening the tracking by
// 0.4 % fails. ||u|| <= u0 = 330 V always: the saturated u = u0 u_eq/||u_eq|| has norm u0 up to a
// few roundings (2-norm: sqrt and a division, < 4u relative), hence the 330 (1 + 4u) bound.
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
    EXPECT_LE(max_ew, 0.155) << impl_name(impl);
    EXPECT_LE(max_ep, 0.0056) << impl_name(impl);
    EXPECT_LE(max_u, 330.0 * (1.0 + 4.0 * std::numeric_limits<double>::epsilon())) << impl_name(impl);
  }
}

}  // namespace
}  // namespace imsmc::oracle
