// Paper 1 models: exact ZOH of the position model (6), consistency of the dq model (1) with the
// field-orientation relations (2)-(4) and the corrected eq. (5), the PI current loops, and the
// Clarke/Park transforms shared with paper 2.
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <cmath>

#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/integrate.hpp"
#include "imsmc/reference/motor_paper1.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/transforms.hpp"
#include "support/compare.hpp"
#include "support/paper_configs.hpp"

namespace {

using imsmc::reference::Mat;
using imsmc::reference::Mp50;
using imsmc::reference::Vec;
using imsmc::test::dec;

/// Paper 2's Table 1 machine with f = 1e-3 N m s/rad ([P1 defaults]).
template <typename R>
imsmc::reference::MotorParams<R> machine(const char* f = "0.001") {
  return imsmc::test::table1_machine<R>(f);
}

TEST(Paper1PositionModel, MatchesFormulasItem9) {
  // Kt = np Lm psi_r*/Lr = 2 * 0.377 / 0.4128 = 1.826550..., b = Kt/J = 182.655 ([P1 defaults]).
  using R = Mp50;
  const auto pm = imsmc::reference::paper1_position_model(machine<R>(), R(1));
  EXPECT_TRUE(imsmc::test::rel_close(R(pm.B(1, 0)), R(R(2) * dec<R>("0.377") / dec<R>("0.4128") / dec<R>("0.01")),
                                     R(4) * imsmc::reference::unit_roundoff<R>(), R(1), "b"));
  EXPECT_NEAR(static_cast<double>(pm.B(1, 0)), 182.655, 5e-4);
  // -f/J from the rounded decimals f = 0.001, J = 0.01: three roundings, so within 4u of -0.1.
  EXPECT_TRUE(imsmc::test::rel_close(R(pm.A(1, 1)), dec<R>("-0.1"), R(4) * imsmc::reference::unit_roundoff<R>(), R(1), "-f/J"));
}

TEST(Paper1PositionModel, ClosedFormZohEqualsDesignCoreZoh) {
  // Two independent computations of the exact ZOH of (6): the closed form of [P1 (41)]
  // (scalar series, motor_paper1) and the design core's scaling-and-squaring expm (expm.hpp).
  // Both are accurate to a few tens of u; agreement to 1e-45 relative (u = 5e-51) at Ts = 0.01
  // (a_f Ts = 1e-3, series branch) and Ts = 20 (a_f Ts = 2, direct branch).
  using R = Mp50;
  const auto m = machine<R>();
  for (const char* ts : {"0.01", "20"}) {
    const R Ts = dec<R>(ts);
    const auto pm = imsmc::reference::paper1_position_model(m, R(1));
    const auto closed = imsmc::reference::paper1_position_zoh_closed_form(m, R(1), Ts);
    const auto core = imsmc::reference::zoh<R>(pm.A, pm.B, Ts);
    EXPECT_TRUE(imsmc::test::mat_close<R>(closed.Phi, core.Phi, dec<R>("1e-45"), R(1), ts));
    EXPECT_TRUE(imsmc::test::mat_close<R>(closed.Gamma, core.Gamma, dec<R>("1e-45"), R(1), ts));
  }
  // The numbers of [P1 (41)] at Ts = 0.01: Gamma = [0.009130, 1.825637].
  const auto closed = imsmc::reference::paper1_position_zoh_closed_form(m, R(1), dec<R>("0.01"));
  EXPECT_NEAR(static_cast<double>(closed.Gamma(0, 0)), 0.009130, 5e-7);
  EXPECT_NEAR(static_cast<double>(closed.Gamma(1, 0)), 1.825637, 5e-7);
}

TEST(Paper1PositionModel, ZohIsTheFlowWithHeldInput) {
  // The flow of x' = A x + B U (U held) over Ts, integrated by RKF78 (1e-33 local tolerance,
  // a handful of steps at these slow rates: error ~1e-32), equals Phi x + Gamma U from the
  // design core's zoh: tolerance 1e-30 relative to max(|x|, 1). Also with f = 0.
  using R = Mp50;
  for (const char* f : {"0.001", "0"}) {
    const auto m = machine<R>(f);
    const auto pm = imsmc::reference::paper1_position_model(m, R(1));
    const R Ts = dec<R>("0.01");
    const auto core = imsmc::reference::zoh<R>(pm.A, pm.B, Ts);
    Vec<R> x0(2);
    x0 << dec<R>("-3.14"), dec<R>("0.7");
    Vec<R> u(1);
    u << dec<R>("-1.3");
    const Mat<R> A = pm.A, B = pm.B;
    const imsmc::reference::HeldInputRhs<R> rhs = [&A, &B](const Vec<R>& x, const Vec<R>& in, Vec<R>& dx, const R&) {
      dx = A * x + B * in;
    };
    const Vec<R> flow = imsmc::reference::integrate_held_input<R>(rhs, x0, u, R(0), Ts,
                                                                 imsmc::reference::default_ode_tolerance<R>());
    const Mat<R> discrete = core.Phi * x0 + core.Gamma * u;
    EXPECT_TRUE(imsmc::test::mat_close<R>(Mat<R>(flow), discrete, dec<R>("1e-30"), R(1), f));
  }
  // f = 0: Phi = [[1, Ts], [0, 1]], Gamma = b [Ts^2/2; Ts] exactly (closed form, series branch).
  const auto m0 = machine<R>("0");
  const R Ts = dec<R>("0.01");
  const auto closed = imsmc::reference::paper1_position_zoh_closed_form(m0, R(1), Ts);
  const R b = imsmc::reference::paper1_torque_constant(m0, R(1)) / m0.J;
  EXPECT_EQ(closed.Phi(0, 1), Ts);
  EXPECT_EQ(closed.Phi(1, 1), R(1));
  EXPECT_TRUE(imsmc::test::rel_close(R(closed.Gamma(0, 0)), R(b * Ts * Ts / 2), R(4) * imsmc::reference::unit_roundoff<R>(), R(1e-30)));
}

TEST(Paper1Foc, FieldOrientedStateIsAnEquilibriumOfTheFluxAndReducesToModel6) {
  // At psi_dr = psi_r*, psi_qr = 0, i_ds = i_ds*, i_qs = i_qs* and omega_s = np omega_m + slip
  // (eqs. (2)-(4)), model (1)'s flux derivatives vanish and its speed derivative is the
  // corrected eq. (5): (Kt/J) i_qs - (f/J) omega_m - TL/J. Exact in real arithmetic; at 50
  // digits both sides are a few roundings of terms <= 1e3: tolerance 1e3 * 64 u absolute.
  using R = Mp50;
  const auto m = machine<R>();
  const R psi_r = R(1);
  const auto refs = imsmc::reference::foc_references_from_torque(m, psi_r, dec<R>("0.8"));
  const R omega = dec<R>("12.5"), TL = dec<R>("0.3");
  const imsmc::reference::MotorState1<R> x{psi_r, R(0), refs.i_ds, refs.i_qs, omega, R(0)};
  const auto dx = imsmc::reference::paper1_dq_rhs(m, x, imsmc::reference::VoltageDq<R>{R(0), R(0)},
                                                  imsmc::reference::foc_frame_speed(m, omega, refs.slip), TL);
  const R tol = R(64000) * imsmc::reference::unit_roundoff<R>();
  EXPECT_LE(abs(dx.psi_dr), tol);
  EXPECT_LE(abs(dx.psi_qr), tol);
  const auto mech = imsmc::reference::paper1_current_fed_rhs(m, psi_r, R(0), omega, refs.i_qs, TL);
  EXPECT_LE(abs(dx.omega_m - mech.y), tol);
  EXPECT_EQ(dx.theta_m, omega);
  // Eq. (3): the torque of the oriented state is the requested one.
  EXPECT_TRUE(imsmc::test::rel_close(imsmc::reference::paper1_torque(m, x), dec<R>("0.8"), R(16) * imsmc::reference::unit_roundoff<R>(), R(1)));
}

TEST(Paper1CurrentLoops, QCurrentStepFollowsTheFirstOrderClosedForm) {
  // With cross-coupling and EMF feed-forward the PI loop makes sigma Ls di/dt = -sigma Ls gamma'
  // i + Kp e + Ki xi exactly; with Kp = sigma Ls omega_c, Ki = sigma Ls gamma' omega_c
  // (pole-zero cancellation) the q current from rest follows i* (1 - e^{-omega_c t}) whatever
  // the flux and speed do, and the d current stays at i_ds* when xi_d(0) = i_ds*/omega_c.
  // Double precision, RKF78 local tolerance 1024 u = 2.3e-13 over ~100 steps: 1e-9 relative.
  using R = double;
  const auto m = machine<R>();
  const R psi_r = 1.0, omega_c = 2 * M_PI * 500;
  const auto gains = imsmc::reference::paper1_current_loop_gains(m, omega_c);
  const auto refs = imsmc::reference::foc_references_from_current(m, psi_r, 1.5);
  const R t_end = 2e-3;
  Vec<R> x0(8);
  x0 << psi_r, 0, refs.i_ds, 0, 0, 0, refs.i_ds / omega_c, 0;
  const imsmc::reference::OdeRhs<R> f = [&](const Vec<R>& v, Vec<R>& dv, const R&) {
    const imsmc::reference::DriveState1<R> s{{v(0), v(1), v(2), v(3), v(4), v(5)}, v(6), v(7)};
    const auto d = imsmc::reference::paper1_drive_rhs(m, gains, s, refs, 0.0);
    dv << d.motor.psi_dr, d.motor.psi_qr, d.motor.i_ds, d.motor.i_qs, d.motor.omega_m, d.motor.theta_m,
        d.xi_d, d.xi_q;
  };
  const Vec<R> x = imsmc::reference::integrate_rkf78<R>(f, x0, 0.0, t_end, imsmc::reference::default_ode_tolerance<R>());
  EXPECT_TRUE(imsmc::test::rel_close(x(3), 1.5 * (1 - std::exp(-omega_c * t_end)), 1e-9, 1.0, "i_qs"));
  EXPECT_TRUE(imsmc::test::rel_close(x(2), refs.i_ds, 1e-9, 1.0, "i_ds"));
  EXPECT_GT(x(4), 0.0);  // the motor started turning
}

}  // namespace

