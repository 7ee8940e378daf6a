// Tests of the production block-control core ([P2 steps]): builder constants against
// the [P2 (1)] table, reference vectors with tolerances from the running-error budget, the
// closed-form deadbeat/K1 identities, ||u|| <= u0, the Im_hat error (1-g)^k, a closed loop on
// the production discrete motor (SIL), and every bad-input path.
#include "imsmc/production/block_control.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cerrno>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <utility>

#include "imsmc/production/flux_load_observer.hpp"
#include "imsmc/production/motor_discrete.hpp"
#include "paper2_budget.hpp"
#include "support/generators.hpp"

namespace imsmc::production::test {
namespace {

template <typename T>
BlockControlGains<T> paper_gains(BlockControlMode mode) {
  auto r = BlockControlGains<T>::from_motor(paper2_motor(), 0.001L, 0.9L, 0.9L, 330.0L, 1.9L, mode);
  EXPECT_EQ(r.status, Status::kOk);
  return r.gains;
}

TEST(BlockControl, BuilderMatchesItem5And6Constants) {
  // [P2 (1)] and [P2 (5)-(8)] print these to 6-8 significant digits; tolerance half a unit of the
  // last printed digit.
  const auto g = paper_gains<double>(BlockControlMode::kFullState);
  EXPECT_NEAR(g.a, 0.97582984, 0.5e-8);
  EXPECT_NEAR(g.c1, 0.270658, 0.5e-6);
  EXPECT_NEAR(1.0 / g.inv_c2, 0.0177838, 0.5e-7);
  EXPECT_NEAR(1.0 / g.sigma_over_T, 0.017955, 0.5e-6);  // T/sigma
  EXPECT_NEAR(g.phi_ii, 1.0 - 0.001 * 402.6218, 0.5e-7);
  EXPECT_NEAR(g.phi_ipsi, 0.001 * 24.467054 * 16.397721, 1e-7);
  EXPECT_EQ(g.np, 2.0);
  EXPECT_EQ(g.u0_sq, 330.0 * 330.0);
}

template <typename T>
void block_control_reference_vectors() {
  for_each_reference_vector("block_control.step", 4, [&](const nlohmann::json& v) {
    const auto& rq = v["request"];
    const bool observer = rq["spec"]["mode"] == "observer";
    BlockControl<T> core(paper_gains<T>(observer ? BlockControlMode::kObserver : BlockControlMode::kFullState));
    const auto& x = rq["x"];
    const LD w = ld(x["omega"]), ia = ld(x["i_alpha"]), ib = ld(x["i_beta"]), pa = ld(x["psi_alpha"]),
             pb = ld(x["psi_beta"]), TL = ld(rq["TL"]), imh = ld(rq["Im_hat"]);
    const std::array<LD, 3> wr{ld(rq["refs"]["omega_r"][0]), ld(rq["refs"]["omega_r"][1]), ld(rq["refs"]["omega_r"][2])};
    const std::array<LD, 3> pr{ld(rq["refs"]["psi_r"][0]), ld(rq["refs"]["psi_r"][1]), ld(rq["refs"]["psi_r"][2])};
    core.set_im_hat(static_cast<T>(imh));
    const BlockControlInput<T> in{static_cast<T>(w), static_cast<T>(ia), static_cast<T>(ib), static_cast<T>(pa),
                                  static_cast<T>(pb), static_cast<T>(TL),
                                  {static_cast<T>(wr[0]), static_cast<T>(wr[1]), static_cast<T>(wr[2])},
                                  {static_cast<T>(pr[0]), static_cast<T>(pr[1]), static_cast<T>(pr[2])}};
    const auto out = core.step(in);
    const auto b = block_control_budget<T>(observer, 0.9L, 0.9L, 330.0L, 1.9L, w, ia, ib, pa, pb, TL, wr, pr, imh, true);
    const auto& e = v["expected"];
    const bool saturated = e["saturated"].get<bool>();
    EXPECT_EQ(out.status, saturated ? Status::kSaturated : Status::kOk);
    EXPECT_EQ(out.saturated, saturated);
    EXPECT_EQ(b.saturated, saturated);
    // Tolerance: the running-error budget (first order + product second-order terms) of the
    // exact operation sequence, times 1.01 for the neglected higher-order terms of sums.
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(std::fabs(out.u[j] - ld(e["u"][j])), 1.01L * b.u[j].e) << "u[" << j << "] " << out.u[j];
      EXPECT_LE(std::fabs(out.u_eq[j] - ld(e["u_eq"][j])), 1.01L * b.ueq[j].e) << "u_eq[" << j << "]";
      EXPECT_LE(std::fabs(out.S[j] - ld(e["S"][j])), 1.01L * b.S[j].e) << "S[" << j << "]";
      // The evaluator's own long-double values must agree with the 60-digit ones (sanity of
      // the transcription): relative 1e-15 covers 2^-64 times the chain's amplification.
      EXPECT_LE(std::fabs(b.ueq[j].v - ld(e["u_eq"][j])), 1e-15L * (1 + std::fabs(b.ueq[j].v)));
    }
    EXPECT_LE(std::fabs(out.Im_hat_next - ld(e["Im_hat_next"])), 1.01L * b.imh_next.e);
    EXPECT_EQ(core.im_hat(), out.Im_hat_next);
  });
}
TEST(BlockControl, ReferenceVectorsDouble) { block_control_reference_vectors<double>(); }
TEST(BlockControl, ReferenceVectorsFloat) { block_control_reference_vectors<float>(); }

/// Closed form ([P2 steps]) on the matching plant: the plant is the [P2 (4)] model evaluated in long
/// double with exact constants. One controller step from x_k gives
///   i_{k+1} = phi_k + (T/sigma) u_k = x2d_{k+1}                       (deadbeat current)
///   z1_{k+2} = K1 z1_{k+1} + [0, (1-a)^2 M^2 (|i_{k+1}|^2 - Im_hat_{k+1}^2)]
/// i.e. z1_{k+1} = K1 z1_k whenever the next current is exact (the only model gap is the
/// Im_hat substitute for |i_{k+1}|^2).
template <typename T>
void k1_identity_property() {
  const Paper2Exact p = paper2_exact();
  BlockControl<T> core(paper_gains<T>(BlockControlMode::kFullState));
  const T w = T(*imsmc::test::gen_real(-60, 60)), ia = T(*imsmc::test::gen_real(-2, 2)),
          ib = T(*imsmc::test::gen_real(-2, 2)), pa = T(*imsmc::test::gen_real(-0.6, 0.6)),
          pb = T(*imsmc::test::gen_real(-0.6, 0.6)), TL = T(*imsmc::test::gen_real(-1.1, 1.1)),
          imh = T(*imsmc::test::gen_real(0, 6));
  RC_PRE(pa * pa + pb * pb > T(0.01));
  // References near the state (a tracking situation), so u stays unsaturated mostly.
  const T dw = T(*imsmc::test::gen_real(-1, 1)), dp = T(*imsmc::test::gen_real(-0.02, 0.02));
  const T psi = pa * pa + pb * pb;
  const BlockControlInput<T> in{w, ia, ib, pa, pb, TL, {w, w + dw, w + 2 * dw}, {psi, psi + dp, psi + 2 * dp}};
  core.set_im_hat(imh);
  const auto out = core.step(in);
  RC_PRE(!is_fault(out.status));
  RC_CLASSIFY(out.saturated, "saturated");
  if (out.saturated) return;  // the identity is about the unsaturated (deadbeat) law
  // Long-double plant step with u = out.u ([P2 (4)]).
  const LD tau = LD(ib) * pa - LD(ia) * pb;
  const LD w1 = w + p.c1 * tau - p.T / p.J * TL;
  const LD dth = p.T * w + p.c_theta * tau - TL * p.T * p.T / (2 * p.J);
  const LD qa = p.a * pa + (1 - p.a) * p.M * ia, qb = p.a * pb + (1 - p.a) * p.M * ib;
  const LD c = std::cos(p.np * dth), s = std::sin(p.np * dth);
  const LD p1a = c * qa - s * qb, p1b = s * qa + c * qb;
  const LD i1a = ia + p.T * (p.alpha * p.beta * pa + p.np * p.beta * w * pb - p.gamma * ia) + p.T / p.sigma * LD(out.u[0]);
  const LD i1b = ib + p.T * (p.alpha * p.beta * pb - p.np * p.beta * w * pa - p.gamma * ib) + p.T / p.sigma * LD(out.u[1]);
  const LD tau1 = i1b * p1a - i1a * p1b;
  const LD w2 = w1 + p.c1 * tau1 - p.T / p.J * TL;
  const LD psi1 = p1a * p1a + p1b * p1b;
  const LD psi2 = p.a * p.a * psi1 + 2 * p.a * (1 - p.a) * p.M * (p1a * i1a + p1b * i1b) +
                  (1 - p.a) * (1 - p.a) * p.M * p.M * (i1a * i1a + i1b * i1b);
  const LD z1n0 = w1 - in.omega_r[1], z1n1 = psi1 - in.psi_r[1];
  const LD z2n0 = w2 - in.omega_r[2], z2n1 = psi2 - in.psi_r[2];
  const LD imh1 = out.Im_hat_next;
  const LD gap = (1 - p.a) * (1 - p.a) * p.M * p.M * (i1a * i1a + i1b * i1b - imh1 * imh1);
  // Tolerance: the u error E(u) (budget evaluator, inputs exact) moves i_{k+1} by (T/sigma)E(u)
  // and z1_{k+2} by B_1(k+1) (T/sigma) E(u) = diag(c1, c2) W(Psi_{k+1}) (T/sigma) E(u), plus
  // the gap term's sensitivity to i_{k+1}; 1e-12 relative covers the long-double plant.
  const auto b = block_control_budget<T>(false, 0.9L, 0.9L, 330.0L, 1.9L, w, ia, ib, pa, pb, TL,
                                         {LD(in.omega_r[0]), LD(in.omega_r[1]), LD(in.omega_r[2])},
                                         {LD(in.psi_r[0]), LD(in.psi_r[1]), LD(in.psi_r[2])}, imh, false);
  const LD di_a = p.T / p.sigma * b.u[0].e, di_b = p.T / p.sigma * b.u[1].e;
  const LD tol0 = p.c1 * (std::fabs(p1b) * di_a + std::fabs(p1a) * di_b) + 1e-12L * (1 + std::fabs(w2));
  const LD tol1 = p.c2 * (std::fabs(p1a) * di_a + std::fabs(p1b) * di_b) +
                  2 * (1 - p.a) * (1 - p.a) * p.M * p.M * (std::fabs(i1a) * di_a + std::fabs(i1b) * di_b) +
                  1e-12L * (1 + psi2);
  RC_ASSERT(std::fabs(z2n0 - 0.9L * z1n0) <= tol0);
  RC_ASSERT(std::fabs(z2n1 - (0.9L * z1n1 + gap)) <= tol1);
}
RC_GTEST_PROP(BlockControlProp, NextErrorIsK1TimesErrorDouble, ()) { k1_identity_property<double>(); }
RC_GTEST_PROP(BlockControlProp, NextErrorIsK1TimesErrorFloat, ()) { k1_identity_property<float>(); }

/// Either mode of the block control, chosen by RapidCheck.
BlockControlMode gen_mode() {
  return *rc::gen::arbitrary<bool>() ? BlockControlMode::kObserver : BlockControlMode::kFullState;
}

/// ||u||_2 <= u0 (1 + gamma_4) always ([P2 (12)] saturation; budget in block_control.hpp step 16),
/// and a saturated u is parallel to u_eq.
template <typename T>
void saturation_property() {
  BlockControl<T> core(paper_gains<T>(gen_mode()));
  const double imax = *rc::gen::element(0.5, 30.0);  // small demands stay unsaturated
  const T w = T(*imsmc::test::gen_real(-200, 200)), ia = T(*imsmc::test::gen_real(-imax, imax)),
          ib = T(*imsmc::test::gen_real(-imax, imax)), pa = T(*imsmc::test::gen_real(-1, 1)),
          pb = T(*imsmc::test::gen_real(-1, 1)), TL = T(*imsmc::test::gen_real(-5, 5));
  const T wr = T(w + *imsmc::test::gen_real(-imax, imax)), pr = T(*imsmc::test::gen_real(0, 1));
  const auto out = core.step({w, ia, ib, pa, pb, TL, {wr, wr, wr}, {pr, pr, pr}});
  RC_PRE(!is_fault(out.status));
  RC_CLASSIFY(out.saturated, "saturated");
  const LD norm = std::sqrt(LD(out.u[0]) * out.u[0] + LD(out.u[1]) * out.u[1]);
  RC_ASSERT(norm <= 330.0L * (1 + gamma_n<T>(4)));
  if (out.saturated) {
    // Parallel: cross product zero up to the two scalings' rounding (u relative each).
    const LD cross = LD(out.u[0]) * out.u_eq[1] - LD(out.u[1]) * out.u_eq[0];
    const LD scale = std::fabs(LD(out.u[0]) * out.u_eq[1]) + std::fabs(LD(out.u[1]) * out.u_eq[0]);
    RC_ASSERT(std::fabs(cross) <= 2 * unit_roundoff<T>() * scale);
  } else {
    RC_ASSERT(out.u[0] == out.u_eq[0] && out.u[1] == out.u_eq[1]);
  }
}
RC_GTEST_PROP(BlockControlProp, VoltageWithinU0Double, ()) { saturation_property<double>(); }
RC_GTEST_PROP(BlockControlProp, VoltageWithinU0Float, ()) { saturation_property<float>(); }

/// The deferred finiteness test (block_control.hpp): any sample with a non-finite input, in any
/// field and whatever the other inputs (tiny flux, huge demands, Im_hat), is reported as
/// kNonFiniteInput with the safe output, and Im_hat does not move.
template <typename T>
void non_finite_input_property() {
  BlockControl<T> core(paper_gains<T>(gen_mode()));
  const T im_hat = T(*imsmc::test::gen_real(0, 50));
  core.set_im_hat(im_hat);
  const double flux = *rc::gen::element(1e-7, 1e-3, 1.0);  // includes |Psi|^2 below psi2_min
  const double big = *rc::gen::element(10.0, 1e30);
  BlockControlInput<T> in{T(*imsmc::test::gen_real(-200, 200)), T(*imsmc::test::gen_real(-big, big)),
                          T(*imsmc::test::gen_real(-big, big)), T(*imsmc::test::gen_real(-flux, flux)),
                          T(*imsmc::test::gen_real(-flux, flux)), T(*imsmc::test::gen_real(-5, 5)),
                          {T(*imsmc::test::gen_real(-big, big)), T(*imsmc::test::gen_real(-big, big)),
                           T(*imsmc::test::gen_real(-big, big))},
                          {T(*imsmc::test::gen_real(0, 1)), T(*imsmc::test::gen_real(0, 1)),
                           T(*imsmc::test::gen_real(0, 1))}};
  T* slots[12] = {&in.omega, &in.i_alpha, &in.i_beta, &in.psi_alpha, &in.psi_beta, &in.TL,
                  &in.omega_r[0], &in.omega_r[1], &in.omega_r[2], &in.psi_r[0], &in.psi_r[1], &in.psi_r[2]};
  const int field = *rc::gen::inRange(0, 12);
  *slots[field] = *rc::gen::element(std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                                    -std::numeric_limits<T>::infinity());
  const auto out = core.step(in);
  RC_ASSERT(out.status == Status::kNonFiniteInput);
  RC_ASSERT(out.u[0] == T(0) && out.u[1] == T(0) && out.u_eq[0] == T(0) && out.S[0] == T(0));
  RC_ASSERT(out.Im_hat_next == im_hat && core.im_hat() == im_hat);
}
RC_GTEST_PROP(BlockControlProp, NonFiniteInputIsNamedDouble, ()) { non_finite_input_property<double>(); }
RC_GTEST_PROP(BlockControlProp, NonFiniteInputIsNamedFloat, ()) { non_finite_input_property<float>(); }

/// Im_hat error e_k = |i| - Im_hat_k obeys e_{k+1} = (1-g) e_k ([P2 Im observer]). With g = 1/2 or 3/2,
/// |i| = 5 (i = (3, 4), sqrt(25) exact) and Im_hat_0 = 0, every value is a short dyadic
/// fraction, so the floating-point sequence is exact: e_k = 5 (1-g)^k bit for bit.
template <typename T>
void im_observer_exact(T g_obs) {
  auto gains = paper_gains<T>(BlockControlMode::kFullState);
  gains.g = g_obs;
  BlockControl<T> core(gains);
  const T psi = T(0.5);
  T expected_e = T(5);
  // Im_hat_k = 5 (1 - (1-g)^k) needs k + 3 significant bits: exact while k + 3 <= digits.
  for (int k = 0; k + 3 <= std::numeric_limits<T>::digits - 1; ++k) {
    const auto out = core.step({T(10), T(3), T(4), psi, T(0), T(0), {T(10), T(10), T(10)}, {T(0.25), T(0.25), T(0.25)}});
    ASSERT_FALSE(is_fault(out.status));
    expected_e *= (T(1) - g_obs);
    EXPECT_EQ(T(5) - out.Im_hat_next, expected_e) << "k=" << k;
  }
}
TEST(BlockControl, ImHatErrorIsGeometricExactDouble) {
  im_observer_exact<double>(0.5);
  im_observer_exact<double>(1.5);
}
TEST(BlockControl, ImHatErrorIsGeometricExactFloat) {
  im_observer_exact<float>(0.5f);
  im_observer_exact<float>(1.5f);
}
TEST(BlockControl, ImHatErrorFollowsMinus09PowerK) {
  // Paper g = 1.9: e_k = (1 - g^)^k e_0 with g^ the stored gain; each step adds at most
  // gamma_3 (|Im_hat| + g (|i| + |Im_hat|)) <= gamma_3 (10 + 1.9 * 15) (|Im_hat| <= 10 here),
  // and |1-g| < 1 damps the accumulated sum to at most that / (1 - 0.9).
  BlockControl<double> core(paper_gains<double>(BlockControlMode::kFullState));
  const LD g = core.gains().g;
  LD e = 5;
  const LD tol = gamma_n<double>(3) * (10 + 1.9L * 15) / (1 - 0.9L);
  for (int k = 0; k < 60; ++k) {
    const auto out = core.step({10.0, 3.0, 4.0, 0.5, 0.0, 0.0, {10, 10, 10}, {0.25, 0.25, 0.25}});
    e *= 1 - g;
    EXPECT_LE(std::fabs((5 - LD(out.Im_hat_next)) - e), tol) << "k=" << k;
  }
}

/// Software-in-the-loop: the production discrete motor as plant, paper-2 scenario ([P2 scenario]):
/// omega_r = 70 sin 3t, psi_r = 0.2 (1 - e^{-t/0.01}), load square wave period 2 s from -1.1 Nm,
/// Psi(0) = (0.001, 0.001). Bounds on t in [2, 4] s:
///  * full state: the plant is the controller's own model, so the speed error obeys
///    e_{k+1} = k1 e_k + (T/J)(TL_{k+1} - TL_k): the only speed disturbance is the load jump
///    the one-step-ahead prediction cannot know, (T/J) * 2.2 Nm = 0.22 rad/s, decaying by
///    k1 = 0.9 per sample; bound 0.22 plus 1 % for the flux-channel coupling (Im_hat stands in
///    for |i_{k+1}|). Flux: the check of [P2 steps] reports max |e_psi2| ~ 0.006-0.007 Wb^2 on the mismatched
///    continuous plant; the matching plant must do at least as well.
///  * observer: the check of [P2 steps] reports max |e_w| ~ 1.5 rad/s (two digits: < 1.55) and
///    |e_psi2| <= 0.013.
template <typename T>
void closed_loop(BlockControlMode mode, double max_ew, double max_epsi) {
  BlockControl<T> ctl(paper_gains<T>(mode));
  auto mg = MotorDiscreteGains<T>::from_motor(paper2_motor(), 0.001L);
  ASSERT_EQ(mg.status, Status::kOk);
  MotorDiscrete<T> plant(mg.gains, MotorState<T>{T(0), T(0.001), T(0.001), T(0), T(0), T(0)});
  auto og = FluxLoadObserverGains<T>::from_motor(paper2_motor(), 0.001L, 0.5L, -0.5L);
  ASSERT_EQ(og.status, Status::kOk);
  FluxLoadObserver<T> obs(og.gains);
  auto wr = [](double t) { return T(70 * std::sin(3 * t)); };
  auto pr = [](double t) { return T(0.2 * (1 - std::exp(-t / 0.01))); };
  auto load = [](double t) { return T(std::fmod(t, 2.0) < 1.0 ? -1.1 : 1.1); };
  double worst_w = 0, worst_psi = 0;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * 0.001;
    const MotorState<T> x = plant.state();
    const bool full = mode == BlockControlMode::kFullState;
    const auto est = obs.estimate();
    const BlockControlInput<T> in{x.omega, x.i_alpha, x.i_beta,
                                  full ? x.psi_alpha : est.psi_hat_alpha, full ? x.psi_beta : est.psi_hat_beta,
                                  full ? load(t) : est.TL_hat,
                                  {wr(t), wr(t + 0.001), wr(t + 0.002)}, {pr(t), pr(t + 0.001), pr(t + 0.002)}};
    const auto out = ctl.step(in);
    ASSERT_FALSE(is_fault(out.status)) << "k=" << k << " " << to_string(out.status);
    obs.step(x.omega, x.i_alpha, x.i_beta);
    ASSERT_EQ(plant.step(out.u[0], out.u[1], load(t)).status, Status::kOk);
    if (t >= 2.0) {
      const MotorState<T> y = plant.state();
      worst_w = std::fmax(worst_w, std::fabs(double(y.omega) - double(wr(t + 0.001))));
      worst_psi = std::fmax(worst_psi, std::fabs(double(y.psi_alpha) * y.psi_alpha + double(y.psi_beta) * y.psi_beta -
                                                 double(pr(t + 0.001))));
    }
  }
  EXPECT_LE(worst_w, max_ew);
  EXPECT_LE(worst_psi, max_epsi);
}
TEST(BlockControl, ClosedLoopFullStateDouble) { closed_loop<double>(BlockControlMode::kFullState, 0.22 * 1.01, 0.007); }
TEST(BlockControl, ClosedLoopFullStateFloat) { closed_loop<float>(BlockControlMode::kFullState, 0.22 * 1.01, 0.007); }
TEST(BlockControl, ClosedLoopObserverDouble) { closed_loop<double>(BlockControlMode::kObserver, 1.55, 0.013); }
TEST(BlockControl, ClosedLoopObserverFloat) { closed_loop<float>(BlockControlMode::kObserver, 1.55, 0.013); }

