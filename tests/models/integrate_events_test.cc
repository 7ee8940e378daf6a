// Generic RKF78 integration with held inputs, sampled closed loops, and hybrid simulation with
// event location, all against closed forms. Scalar: Mp50 (u = 2^-167 ~ 5e-51).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/events.hpp"
#include "imsmc/reference/integrate.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/compare.hpp"
#include "support/paper_configs.hpp"

namespace {

using imsmc::reference::Mp50;
using imsmc::reference::Vec;
using R = Mp50;

using imsmc::test::dec;
R u_round() { return imsmc::reference::unit_roundoff<R>(); }

Vec<R> vec1(const R& a) {
  Vec<R> v(1);
  v << a;
  return v;
}

TEST(Rkf78, HarmonicOscillatorOverOneSampleMeetsOneEMinus30) {
  // x'' = -w^2 x with w = 500 rad/s (the motor's fastest rates) over one 1 ms sample:
  // closed form x = cos(w t), x' = -w sin(w t). Requirement of the motor module: relative error
  // <= 1e-30 per sample at 50 digits with the default tolerance (1e-33 local).
  const R w(500);
  const R T = dec("0.001");
  const imsmc::reference::OdeRhs<R> f = [&w](const Vec<R>& x, Vec<R>& dx, const R&) {
    dx(0) = x(1);
    dx(1) = -w * w * x(0);
  };
  Vec<R> x0(2);
  x0 << R(1), R(0);
  imsmc::reference::OdeStats stats;
  const Vec<R> x = imsmc::reference::integrate_rkf78<R>(f, x0, R(0), T, imsmc::reference::default_ode_tolerance<R>(), &stats);
  EXPECT_TRUE(imsmc::test::rel_close(x(0), R(cos(w * T)), dec("1e-30"), R(1), "x"));
  EXPECT_TRUE(imsmc::test::rel_close(x(1), R(-w * sin(w * T)), dec("1e-30"), w, "x'"));
  std::cout << "RKF78 accepted steps over the sample: " << stats.steps << std::endl;
}

TEST(Rkf78, SampledClosedLoopMatchesItsExactDiscretisation) {
  // x' = -a x + b u, u_k = -k x_k held: x_{k+1} = (e^{-aT} - k b (1 - e^{-aT})/a) x_k exactly.
  // Ten samples at 1e-33 local tolerance: relative error ~ 10 * 1e-33 * (few steps), so 1e-30.
  const R a(2), b(3), gain = dec("0.5"), T = dec("0.1");
  const imsmc::reference::HeldInputRhs<R> f = [&](const Vec<R>& x, const Vec<R>& u, Vec<R>& dx, const R&) {
    dx(0) = -a * x(0) + b * u(0);
  };
  const imsmc::reference::SampledController<R> ctrl = [&](std::size_t, const R&, const Vec<R>& x) {
    return vec1(R(-gain * x(0)));
  };
  const auto xs = imsmc::reference::simulate_sampled<R>(f, ctrl, vec1(R(1)), R(0), T, 10,
                                                        imsmc::reference::default_ode_tolerance<R>());
  ASSERT_EQ(xs.size(), 11u);
  const R e = exp(-a * T);
  const R factor = e - gain * b * (1 - e) / a;
  R expected(1);
  for (std::size_t k = 1; k <= 10; ++k) {
    expected *= factor;
    EXPECT_TRUE(imsmc::test::rel_close(xs[k](0), expected, dec("1e-30"), dec("1e-40"), "x_k"));
  }
}

TEST(EventLocation, SignChangeOfASmoothFunctionToWorkingPrecision) {
  // g(t) = t^3 - 2 on [1, 2]: root 2^(1/3). The located end of the bracket is within the bracket
  // width 8u*2 plus the root's conditioning (|g'| = 3 * 2^(2/3) ~ 4.8, evaluation error ~ 4u):
  // 32 u absolute.
  const std::function<R(const R&)> g = [](const R& t) { return t * t * t - 2; };
  const R tol = 8 * u_round() * 2;
  const R root = imsmc::reference::locate_sign_change<R>(g, R(1), R(2), g(R(1)), g(R(2)), tol);
  EXPECT_LE(abs(root - R(cbrt(R(2)))), 32 * u_round());
}

/// Mode 0: x' = -x (flow x e^{-dt}); mode 1: x' = 1 (flow x + dt). Guard of mode 0: x - 1/2
/// (reached from above), guard of mode 1: x - 3/4. Each event toggles the mode. From x(0) = 1
/// in mode 0 the events are at ln 2, + 1/4, + ln(3/2), + 1/4, ... (closed form).
imsmc::reference::HybridSystem<R> sawtooth(bool exact_flow) {
  imsmc::reference::HybridSystem<R> sys;
  if (exact_flow) {
    sys.flow = [](const Vec<R>& x, int mode, const R&, const R& dt) {
      return mode == 0 ? vec1(R(x(0) * exp(-dt))) : vec1(R(x(0) + dt));
    };
  } else {
    sys.flow = imsmc::reference::make_rkf78_mode_flow<R>(
        [](const Vec<R>& x, int mode, Vec<R>& dx, const R&) { dx(0) = mode == 0 ? R(-x(0)) : R(1); },
        imsmc::reference::default_ode_tolerance<R>());
  }
  sys.guard = [](const Vec<R>& x, int mode, const R&) {
    return mode == 0 ? R(x(0) - R(1) / 2) : R(x(0) - R(3) / 4);
  };
  sys.reset = [](Vec<R>&, int& mode, const R&) { mode = 1 - mode; };
  return sys;
}

std::vector<R> sawtooth_event_times() {
  const R ln2 = log(R(2)), ln15 = log(R(3) / 2), q = R(1) / 4;
  return {ln2, ln2 + q, ln2 + q + ln15, ln2 + 2 * q + ln15};
}

TEST(EventLocation, LinearSwitchedSystemWithExactFlowToWorkingPrecision) {
  imsmc::reference::HybridOptions<R> opt{dec("0.05"), std::nullopt, 100};
  const auto result = imsmc::reference::integrate_hybrid(sawtooth(true), vec1(R(1)), 0, R(0), R(2), opt);
  const auto expected = sawtooth_event_times();  // the fifth event, at 2.0027, is after t1 = 2
  ASSERT_EQ(result.events.size(), expected.size());
  // Per event: bracket width <= 8u*2 = 16u, guard evaluated with ~2u error against slope >= 1/2
  // (4u in time), and each event inherits the previous one's error: <= 4 * 20u = 80u -> 128u.
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_LE(abs(result.events[i].t - expected[i]), 128 * u_round())
        << "event " << i << " at " << imsmc::reference::to_decimal(result.events[i].t);
    EXPECT_EQ(result.events[i].mode_before, static_cast<int>(i % 2));
    EXPECT_EQ(result.events[i].mode_after, static_cast<int>(1 - i % 2));
  }
  const R x_final = R(3) / 4 * exp(-(R(2) - expected.back()));
  EXPECT_EQ(result.mode, 0);
  EXPECT_LE(abs(result.x(0) - x_final), 256 * u_round());
}