namespace {

TEST(Transforms, ClarkeParkRoundTripsAndInvariances) {
  // Closed forms: a balanced set A cos(wt - k 2pi/3) maps (amplitude-invariant) to the vector
  // A (cos wt, sin wt); the power-invariant map preserves v.i; Park by the vector's own angle
  // gives (A, 0); rotations compose. All exact in real arithmetic; at 50 digits each side is a
  // few roundings of O(1) terms plus cos/sin: tolerance 64 u absolute.
  using R = Mp50;
  using namespace imsmc::reference;
  const R tol = R(64) * unit_roundoff<R>();
  const R pi = boost::math::constants::pi<R>();
  const R A = dec<R>("1.7"), wt = dec<R>("0.65");
  const ThreePhase<R> abc{A * cos(wt), A * cos(wt - 2 * pi / 3), A * cos(wt + 2 * pi / 3)};
  const Planar<R> ab = clarke_amplitude_invariant(abc);
  EXPECT_LE(abs(ab.x - A * cos(wt)), tol);
  EXPECT_LE(abs(ab.y - A * sin(wt)), tol);
  const ThreePhase<R> back = inverse_clarke_amplitude_invariant(ab);
  EXPECT_LE(abs(back.a - abc.a) + abs(back.b - abc.b) + abs(back.c - abc.c), tol);
  const Planar<R> dq = park(ab, wt);
  EXPECT_LE(abs(dq.x - A), tol);
  EXPECT_LE(abs(dq.y), tol);
  const Planar<R> ab2 = inverse_park(dq, wt);
  EXPECT_LE(abs(ab2.x - ab.x) + abs(ab2.y - ab.y), tol);
  // Power invariance: v_abc . i_abc = v_ab . i_ab for zero-sequence-free sets.
  const ThreePhase<R> iabc{dec<R>("0.3"), dec<R>("-1.1"), dec<R>("0.8")};
  const Planar<R> v = clarke_power_invariant(abc), i = clarke_power_invariant(iabc);
  EXPECT_LE(abs(abc.a * iabc.a + abc.b * iabc.b + abc.c * iabc.c - (v.x * i.x + v.y * i.y)), tol);
  const ThreePhase<R> iback = inverse_clarke_power_invariant(i);
  EXPECT_LE(abs(iback.a - iabc.a) + abs(iback.b - iabc.b) + abs(iback.c - iabc.c), tol);
  // Rotations: R(a) R(b) = R(a + b), R(pi/2) = J exactly as rotate_quarter, v^T J w.
  const Planar<R> w{dec<R>("0.2"), dec<R>("-0.9")};
  const Planar<R> r1 = rotate(rotate(w, dec<R>("0.4")), dec<R>("1.1")), r2 = rotate(w, dec<R>("1.5"));
  EXPECT_LE(abs(r1.x - r2.x) + abs(r1.y - r2.y), tol);
  const Planar<R> jq = rotate_quarter(w), jr = rotate(w, R(pi / 2));
  EXPECT_LE(abs(jq.x - jr.x) + abs(jq.y - jr.y), tol);
  EXPECT_EQ(cross_J(Planar<R>{R(2), R(3)}, Planar<R>{R(5), R(7)}), R(3 * 5 - 2 * 7));
}

}  // namespace

