// Paper 2 alpha-beta model: discretisation error of eq. (4), the printed-M erratum, exactness
// of the current-fed part, invariances, and the Taylor flow against an independent integrator.
// Scalar: Mp50 (50 digits, u = 2^-167 ~ 5e-51) unless stated.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

#include "imsmc/reference/integrate.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/transforms.hpp"
#include "support/compare.hpp"
#include "support/gen_models.hpp"
#include "support/paper_configs.hpp"

namespace {

using imsmc::reference::Mp50;
using imsmc::reference::MotorParams;
using imsmc::reference::MotorState2;
using imsmc::reference::Vec;
using imsmc::reference::Voltage2;
using R = Mp50;

using imsmc::test::dec;

/// Paper 2, Table 1 (exact decimals).
MotorParams<R> table1() { return imsmc::test::table1_machine<R>(); }

std::array<R, 6> as_array(const MotorState2<R>& x) {
  return {x.omega, x.psi_alpha, x.psi_beta, x.i_alpha, x.i_beta, x.theta};
}
Vec<R> as_vec(const MotorState2<R>& x) {
  Vec<R> v(6);
  v << x.omega, x.psi_alpha, x.psi_beta, x.i_alpha, x.i_beta, x.theta;
  return v;
}
MotorState2<R> from_vec(const Vec<R>& v) { return {v(0), v(1), v(2), v(3), v(4), v(5)}; }

/// Max-norm relative error over the state with floor 1 (the components are O(0.1..170)).
R state_error(const MotorState2<R>& a, const MotorState2<R>& b) {
  const auto va = as_array(a), vb = as_array(b);
  R num(0), den(1);
  for (std::size_t i = 0; i < 6; ++i) {
    num = std::max(num, R(abs(va[i] - vb[i])));
    den = std::max(den, std::max(R(abs(va[i])), R(abs(vb[i]))));
  }
  return num / den;
}

MotorState2<R> state_of(const imsmc::test::MotorPoint2& p) {
  return {R(p.omega), R(p.psi_alpha), R(p.psi_beta), R(p.i_alpha), R(p.i_beta), R(p.theta)};
}

/// The state of the reference vectors' first discrete-step line.
MotorState2<R> sample_state() {
  return {dec("-68.966"), dec("-0.235"), dec("-0.4808"), dec("4.634"), dec("2.264"), dec("2.675")};
}

/// The one sample the flow tests integrate: the Table 1 machine over T = 1 ms from sample_state().
struct FlowSample {
  MotorParams<R> m = table1();
  R T = dec("0.001");
  MotorState2<R> x = sample_state();
};

imsmc::reference::HeldInputRhs<R> voltage_fed_rhs(const MotorParams<R>& m) {
  return [m](const Vec<R>& x, const Vec<R>& u, Vec<R>& dx, const R&) {
    dx = as_vec(imsmc::reference::paper2_continuous_rhs(m, from_vec(x), Voltage2<R>{u(0), u(1)}, u(2)));
  };
}

TEST(Paper2Flow, TaylorFlowAgreesWithIndependentRkf78) {
  // Two independent integrators of the same ODE: the Taylor series (truncation < u per step)
  // and Odeint's RKF78 at local tolerance 1e-33 (integrate.hpp). RKF78 propagates its 8th-order
  // solution while controlling the 7(8) difference, so its actual error is below the tolerance;
  // over the O(10^3) steps of one 1 ms sample the bound is 1e-33 * steps * (1 + |x|) relative
  // to the max-norm floor 1, i.e. 1e-33 * 3e3 * 171 / 171 ~ 3e-30: tolerance 1e-29 per sample.
  const auto [m, T, x] = FlowSample{};
  const Voltage2<R> u{dec("83.19"), dec("70.13")};
  const R TL = dec("0.631");
  imsmc::reference::FlowStats taylor;
  const MotorState2<R> by_taylor = imsmc::reference::paper2_continuous_flow(m, T, x, u, TL, &taylor);
  Vec<R> uv(3);
  uv << u.u_alpha, u.u_beta, TL;
  imsmc::reference::OdeStats rk;
  const Vec<R> by_rk = imsmc::reference::integrate_held_input<R>(
      voltage_fed_rhs(m), as_vec(x), uv, R(0), T, imsmc::reference::default_ode_tolerance<R>(), &rk);
  const R err = state_error(by_taylor, from_vec(by_rk));
  std::cout << "Taylor order " << taylor.order << ", " << taylor.steps << " steps; RKF78 "
            << rk.steps << " steps; max relative difference "
            << imsmc::reference::to_decimal(err, 3) << std::endl;
  EXPECT_LE(err, dec("1e-29"));
  EXPECT_GT(taylor.steps, 0u);
}

TEST(Paper2Flow, SplittingTheSampleGivesTheSameFlow) {
  // The flow is a semigroup: phi_T = phi_{T/2} o phi_{T/2}. Both sides are Taylor flows at
  // truncation < u per step and ~N^2 roundings per step of relative size u; with <= 20 steps and
  // state scale <= 171 the difference is far below 1e-45 relative.
  const auto [m, T, x] = FlowSample{};
  const Voltage2<R> u{dec("-123.1"), dec("-241.1")};
  const R TL = dec("-0.146");
  const auto whole = imsmc::reference::paper2_continuous_flow(m, T, x, u, TL);
  const auto half = imsmc::reference::paper2_continuous_flow(m, T / 2, x, u, TL);
  const auto halves = imsmc::reference::paper2_continuous_flow(m, T / 2, half, u, TL);
  EXPECT_LE(state_error(whole, halves), dec("1e-45"));
}

/// The current-fed model with the rotor-frame current X = R(-np theta) I held constant:
/// state (omega, psi_alpha, psi_beta, theta), I(t) = R(np theta(t)) X.
imsmc::reference::OdeRhs<R> current_fed_rhs(const MotorParams<R>& m, const imsmc::reference::Planar<R>& X,
                                            const R& TL) {
  return [m, X, TL](const Vec<R>& y, Vec<R>& dy, const R&) {
    const auto c = imsmc::reference::paper2_constants(m, R(1));
    const auto I = imsmc::reference::rotate(X, R(m.np * y(3)));
    const R tau = I.y * y(1) - I.x * y(2);
    dy(0) = c.mu * tau - TL / m.J;
    dy(1) = -c.alpha * y(1) - m.np * y(0) * y(2) + c.alpha * m.M * I.x;
    dy(2) = -c.alpha * y(2) + m.np * y(0) * y(1) + c.alpha * m.M * I.y;
    dy(3) = y(0);
  };
}

struct CurrentFedComparison {
  R derived_error;       ///< max relative error of (omega, Psi, theta) of eq. (4) (derived)
  R printed_omega_gap;   ///< printed-M omega+ minus the integrated omega [rad/s]
  R predicted_gap;       ///< (M - 1) c1 tau, the gap the spurious M must produce
};

CurrentFedComparison compare_current_fed(const MotorState2<R>& x, const R& TL) {
  const MotorParams<R> m = table1();
  const R T = dec("0.001");
  const auto X = imsmc::reference::rotate(imsmc::reference::Planar<R>{x.i_alpha, x.i_beta},
                                          R(-m.np * x.theta));
  Vec<R> y0(4);
  y0 << x.omega, x.psi_alpha, x.psi_beta, x.theta;
  // Tolerance 1e-40: the integrated solution is then good to ~1e-37 relative (same bound as
  // in TaylorFlowAgreesWithIndependentRkf78, 1e-40 * 3e3 steps).
  const R tol = dec("1e-40");
  const Vec<R> y = imsmc::reference::integrate_rkf78<R>(current_fed_rhs(m, X, TL), y0, R(0), T, {tol, tol});
  const Voltage2<R> u{R(0), R(0)};  // the current line is not compared
  const auto derived = imsmc::reference::paper2_discrete_step(m, T, x, u, TL);
  const auto printed = imsmc::reference::paper2_discrete_step_printed_M(m, T, x, u, TL);
  R err(0);
  const R scale = std::max(R(1), R(abs(y(0))));
  err = std::max(err, R(abs(derived.omega - y(0)) / scale));
  err = std::max(err, R(abs(derived.psi_alpha - y(1)) / scale));
  err = std::max(err, R(abs(derived.psi_beta - y(2)) / scale));
  err = std::max(err, R(abs(derived.theta - y(3)) / scale));
  const auto c = imsmc::reference::paper2_constants(m, T);
  const R tau = x.i_beta * x.psi_alpha - x.i_alpha * x.psi_beta;
  return {err, printed.omega - y(0), (m.M - 1) * c.c1 * tau};
}

TEST(Paper2Discrete, CurrentFedPartIsExactAndPrintedMIsNot) {
  const CurrentFedComparison r = compare_current_fed(sample_state(), dec("0.631"));
  // Derived eq. (4): exact flow of the current-fed model; the only error left is the
  // integrator's (~1e-37, see compare_current_fed), so 1e-35.
  EXPECT_LE(r.derived_error, dec("1e-35")) << imsmc::reference::to_decimal(r.derived_error, 3);
  // Printed eq. (4): omega+ = omega + c1 M tau - (T/J) TL, so it misses the integrated
  // solution (= the derived omega+ to ~1e-37) by (M - 1) c1 tau, M = 0.377; measured here.
  std::cout << "printed-M erratum: omega+ misses the integrated current-fed solution by "
            << imsmc::reference::to_decimal(r.printed_omega_gap, 6) << " rad/s in one 1 ms step"
            << " (predicted (M-1) c1 tau = " << imsmc::reference::to_decimal(r.predicted_gap, 6)
            << ")" << std::endl;
  EXPECT_TRUE(imsmc::test::rel_close(r.printed_omega_gap, r.predicted_gap, dec("1e-30"), dec("1e-30"),
                                     "printed-M omega gap"));
  EXPECT_GT(abs(r.printed_omega_gap), dec("0.05"));  // [P2 (3)]: 0.06..0.11 rad/s per step
}

TEST(Paper2Discrete, CurrentFedPartExactOnFurtherStates) {
  // The other operating points of the reference vectors (a few only: each needs a 1e-40 RKF78
  // integration at 50 digits). Same tolerances as above.
  struct Point {
    const char *omega, *pa, *pb, *ia, *ib, *theta, *TL;
  };
  const Point points[] = {{"-125.03", "-0.1602", "-0.04279", "2.894", "-0.08981", "1.912", "-0.146"},
                          {"83.795", "-0.08", "-0.2796", "-2.014", "0.93", "-2.455", "0.485"},
                          {"45.987", "-0.5206", "-0.1485", "5.181", "4.995", "1.942", "-0.874"}};
  for (const Point& p : points) {
    const MotorState2<R> x{dec(p.omega), dec(p.pa), dec(p.pb), dec(p.ia), dec(p.ib), dec(p.theta)};
    const CurrentFedComparison r = compare_current_fed(x, dec(p.TL));
    EXPECT_LE(r.derived_error, dec("1e-35")) << p.omega;
    EXPECT_TRUE(imsmc::test::rel_close(r.printed_omega_gap, r.predicted_gap, dec("1e-30"),
                                       dec("1e-30"), "printed-M omega gap"));
  }
}

RC_GTEST_PROP(Paper2Discrete, LocalErrorAgainstVoltageFedModelIsSecondOrder, ()) {
  // One-step error e(T) = |discrete(T) - flow(T)| (max-norm over the state) of the full eq. (4)
  // against the voltage-fed continuous model: the Euler current line has local error
  // T^2/2 |d^2 I/dt^2| and the flux/speed lines inherit O(T^2) from the current varying in the
  // step, so e(T) = C2 T^2 + C3 T^3 + ... and e(T)/e(T/2) = 4 (1 + C3 T/(2 C2) + ...). With the
  // system's rates |lambda| <~ 1e3 1/s and T = 1e-5 s the correction is ~ lambda T/2 ~ 0.5 %,
  // inside the required 10 %. Roundoff (5e-51 * 170) is negligible next to e(T) ~ 1e-5.
  const auto p = *imsmc::test::gen_motor_point2();
  const MotorParams<R> m = table1();
  const MotorState2<R> x = state_of(p);
  const Voltage2<R> u{R(p.u_alpha), R(p.u_beta)};
  const R TL(p.TL);
  const R T = dec("1e-5");
  auto one_step_error = [&](const R& h) {
    const auto d = imsmc::reference::paper2_discrete_step(m, h, x, u, TL);
    const auto f = imsmc::reference::paper2_continuous_flow(m, h, x, u, TL);
    const auto a = as_array(d), b = as_array(f);
    R e(0);
    for (std::size_t i = 0; i < 6; ++i) e = std::max(e, R(abs(a[i] - b[i])));
    return e;
  };
  const R ratio = one_step_error(T) / one_step_error(T / 2);
  RC_TAG(static_cast<int>(std::floor(static_cast<double>(ratio) * 10)) / 10.0);
  RC_ASSERT(ratio >= R(3.6));
  RC_ASSERT(ratio <= R(4.4));
}

RC_GTEST_PROP(Paper2Flow, RotatingTheFrameCommutesWithTheFlow, ()) {
  // Rotating Psi, I and u by phi (theta, a mechanical angle that does not enter the dynamics,
  // unchanged) maps solutions to solutions, because J and the rotation commute. Both flows are
  // at working precision; the rotation itself rounds at ~u, so the difference is a few hundred
  // roundings of 5e-51 relative to scale: tolerance 1e-45.
  const auto p = *imsmc::test::gen_motor_point2();
  const double phi_d = *imsmc::test::gen_real(-3.14159, 3.14159);
  const MotorParams<R> m = table1();
  const R T = dec("0.001");
  const R phi(phi_d);
  using imsmc::reference::Planar;
  using imsmc::reference::rotate;
  const MotorState2<R> x = state_of(p);
  const Voltage2<R> u{R(p.u_alpha), R(p.u_beta)};
  auto rotated = [&phi](const MotorState2<R>& s) {
    const auto psi = rotate(Planar<R>{s.psi_alpha, s.psi_beta}, phi);
    const auto cur = rotate(Planar<R>{s.i_alpha, s.i_beta}, phi);
    return MotorState2<R>{s.omega, psi.x, psi.y, cur.x, cur.y, s.theta};
  };
  const auto uv = rotate(Planar<R>{u.u_alpha, u.u_beta}, phi);
  const auto lhs = imsmc::reference::paper2_continuous_flow(m, T, rotated(x), Voltage2<R>{uv.x, uv.y}, R(p.TL));
  const auto rhs = rotated(imsmc::reference::paper2_continuous_flow(m, T, x, u, R(p.TL)));
  RC_ASSERT(state_error(lhs, rhs) <= dec("1e-45"));
}

RC_GTEST_PROP(Paper2Discrete, SquaredFluxIdentityHolds, ()) {
  // |Psi+|^2 = a^2 |Psi|^2 + 2a(1-a) M Psi.I + (1-a)^2 M^2 |I|^2 ([P2 (4)]): the
  // rotation R(np dtheta) preserves the norm exactly in real arithmetic. In floating point the
  // computed cos/sin satisfy c^2 + s^2 = 1 + O(u) and each product/sum rounds once, so both
  // sides agree to ~10 u relative to |terms|: tolerance 64 u (u = 2^-167 for Mp50).
  const auto p = *imsmc::test::gen_motor_point2();
  const MotorParams<R> m = table1();
  const R T = dec("0.001");
  const MotorState2<R> x = state_of(p);
  const auto next = imsmc::reference::paper2_discrete_step(m, T, x, Voltage2<R>{R(p.u_alpha), R(p.u_beta)}, R(p.TL));
  const R a = imsmc::reference::paper2_constants(m, T).a;
  const R lhs = next.psi_alpha * next.psi_alpha + next.psi_beta * next.psi_beta;
  const R psi2 = x.psi_alpha * x.psi_alpha + x.psi_beta * x.psi_beta;
  const R dot = x.psi_alpha * x.i_alpha + x.psi_beta * x.i_beta;
  const R i2 = x.i_alpha * x.i_alpha + x.i_beta * x.i_beta;
  const R t1 = a * a * psi2, t2 = 2 * a * (1 - a) * m.M * dot, t3 = (1 - a) * (1 - a) * m.M * m.M * i2;
  const R rhs = t1 + t2 + t3;
  // Relative to the sum of the magnitudes of the terms: t2 may be negative and cancel.
  const R scale = t1 + abs(t2) + t3;
  RC_ASSERT(abs(lhs - rhs) <= 64 * imsmc::reference::unit_roundoff<R>() * scale);
}

}  // namespace