TEST(EventLocation, LinearSwitchedSystemWithRkf78FlowToIntegratorAccuracy) {
  // The RKF78 flow is accurate to ~1e-33 per re-integration; with guard slopes >= 1/2 each event
  // time is good to ~1e-32: tolerance 1e-30.
  imsmc::reference::HybridOptions<R> opt{dec("0.05"), std::nullopt, 100};
  const auto result = imsmc::reference::integrate_hybrid(sawtooth(false), vec1(R(1)), 0, R(0), R(2), opt);
  const auto expected = sawtooth_event_times();
  ASSERT_EQ(result.events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_LE(abs(result.events[i].t - expected[i]), dec("1e-30")) << "event " << i;
  }
}

TEST(EventLocation, EventBudgetIsEnforced) {
  // A reset that restarts the decay makes an event every ln 2 s: 144 in 100 s, over a budget of 5.
  imsmc::reference::HybridSystem<R> sys = sawtooth(true);
  sys.reset = [](Vec<R>& x, int&, const R&) { x(0) = R(1); };
  imsmc::reference::HybridOptions<R> opt{dec("10"), std::nullopt, 5};
  EXPECT_THROW(imsmc::reference::integrate_hybrid(sys, vec1(R(1)), 0, R(0), R(100), opt),
               imsmc::NumericalError);
}

}  // namespace