namespace {

TEST(CrossModel, Paper1DqModelIsPaper2ModelInARotatingFrame) {
  // Two independent transcriptions of the same machine: paper 1's dq model (1) (sigma
  // dimensionless, gamma') and paper 2's alpha-beta model (sigma an inductance, beta, gamma).
  // With f = 0, a vector in the frame at angle theta_s obeys d/dt x_dq = R(-theta_s) dx_ab/dt -
  // omega_s J x_dq, so the flux and current derivatives must agree; the torque differs by the
  // Park scaling: paper 2's mu carries 3/2 ([P1 (1)]). Terms are <= ~1e4 (i' up to
  // gamma |i| + |u|/sigma), evaluated in a few roundings each: tolerance 1e4 * 64 u.
  using R = Mp50;
  using namespace imsmc::reference;
  const auto m = machine<R>("0");
  const R theta_s = dec<R>("0.83"), omega_s = dec<R>("250.5"), TL = dec<R>("0.4");
  const MotorState2<R> x2{dec<R>("120.5"), dec<R>("0.31"), dec<R>("-0.42"), dec<R>("3.3"), dec<R>("-4.1"), dec<R>("1.2")};
  const Voltage2<R> u2{dec<R>("210"), dec<R>("-95")};
  const auto d2 = paper2_continuous_rhs(m, x2, u2, TL);
  auto to_dq = [&theta_s](const R& a, const R& b) { return park(Planar<R>{a, b}, theta_s); };
  const auto psi = to_dq(x2.psi_alpha, x2.psi_beta), cur = to_dq(x2.i_alpha, x2.i_beta), v = to_dq(u2.u_alpha, u2.u_beta);
  const MotorState1<R> x1{psi.x, psi.y, cur.x, cur.y, x2.omega, x2.theta};
  const auto d1 = paper1_dq_rhs(m, x1, VoltageDq<R>{v.x, v.y}, omega_s, TL);
  auto expected = [&](const R& da, const R& db, const Planar<R>& x_dq) {
    const Planar<R> r = park(Planar<R>{da, db}, theta_s);
    return Planar<R>{r.x + omega_s * x_dq.y, r.y - omega_s * x_dq.x};  // - omega_s J x_dq
  };
  const Planar<R> dpsi = expected(d2.psi_alpha, d2.psi_beta, psi), di = expected(d2.i_alpha, d2.i_beta, cur);
  const R tol = R(640000) * unit_roundoff<R>();
  EXPECT_LE(abs(d1.psi_dr - dpsi.x), tol);
  EXPECT_LE(abs(d1.psi_qr - dpsi.y), tol);
  EXPECT_LE(abs(d1.i_ds - di.x), tol);
  EXPECT_LE(abs(d1.i_qs - di.y), tol);
  EXPECT_LE(abs((d1.omega_m + TL / m.J) - R(2) / R(3) * (d2.omega + TL / m.J)), tol);
  EXPECT_EQ(d1.theta_m, d2.theta);
}

}  // namespace