template <typename T>
void block_control_bad_inputs() {
  BlockControl<T> core(paper_gains<T>(BlockControlMode::kFullState));
  core.set_im_hat(T(2));
  const BlockControlInput<T> good{T(10), T(1), T(-1), T(0.4), T(0.2), T(0.3), {T(10), T(10), T(10)}, {T(0.2), T(0.2), T(0.2)}};
  ASSERT_FALSE(is_fault(core.step(good).status));
  core.set_im_hat(T(2));
  auto expect_fault = [&](const BlockControlInput<T>& in, Status st) {
    const auto o = core.step(in);
    EXPECT_EQ(o.status, st);
    EXPECT_EQ(o.u[0], T(0));
    EXPECT_EQ(o.u[1], T(0));
    EXPECT_EQ(o.u_eq[0], T(0));
    EXPECT_EQ(o.S[1], T(0));
    EXPECT_FALSE(o.saturated);
    EXPECT_EQ(o.Im_hat_next, T(2));
    EXPECT_EQ(core.im_hat(), T(2)) << "state must not move on a fault";
  };
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  // Every one of the 12 scalar inputs, NaN and +-Inf. They are detected at the fault exits,
  // after the arithmetic: the status must still name the input, and errno stays untouched.
  for (int field = 0; field < 12; ++field) {
    for (const T bad : {nan, inf, -inf}) {
      BlockControlInput<T> in = good;
      T* slots[12] = {&in.omega, &in.i_alpha, &in.i_beta, &in.psi_alpha, &in.psi_beta, &in.TL,
                      &in.omega_r[0], &in.omega_r[1], &in.omega_r[2], &in.psi_r[0], &in.psi_r[1], &in.psi_r[2]};
      *slots[field] = bad;
      errno = 0;
      expect_fault(in, Status::kNonFiniteInput);
      EXPECT_EQ(errno, 0) << "field " << field;
    }
  }
  // A non-finite input is named even when it comes with another fault (here |Psi_k| = 0).
  {
    BlockControlInput<T> in = good;
    in.psi_alpha = T(0);
    in.psi_beta = T(0);
    in.psi_r[2] = nan;
    expect_fault(in, Status::kNonFiniteInput);
  }
  // |Psi_k|^2 below psi2_min = 1e-10: Psi = (5e-6, 5e-6) -> 5e-11.
  BlockControlInput<T> in = good;
  in.psi_alpha = T(5e-6);
  in.psi_beta = T(5e-6);
  expect_fault(in, Status::kFluxTooSmall);
  in.psi_alpha = T(0);
  in.psi_beta = T(0);
  expect_fault(in, Status::kFluxTooSmall);
  // Predicted |Psi_{k+1}|^2 = |a Psi + (1-a) M i|^2 tiny: choose i = -a Psi / ((1-a) M).
  in = good;
  const auto& g = core.gains();
  in.i_alpha = -g.a * in.psi_alpha / g.m_i;
  in.i_beta = -g.a * in.psi_beta / g.m_i;
  expect_fault(in, Status::kFluxTooSmall);
  // Finite but overflowing: omega_r ~ max/2 -> v0 ~ 0.45 max, v0 / c1 (1/c1 = 3.7) overflows.
  in = good;
  in.omega_r = {std::numeric_limits<T>::max() / 2, T(0), T(0)};
  expect_fault(in, Status::kOverflow);
  in = good;
  in.omega = std::numeric_limits<T>::max() / 2;
  expect_fault(in, Status::kOverflow);
}
TEST(BlockControl, BadInputsDouble) { block_control_bad_inputs<double>(); }
TEST(BlockControl, BadInputsFloat) { block_control_bad_inputs<float>(); }

