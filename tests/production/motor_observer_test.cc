// Tests of the production discrete motor model ([P2 (4)]) and the flux/load observer
// ([P2 (15)]): reference vectors with budget tolerances, closed-form identities (|Psi+|^2 formula,
// e_psi+ = a G e_psi, the (16) load/speed error recursion, the deadbeat observer gains), and
// every bad-input path.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "imsmc/production/flux_load_observer.hpp"
#include "imsmc/production/motor_discrete.hpp"
#include "paper2_budget.hpp"
#include "support/generators.hpp"

namespace imsmc::production::test {
namespace {

template <typename T>
MotorDiscreteGains<T> motor_gains() {
  auto r = MotorDiscreteGains<T>::from_motor(paper2_motor(), 0.001L);
  EXPECT_EQ(r.status, Status::kOk);
  return r.gains;
}
template <typename T>
FluxLoadObserverGains<T> observer_gains(LD l1 = 0.5L, LD l2 = -0.5L) {
  auto r = FluxLoadObserverGains<T>::from_motor(paper2_motor(), 0.001L, l1, l2);
  EXPECT_EQ(r.status, Status::kOk);
  return r.gains;
}

template <typename T>
void motor_reference_vectors() {
  const char* names[6] = {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"};
  for_each_reference_vector("motor.discrete_step", 4, [&](const nlohmann::json& v) {
    const auto& rq = v["request"];
    std::array<LD, 6> x{};
    for (int j = 0; j < 6; ++j) x[j] = ld(rq["x"][names[j]]);
    const LD ua = ld(rq["u"]["u_alpha"]), ub = ld(rq["u"]["u_beta"]), TL = ld(rq["TL"]);
    MotorDiscrete<T> m(motor_gains<T>(), MotorState<T>{T(x[0]), T(x[1]), T(x[2]), T(x[3]), T(x[4]), T(x[5])});
    const auto out = m.step(T(ua), T(ub), T(TL));
    ASSERT_EQ(out.status, Status::kOk);
    const auto b = motor_budget<T>(x, ua, ub, TL, true);
    const T got[6] = {out.x.omega, out.x.psi_alpha, out.x.psi_beta, out.x.i_alpha, out.x.i_beta, out.x.theta};
    for (int j = 0; j < 6; ++j) {
      // Tolerance: running-error budget of the exact sequence (inputs and gains rounded), x1.01.
      EXPECT_LE(std::fabs(got[j] - ld(v["expected"]["x"][names[j]])), 1.01L * b[j].e) << names[j];
    }
  });
}
TEST(MotorDiscrete, ReferenceVectorsDouble) { motor_reference_vectors<double>(); }
TEST(MotorDiscrete, ReferenceVectorsFloat) { motor_reference_vectors<float>(); }

TEST(MotorDiscrete, BuilderMatchesItem5Table) {
  // [P2 (1)] table (6-8 digits): half a unit of the last printed digit.
  const auto g = motor_gains<double>();
  EXPECT_NEAR(g.a, 0.97582984, 0.5e-8);
  EXPECT_NEAR(g.T_over_sigma, 0.017955, 0.5e-6);
  EXPECT_NEAR(g.c1, 0.270658, 0.5e-6);
  EXPECT_NEAR(1.0 - g.phi_ii, 0.001 * 402.6218, 0.5e-7);
  EXPECT_EQ(g.np, 2.0);
}

/// [P2 (4)]: |Psi_{k+1}|^2 = a^2 |Psi|^2 + 2a(1-a) M Psi.i + (1-a)^2 M^2 |i|^2 exactly.
template <typename T>
void flux_norm_identity() {
  const Paper2Exact p = paper2_exact();
  const std::array<LD, 6> x{LD(T(*imsmc::test::gen_real(-200, 200))), LD(T(*imsmc::test::gen_real(-1, 1))),
                            LD(T(*imsmc::test::gen_real(-1, 1))), LD(T(*imsmc::test::gen_real(-10, 10))),
                            LD(T(*imsmc::test::gen_real(-10, 10))), LD(T(*imsmc::test::gen_real(-4, 4)))};
  const LD ua = T(*imsmc::test::gen_real(-330, 330)), ub = T(*imsmc::test::gen_real(-330, 330)),
           TL = T(*imsmc::test::gen_real(-2, 2));
  const auto n = MotorDiscrete<T>::advance(motor_gains<T>(), MotorState<T>{T(x[0]), T(x[1]), T(x[2]), T(x[3]), T(x[4]), T(x[5])},
                                           T(ua), T(ub), T(TL));
  const LD got = LD(n.psi_alpha) * n.psi_alpha + LD(n.psi_beta) * n.psi_beta;
  const LD expected = p.a * p.a * (x[1] * x[1] + x[2] * x[2]) +
                      2 * p.a * (1 - p.a) * p.M * (x[1] * x[3] + x[2] * x[4]) +
                      (1 - p.a) * (1 - p.a) * p.M * p.M * (x[3] * x[3] + x[4] * x[4]);
  const auto b = motor_budget<T>(x, ua, ub, TL, false);
  // Tolerance: d|Psi|^2 <= 2 |psi_a| E(psi_a) + 2 |psi_b| E(psi_b) + E^2 terms; 1e-15 relative
  // for the long-double evaluation.
  const LD tol = 2 * (std::fabs(b[1].v) * b[1].e + std::fabs(b[2].v) * b[2].e) + b[1].e * b[1].e +
                 b[2].e * b[2].e + 1e-15L * expected;
  RC_ASSERT(std::fabs(got - expected) <= tol);
}
RC_GTEST_PROP(MotorDiscreteProp, FluxNormIdentityDouble, ()) { flux_norm_identity<double>(); }
RC_GTEST_PROP(MotorDiscreteProp, FluxNormIdentityFloat, ()) { flux_norm_identity<float>(); }

template <typename T>
void motor_bad_inputs() {
  const MotorState<T> x0{T(10), T(0.3), T(-0.2), T(1), T(2), T(0.5)};
  MotorDiscrete<T> m(motor_gains<T>(), x0);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  auto same = [&](const MotorState<T>& a) {
    return a.omega == x0.omega && a.psi_alpha == x0.psi_alpha && a.psi_beta == x0.psi_beta &&
           a.i_alpha == x0.i_alpha && a.i_beta == x0.i_beta && a.theta == x0.theta;
  };
  for (const auto& args : {std::array<T, 3>{nan, T(0), T(0)}, {T(0), inf, T(0)}, {T(0), T(0), -inf}}) {
    const auto o = m.step(args[0], args[1], args[2]);
    EXPECT_EQ(o.status, Status::kNonFiniteInput);
    EXPECT_TRUE(same(o.x));
    EXPECT_TRUE(same(m.state()));
  }
  MotorState<T> bad = x0;
  bad.theta = nan;
  m.set_state(bad);
  EXPECT_EQ(m.step(T(0), T(0), T(0)).status, Status::kNonFiniteInput);
  m.reset();
  EXPECT_TRUE(same(m.state()));
  // Finite but overflowing: omega = max/2, i_b = max/2 -> tau = 0.15 max and
  // omega+ = 0.5 max + c1 tau (0.04 max) ... finite, but omega = 0.99 max tips it over.
  bad = x0;
  bad.omega = std::numeric_limits<T>::max() * T(0.99);
  bad.i_beta = std::numeric_limits<T>::max() / 2;
  m.set_state(bad);
  const auto o = m.step(T(0), T(0), T(0));
  EXPECT_EQ(o.status, Status::kOverflow);
  auto g = motor_gains<T>();
  g.a = T(1);
  EXPECT_EQ(g.validate(), Status::kInvalidGains);
  MotorDiscrete<T> m2(g, x0);
  EXPECT_EQ(m2.step(T(1), T(1), T(0)).status, Status::kInvalidGains);
  EXPECT_TRUE(same(m2.state()));
  EXPECT_EQ((MotorDiscreteGains<T>::from_motor(MotorParameters<double>{14, 0.4, 0.377, 10.1, 0.4128, 2, -0.01}, 0.001).status),
            Status::kInvalidGains);
}
TEST(MotorDiscrete, BadInputsDouble) { motor_bad_inputs<double>(); }
TEST(MotorDiscrete, BadInputsFloat) { motor_bad_inputs<float>(); }

// ------------------------------------------------------------------------------------------
template <typename T>
void observer_reference_vectors() {
  for_each_reference_vector("flux_load_observer.step", 3, [&](const nlohmann::json& v) {
    const auto& rq = v["request"];
    const LD w = ld(rq["omega"]), ia = ld(rq["i"][0]), ib = ld(rq["i"][1]), wh = ld(rq["omega_hat"]),
             tlh = ld(rq["TL_hat"]), pha = ld(rq["psi_hat"][0]), phb = ld(rq["psi_hat"][1]);
    FluxLoadObserver<T> obs(observer_gains<T>(), FluxLoadEstimate<T>{T(wh), T(tlh), T(pha), T(phb)});
    const auto out = obs.step(T(w), T(ia), T(ib));
    ASSERT_EQ(out.status, Status::kOk);
    const auto b = observer_budget<T>(0.5L, -0.5L, w, ia, ib, wh, tlh, pha, phb, true);
    const auto& e = v["expected"];
    // Tolerance: running-error budget (inputs and gains rounded), x1.01.
    EXPECT_LE(std::fabs(out.next.omega_hat - ld(e["omega_hat"])), 1.01L * b[0].e);
    EXPECT_LE(std::fabs(out.next.TL_hat - ld(e["TL_hat"])), 1.01L * b[1].e);
    EXPECT_LE(std::fabs(out.next.psi_hat_alpha - ld(e["psi_hat"][0])), 1.01L * b[2].e);
    EXPECT_LE(std::fabs(out.next.psi_hat_beta - ld(e["psi_hat"][1])), 1.01L * b[3].e);
  });
}
TEST(FluxLoadObserver, ReferenceVectorsDouble) { observer_reference_vectors<double>(); }
TEST(FluxLoadObserver, ReferenceVectorsFloat) { observer_reference_vectors<float>(); }

/// [P2 (16)-(19)] error dynamics along a trajectory: plant flux psi_{k+1} = G_k (a psi_k + (1-a) M i_k)
/// (same G_k, long double), constant load, plant speed omega_{k+1} = omega_k + c1 i^T J psi_k
/// - (T/J) TL. Per step (exact arithmetic): e_psi+ = a G_k e_psi, so |e_psi+| = a |e_psi|, and
/// [e_w+; e_L+] = [[-l1, -T/J], [-l2, 1]] [e_w; e_L] + [c1 i^T J e_psi; 0]   (eq. 16).
/// Tolerance per step: the observer's budget at its exact T inputs (evaluator) plus 1e-15
/// relative for the long-double plant.
template <typename T>
void observer_error_dynamics(LD l1, LD l2, int steps) {
  const Paper2Exact p = paper2_exact();
  FluxLoadObserver<T> obs(observer_gains<T>(l1, l2));
  const LD l1T = obs.gains().l1, l2T = obs.gains().l2;  // the gains the core runs on
  LD w = 20, pa = 0.3, pb = -0.25;
  const LD TL = 0.7;
  for (int k = 0; k < steps; ++k) {
    const LD ia = T(2 * std::cos(0.01L * k)), ib = T(2 * std::sin(0.013L * k) + 0.5L);
    const T wT = T(w);
    const auto before = obs.estimate();
    const LD e_psi_a = pa - before.psi_hat_alpha, e_psi_b = pb - before.psi_hat_beta;
    const LD e_w = LD(wT) - before.omega_hat, e_L = TL - before.TL_hat;
    const auto out = obs.step(wT, T(ia), T(ib));
    ASSERT_EQ(out.status, Status::kOk);
    const auto b = observer_budget<T>(l1, l2, LD(wT), ia, ib, before.omega_hat, before.TL_hat,
                                      before.psi_hat_alpha, before.psi_hat_beta, false);
    // Plant step with the observer's G_k (angle np T omega_k).
    const LD c = std::cos(p.np * p.T * LD(wT)), s = std::sin(p.np * p.T * LD(wT));
    const LD qa = p.a * pa + (1 - p.a) * p.M * ia, qb = p.a * pb + (1 - p.a) * p.M * ib;
    const LD w_next = LD(wT) + p.c1 * (ib * pa - ia * pb) - p.T / p.J * TL;
    pa = c * qa - s * qb;
    pb = s * qa + c * qb;
    const LD ne_a = pa - out.next.psi_hat_alpha, ne_b = pb - out.next.psi_hat_beta;
    const LD norm_before = std::hypot(e_psi_a, e_psi_b), norm_after = std::hypot(ne_a, ne_b);
    EXPECT_LE(std::fabs(norm_after - p.a * norm_before), std::hypot(b[2].e, b[3].e) + 1e-15L) << "k=" << k;
    // Speed / load errors with the T-valued l1, l2 the core uses (c1, T/J exact: their
    // rounding is inside the budget b).
    const LD ew_next = w_next - out.next.omega_hat, eL_next = TL - out.next.TL_hat;
    const LD ew_pred = -l1T * e_w - p.T / p.J * e_L + p.c1 * (ib * e_psi_a - ia * e_psi_b);
    const LD eL_pred = -l2T * e_w + e_L;
    EXPECT_LE(std::fabs(ew_next - ew_pred), b[0].e + 1e-15L * (1 + std::fabs(w_next))) << "k=" << k;
    EXPECT_LE(std::fabs(eL_next - eL_pred), b[1].e + 1e-15L) << "k=" << k;
    w = w_next;
  }
}
TEST(FluxLoadObserver, ErrorDynamicsPaperGainsDouble) { observer_error_dynamics<double>(0.5L, -0.5L, 300); }
TEST(FluxLoadObserver, ErrorDynamicsPaperGainsFloat) { observer_error_dynamics<float>(0.5L, -0.5L, 300); }
TEST(FluxLoadObserver, ErrorDynamicsDeadbeatGainsDouble) { observer_error_dynamics<double>(1.0L, -10.0L, 50); }

TEST(FluxLoadObserver, DeadbeatGainsKillSpeedAndLoadErrorInTwoSteps) {
  // l1 = 1, l2 = -J/T = -10: the error matrix [[-1, -0.1], [10, 1]] is nilpotent ([P2 (16)-(19)]).
  // With the flux estimate exact and i = 0 the coupling term vanishes, so after two steps
  // e_w = e_L = 0 up to the rounding of w_hat (budget: gamma_4 (|omega| + |l1 d| + ...)).
  FluxLoadObserver<double> obs(observer_gains<double>(1.0L, -10.0L), FluxLoadEstimate<double>{5.0, -0.3, 0.4, 0.1});
  const Paper2Exact p = paper2_exact();
  const LD TL = 0.8;
  LD w = 10;
  for (int k = 0; k < 2; ++k) {
    obs.step(double(w), 0.0, 0.0);
    w = LD(double(w)) - p.T / p.J * TL;  // i = 0: no electrical torque
  }
  // Magnitudes: step 1 d = 5, w_hat1 = 15.03, TL_hat1 = -50.3; step 2 d = -5.11. Budget:
  // w_hat2 <= gamma_4 (20 (step-2 terms) + 30 (w_hat1 error via d)) <= 40 gamma_8;
  // TL_hat2 <= gamma_2 * 101 + |l2| * gamma_4 * 30 <= 350 gamma_4 <= 400 gamma_8.
  EXPECT_LE(std::fabs(LD(obs.estimate().omega_hat) - w), gamma_n<double>(8) * 40);
  EXPECT_LE(std::fabs(LD(obs.estimate().TL_hat) - TL), gamma_n<double>(8) * 400);
}

template <typename T>
void observer_bad_inputs() {
  const FluxLoadEstimate<T> e0{T(1), T(0.5), T(0.2), T(0.1)};
  FluxLoadObserver<T> obs(observer_gains<T>(), e0);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  auto unchanged = [&] {
    const auto& e = obs.estimate();
    return e.omega_hat == e0.omega_hat && e.TL_hat == e0.TL_hat && e.psi_hat_alpha == e0.psi_hat_alpha &&
           e.psi_hat_beta == e0.psi_hat_beta;
  };
  EXPECT_EQ(obs.step(nan, T(0), T(0)).status, Status::kNonFiniteInput);
  EXPECT_EQ(obs.step(T(0), inf, T(0)).status, Status::kNonFiniteInput);
  EXPECT_EQ(obs.step(T(0), T(0), -inf).status, Status::kNonFiniteInput);
  EXPECT_TRUE(unchanged());
  // omega = 0.7 max: w_hat+ = omega + l1 (omega - w_hat) = 1.05 max overflows.
  EXPECT_EQ(obs.step(std::numeric_limits<T>::max() * T(0.7), T(0), T(0)).status, Status::kOverflow);
  EXPECT_TRUE(unchanged());
  auto g = observer_gains<T>();
  g.l2 = nan;
  EXPECT_EQ(g.validate(), Status::kInvalidGains);
  FluxLoadObserver<T> bad(g, e0);
  EXPECT_EQ(bad.step(T(1), T(1), T(1)).status, Status::kInvalidGains);
  obs.step(T(3), T(1), T(1));
  obs.reset();
  EXPECT_TRUE(unchanged());
  // Default initial estimate is the paper's ([P2 scenario]).
  FluxLoadObserver<T> paper(observer_gains<T>());
  EXPECT_EQ(paper.estimate().psi_hat_alpha, T(0.001));
  EXPECT_EQ(paper.estimate().omega_hat, T(0));
}
TEST(FluxLoadObserver, BadInputsDouble) { observer_bad_inputs<double>(); }
TEST(FluxLoadObserver, BadInputsFloat) { observer_bad_inputs<float>(); }

}  // namespace
}  // namespace imsmc::production::test