namespace {

TEST(Paper2Flow, TaylorFlowIsAtWorkingPrecision) {
  // The same flow at 50 and at 90 digits (MpDyn): the 90-digit result is a reference good to
  // ~1e-88, so their difference is the 50-digit flow's own error. Working precision means a few
  // hundred roundings of u50 = 2^-169 ~ 1.3e-51 relative to the state scale: tolerance 1e-47.
  // A 10 ms horizon at 170 rad/s and 300 V forces several Taylor steps.
  using imsmc::reference::MpDyn;
  using imsmc::reference::ScopedDigits;
  auto run = [](unsigned digits, imsmc::reference::FlowStats* stats) {
    const ScopedDigits scoped(digits);
    auto d = [](const char* s) { return imsmc::reference::parse_scalar<MpDyn>(s); };
    const MotorParams<MpDyn> m = imsmc::test::table1_machine<MpDyn>();
    const MotorState2<MpDyn> x{d("170"), d("0.4"), d("-0.3"), d("-6"), d("5.5"), d("3")};
    const auto next = imsmc::reference::paper2_continuous_flow(m, d("0.01"), x, Voltage2<MpDyn>{d("300"), d("-310")},
                                                               d("1.1"), stats);
    // Carry the result out as exact decimal text at the run's precision.
    return std::array<std::string, 6>{
        imsmc::reference::to_decimal(next.omega, 100),     imsmc::reference::to_decimal(next.psi_alpha, 100),
        imsmc::reference::to_decimal(next.psi_beta, 100),  imsmc::reference::to_decimal(next.i_alpha, 100),
        imsmc::reference::to_decimal(next.i_beta, 100),    imsmc::reference::to_decimal(next.theta, 100)};
  };
  imsmc::reference::FlowStats s50, s90;
  const auto lo = run(50, &s50);
  const auto hi = run(90, &s90);
  EXPECT_GT(s50.steps, 1u);
  const ScopedDigits scoped(100);
  MpDyn num(0), den(1);
  for (std::size_t i = 0; i < 6; ++i) {
    const MpDyn a = imsmc::reference::parse_scalar<MpDyn>(lo[i]);
    const MpDyn b = imsmc::reference::parse_scalar<MpDyn>(hi[i]);
    num = std::max(num, MpDyn(abs(a - b)));
    den = std::max(den, MpDyn(abs(b)));
  }
  std::cout << "50-digit flow over 10 ms: " << s50.steps << " Taylor steps (order " << s50.order
            << "), relative error " << imsmc::reference::to_decimal(MpDyn(num / den), 3) << std::endl;
  EXPECT_LE(num / den, imsmc::reference::parse_scalar<MpDyn>("1e-47"));
}

}  // namespace