TEST(BlockControl, HugeDemandStillSaturatesCorrectly) {
  // |u_eq| beyond sqrt(FLT_MAX) in float: n2 = +Inf, the hypot fallback keeps ||u|| = u0.
  BlockControl<float> core(paper_gains<float>(BlockControlMode::kFullState));
  const auto o = core.step({0.0f, 0.0f, 0.0f, 1e-4f, 0.0f, 0.0f, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 3e12f}});
  ASSERT_EQ(o.status, Status::kSaturated);
  EXPECT_GT(std::fabs(o.u_eq[0]) + std::fabs(o.u_eq[1]), 1.9e19f);
  const double n = std::hypot(double(o.u[0]), double(o.u[1]));
  EXPECT_LE(n, 330.0 * (1 + 4 * 6e-8));
  EXPECT_GE(n, 330.0 * (1 - 4 * 6e-8));
}

TEST(BlockControl, InvalidGains) {
  const auto base = paper_gains<double>(BlockControlMode::kObserver);
  auto check = [](BlockControlGains<double> g, Status st) {
    EXPECT_EQ(g.validate(), st);
    BlockControl<double> core(g);
    const auto o = core.step({1, 1, 1, 0.5, 0.5, 0, {1, 1, 1}, {0.2, 0.2, 0.2}});
    EXPECT_EQ(o.status, st);
    EXPECT_EQ(o.u[0], 0.0);
  };
  using G = BlockControlGains<double>;
  // Each case spoils one field of the base gains.
  const std::pair<void (*)(G&), Status> cases[] = {
      {[](G& g) { g.k1 = 1.0; }, Status::kInvalidGains},
      {[](G& g) { g.g = 2.0; }, Status::kInvalidGains},
      {[](G& g) { g.u0 = 0.0; }, Status::kInvalidGains},
      {[](G& g) { g.psi2_min = 0.0; }, Status::kInvalidGains},
      {[](G& g) { g.inv_c1 = 0.0; }, Status::kSingularGain},
      {[](G& g) { g.c_theta = std::numeric_limits<double>::quiet_NaN(); }, Status::kInvalidGains},
  };
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    auto g = base;
    cases[i].first(g);
    check(g, cases[i].second);
  }
  // Builder: Ls Lr <= M^2 (sigma <= 0) is not a motor.
  MotorParameters<double> m{14, 0.4, 0.5, 10.1, 0.4128, 2, 0.01};
  EXPECT_EQ((BlockControlGains<double>::from_motor(m, 0.001, 0.9, 0.9, 330.0, 1.9, BlockControlMode::kFullState).status),
            Status::kInvalidGains);
}

}  // namespace
}  // namespace imsmc::production::test
