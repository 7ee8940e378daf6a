// Properties of paper 2's block control and observers ([P2 steps], [P2 (15)], [P2 (16)-(19)]):
//  - block control: with the exact |i_{k+1}| and no saturation, z1_{k+2} = K1 z1_{k+1} on the
//    discrete model of [P2 (4)] (the deadbeat u_eq puts i_{k+1} on x2d_{k+1}, so z2_{k+1} = 0);
//    ||u|| <= u0 always; u = u_eq whenever ||u_eq|| <= u0;
//  - observers: |e_psi_{k+1}| = a |e_psi_k|; the current-magnitude error follows (1 - g)^k; with
//    zero flux error (e_omega, e_L) follows the matrix of (18) and its characteristic
//    polynomial (19); the Jury region of [P2 (16)-(19)] agrees with a direct eigenvalue test.
// Exact identities are checked at Mp50 (unit roundoff 2^-167 ~ 5e-51); each tolerance below is a
// generous multiple of that rounding, scaled by the magnitudes that enter the cancellation.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/observers.hpp"
#include "paper2_laws_test_support.hpp"

namespace imsmc::test::laws {
namespace {

using reference::AlphaBetaVec;
using reference::Mp50;

// ---------------------------------------------------------------------------------------------
// Block control: deadbeat on the [P2 (4)] model.
RC_GTEST_PROP(BlockControlProperties, ExactImGivesZ1ContractionByK1, ()) {
  auto spec = table2_spec<Mp50>();
  spec.k1 = Mp50(*uniform(0.05, 0.95));
  spec.k2 = Mp50(*uniform(0.05, 0.95));
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  auto drawn = draw_input<Mp50>(1.0, 0.02);
  const Plant2<Mp50> x{drawn.in.omega, drawn.in.psi, drawn.in.i};
  // "Exact |i_{k+1}|": choose Im_hat so that Im_hat_next = |i_{k+1}| of the model, by fixed-point
  // iteration (i_{k+1} depends on Im_hat_next only through (1-a)^2 M^2 Im^2 ~ 8e-5 Im^2, so the
  // map contracts strongly; 60 sweeps reach the working precision).
  using std::abs;
  Mp50 m = drawn.in.i.norm();
  reference::BlockControlStep<Mp50> step;
  Plant2<Mp50> x1;
  bool converged = false;
  for (int it = 0; it < 60 && !converged; ++it) {
    drawn.in.Im_hat = (m - spec.g * drawn.in.i.norm()) / (Mp50(1) - spec.g);
    step = reference::block_control_step(spec, c, drawn.in, drawn.refs);
    x1 = item5_step(spec, c, x, step.u, drawn.in.TL);
    const Mp50 m_new = x1.i.norm();
    converged = abs(m_new - m) <= Mp50("1e-48") * (Mp50(1) + m);
    m = m_new;
  }
  RC_PRE(converged);
  RC_PRE(!step.saturated);
  const auto& refs = drawn.refs;
  // Deadbeat: i_{k+1} = x2d_{k+1} (u_eq = (sigma/T)(x2d_{k+1} - phi_k), i_{k+1} = phi_k + (T/sigma) u).
  const Mp50 i_scale = Mp50(1) + step.x2d_next.norm() + step.phi.norm();
  RC_ASSERT((x1.i - step.x2d_next).norm() <= kRound * i_scale);
  // The law's one-step prediction is the model's next state (full-state mode).
  RC_ASSERT(abs(x1.omega - step.omega_next) <= kRound * (Mp50(1) + abs(x.omega)));
  RC_ASSERT((x1.psi - step.psi_next).norm() <= kRound);
  const AlphaBetaVec<Mp50> z1_k1(x1.omega - refs.omega_r[1], x1.psi.squaredNorm() - refs.psi_r[1]);
  // One more model step from x_{k+1} (the input at k+1 does not enter omega_{k+2}, Psi_{k+2}).
  const Plant2<Mp50> x2 = item5_step(spec, c, x1, AlphaBetaVec<Mp50>(AlphaBetaVec<Mp50>::Zero()), drawn.in.TL);
  const AlphaBetaVec<Mp50> z1_k2(x2.omega - refs.omega_r[2], x2.psi.squaredNorm() - refs.psi_r[2]);
  const AlphaBetaVec<Mp50> expected(spec.k1 * z1_k1(0), spec.k2 * z1_k1(1));
  // omega_{k+2} - w^r_{k+2} cancels terms of size |omega| + c1 |Psi||i| (~150 rad/s); the flux
  // row cancels terms of size |Psi|^2 + M^2 |i|^2 (< 10 Wb^2); both carry i_{k+1}'s error above.
  const Mp50 w_scale = Mp50(1) + abs(x.omega) + c.c1 * x1.psi.norm() * i_scale;
  const Mp50 p_scale = Mp50(1) + (c.c2 + spec.motor.M * spec.motor.M) * i_scale * i_scale;
  RC_ASSERT(abs(z1_k2(0) - expected(0)) <= kRound * w_scale);
  RC_ASSERT(abs(z1_k2(1) - expected(1)) <= kRound * p_scale);
}

// The same closed-loop identity fails when Im_hat_next is not |i_{k+1}| (here: Im_hat = 0 so that
// Im_hat_next = g |i_k|), which shows the property above can tell a wrong f1-bar from a right one.
TEST(BlockControlProperties, WrongImBreaksTheDeadbeat) {
  const auto spec = table2_spec<Mp50>();
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  reference::BlockControlInput<Mp50> in{Mp50("25.616"), AlphaBetaVec<Mp50>(Mp50("-0.3869"), Mp50("-0.4439")),
                                        AlphaBetaVec<Mp50>(Mp50("-0.753"), Mp50("0.6373")), Mp50("0.436"), Mp50(0)};
  const reference::BlockControlRefs<Mp50> refs{{Mp50("25.616"), Mp50("25.716"), Mp50("25.816")},
                                               {Mp50("0.346739"), Mp50("0.347432"), Mp50("0.348126")}};
  const auto step = reference::block_control_step(spec, c, in, refs);
  ASSERT_FALSE(step.saturated);
  const Plant2<Mp50> x1 = item5_step(spec, c, {in.omega, in.psi, in.i}, step.u, in.TL);
  const Plant2<Mp50> x2 = item5_step(spec, c, x1, AlphaBetaVec<Mp50>(AlphaBetaVec<Mp50>::Zero()), in.TL);
  const Mp50 e = x2.psi.squaredNorm() - refs.psi_r[2] - spec.k2 * (x1.psi.squaredNorm() - refs.psi_r[1]);
  using std::abs;
  EXPECT_GT(abs(e), Mp50("1e-8"));  // (1-a)^2 M^2 (|i_{k+1}|^2 - Im_hat_next^2) is not small
}

// ||u|| <= u0 always; u == u_eq (bit for bit) whenever ||u_eq|| <= u0; otherwise u is u_eq
// scaled to the circle. Checked at double (what production mirrors) and Mp50.
template <typename T>
void check_saturation() {
  auto spec = table2_spec<T>();
  // Narrow reference offsets keep ||u_eq|| ~ 1e2 V (linear branch), wide ones saturate.
  const bool wide = *rc::gen::arbitrary<bool>();
  const auto drawn = wide ? draw_input<T>(120.0, 0.3) : draw_input<T>(1.0, 0.02);
  const auto step = reference::block_control_step(spec, drawn.in, drawn.refs);
  RC_TAG(step.saturated ? "saturated" : "linear");
  using std::abs;
  // ||u0 u_eq / ||u_eq|| || = u0 (1 + e) with |e| <= ~4 u (one division, one product, one norm).
  const T u = std::numeric_limits<T>::epsilon();
  RC_ASSERT(step.u.norm() <= spec.u0 * (T(1) + T(8) * u));
  RC_ASSERT(step.saturated == (step.u_eq.norm() > spec.u0));
  if (!step.saturated) {
    RC_ASSERT(step.u(0) == step.u_eq(0));
    RC_ASSERT(step.u(1) == step.u_eq(1));
  } else {
    RC_ASSERT(abs(step.u.norm() - spec.u0) <= T(8) * u * spec.u0);
    // Same direction: the 2-D cross product vanishes relative to the norms.
    RC_ASSERT(abs(step.u(0) * step.u_eq(1) - step.u(1) * step.u_eq(0)) <= T(8) * u * step.u.norm() * step.u_eq.norm());
    RC_ASSERT(step.u.dot(step.u_eq) > T(0));
  }
}
RC_GTEST_PROP(BlockControlProperties, SaturationDouble, ()) { check_saturation<double>(); }
RC_GTEST_PROP(BlockControlProperties, SaturationMp50, ()) { check_saturation<Mp50>(); }

// Observer mode ([P2 step 5], [P2 step 6]): the flux prediction rotates by n_p T w_k, so Psi1 equals the
// observer's psi_hat_{k+1} of (15) when Psi_k = psi_hat_k; the full-state prediction differs from
// it only by a rotation (same magnitude), which the mode must not change.
RC_GTEST_PROP(BlockControlProperties, ObserverModePredictsTheObserverFlux, ()) {
  auto spec = table2_spec<Mp50>();
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const auto drawn = draw_input<Mp50>(1.0, 0.02);
  spec.mode = reference::BlockControlMode::kObserver;
  const auto obs_step = reference::block_control_step(spec, c, drawn.in, drawn.refs);
  spec.mode = reference::BlockControlMode::kFullState;
  const auto full_step = reference::block_control_step(spec, c, drawn.in, drawn.refs);
  const reference::FluxLoadEstimate<Mp50> est{Mp50(*uniform(-150, 150)), drawn.in.TL, drawn.in.psi};
  const auto next = reference::flux_load_observer_step(spec, c, drawn.in.omega, drawn.in.i, est);
  using std::abs;
  // Same products in a different association (G(a v + b i) vs a G v + b G i): rounding at |Psi| + M|i|.
  const Mp50 scale = Mp50(1) + drawn.in.psi.norm() + spec.motor.M * drawn.in.i.norm();
  RC_ASSERT((obs_step.psi_next - next.psi_hat).norm() <= kRound * scale);
  RC_ASSERT(abs(obs_step.psi_next.norm() - full_step.psi_next.norm()) <= kRound * scale);
  RC_ASSERT(obs_step.omega_next == full_step.omega_next);  // step 4 does not depend on the mode
  RC_ASSERT(obs_step.S == full_step.S);                    // nor does step 10
  // The two modes' flux predictions differ by the dropped torque/load rotation ([P2 (15)]: ~1e-5 Wb).
  RC_TAG((obs_step.psi_next - full_step.psi_next).norm() > Mp50("1e-7") ? "modes differ > 1e-7 Wb" : "modes close");
}

// ---------------------------------------------------------------------------------------------
// Current-magnitude observer ([P2 Im observer]): with a constant measured current, e_k = Im - Im_hat_k
// follows (1 - g)^k e_0. Driven through the law's own Im_hat_next.
RC_GTEST_PROP(ObserverProperties, CurrentMagnitudeErrorFollowsOneMinusGPower, ()) {
  auto spec = table2_spec<Mp50>();
  spec.g = Mp50(*uniform(0.05, 1.95));
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  auto drawn = draw_input<Mp50>(1.0, 0.02);
  const Mp50 Im = drawn.in.i.norm();
  const Mp50 e0 = Im - drawn.in.Im_hat;
  Mp50 factor = 1;
  using std::abs;
  for (int k = 1; k <= 25; ++k) {
    drawn.in.Im_hat = reference::block_control_step(spec, c, drawn.in, drawn.refs).Im_hat_next;
    factor *= Mp50(1) - spec.g;
    // Each step rounds at the scale |Im| + |Im_hat| (< 20 A); errors contract by |1 - g| < 1.
    RC_ASSERT(abs((Im - drawn.in.Im_hat) - factor * e0) <= kRound * (Mp50(1) + Im + abs(e0)));
    RC_ASSERT(reference::current_magnitude_observer_step(drawn.in.Im_hat, Im, spec.g) ==
              drawn.in.Im_hat + spec.g * (Im - drawn.in.Im_hat));
  }
}

// Flux observer error ([P2 (16)-(19)]): with the plant flux propagated with the same G_k,
// e_psi_{k+1} = a G_k e_psi_k, so |e_psi_{k+1}| = a |e_psi_k|.
RC_GTEST_PROP(ObserverProperties, FluxErrorContractsByA, ()) {
  const auto spec = table2_spec<Mp50>();
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const auto drawn = draw_input<Mp50>(1.0, 0.02);
  const AlphaBetaVec<Mp50> psi_hat(Mp50(*uniform(-0.7, 0.7)), Mp50(*uniform(-0.7, 0.7)));
  const reference::FluxLoadEstimate<Mp50> est{Mp50(*uniform(-150, 150)), Mp50(*uniform(-2, 2)), psi_hat};
  const auto next = reference::flux_load_observer_step(spec, c, drawn.in.omega, drawn.in.i, est);
  const auto G = reference::observer_rotation(spec, drawn.in.omega);
  const AlphaBetaVec<Mp50> psi_next = c.a * (G * drawn.in.psi) + (Mp50(1) - c.a) * spec.motor.M * (G * drawn.in.i);
  const Mp50 e0 = (drawn.in.psi - psi_hat).norm();
  const Mp50 e1 = (psi_next - next.psi_hat).norm();
  using std::abs;
  // The difference of two propagated fluxes of size <= |Psi| + (1-a) M |i| (< 1.2 Wb).
  RC_ASSERT(abs(e1 - c.a * e0) <= kRound * (Mp50(1) + drawn.in.psi.norm() + psi_hat.norm()));
  // G is a rotation by n_p T omega.
  using std::cos;
  RC_ASSERT(abs(G(0, 0) - cos(spec.motor.np * spec.T_s * drawn.in.omega)) <= kRound);
  RC_ASSERT(abs(G.determinant() - Mp50(1)) <= kRound);
}

// Speed/load error with zero flux error ([P2 (16)-(19)]): plant omega_{k+1} = omega_k + c1 i_k^T J psi_k -
// (T/J) TL with a constant TL and psi = psi_hat. Then [e_w; e_L] evolves by the matrix of (18),
// and every component satisfies e_{k+2} + a1 e_{k+1} + a2 e_k = 0 with a1, a2 of (19).
RC_GTEST_PROP(ObserverProperties, SpeedLoadErrorFollowsEquation18, ()) {
  using std::abs;
  auto spec = table2_spec<Mp50>();
  const Mp50 TJ = spec.T_s / spec.motor.J;
  // Gains inside the admissible region (so that M^k stays bounded and the test scale is honest).
  const double l1 = *uniform(-0.9, 2.9);
  const double lo = -(1 + l1) / 0.1, hi = std::min(0.0, 2 * (1 - l1)) / 0.1;
  const double l2 = lo + (hi - lo) * *uniform(0.05, 0.95);
  spec.l1 = Mp50(l1);
  spec.l2 = Mp50(l2);
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const Eigen::Matrix<Mp50, 2, 2> M18 = reference::observer_error_matrix(spec.l1, spec.l2, TJ);
  const auto poly = reference::observer_polynomial(spec.l1, spec.l2, TJ);
  RC_ASSERT(abs(M18.trace() + poly.a1) <= kRound);
  RC_ASSERT(abs(M18.determinant() - poly.a2) <= kRound * (Mp50(1) + abs(poly.a2)));

  const Mp50 TL = Mp50(*uniform(-1.5, 1.5));
  Mp50 omega = Mp50(*uniform(-150, 150));
  reference::FluxLoadEstimate<Mp50> est{Mp50(*uniform(-150, 150)), Mp50(*uniform(-2, 2)),
                                        AlphaBetaVec<Mp50>(Mp50(*uniform(-0.7, 0.7)), Mp50(*uniform(-0.7, 0.7)))};
  Eigen::Matrix<Mp50, 2, 1> e(omega - est.omega_hat, TL - est.TL_hat);
  Eigen::Matrix<Mp50, 2, 1> e_prev = e, e_prev2 = e;
  Mp50 scale = Mp50(1) + e.cwiseAbs().maxCoeff() + abs(omega);
  for (int k = 1; k <= 20; ++k) {
    const AlphaBetaVec<Mp50> i(Mp50(*uniform(-6, 6)), Mp50(*uniform(-6, 6)));
    const AlphaBetaVec<Mp50> psi = est.psi_hat;  // zero flux error
    const Mp50 tau = i(1) * psi(0) - i(0) * psi(1);
    const auto next = reference::flux_load_observer_step(spec, c, omega, i, est);
    omega = omega + c.c1 * tau - TJ * TL;
    est = next;
    const Eigen::Matrix<Mp50, 2, 1> e_new(omega - est.omega_hat, TL - est.TL_hat);
    const Eigen::Matrix<Mp50, 2, 1> predicted = M18 * e;
    scale = std::max(scale, Mp50(Mp50(1) + e_new.cwiseAbs().maxCoeff() + abs(omega)));
    RC_ASSERT((e_new - predicted).cwiseAbs().maxCoeff() <= kRound * scale);
    e_prev2 = e_prev;
    e_prev = e;
    e = e_new;
    if (k >= 2) {
      const Eigen::Matrix<Mp50, 2, 1> ch = e + poly.a1 * e_prev + poly.a2 * e_prev2;
      RC_ASSERT(ch.cwiseAbs().maxCoeff() <= kRound * scale * 16);
    }
  }
}

// Jury region ([P2 (16)-(19)], closed form) against a direct eigenvalue test of (18) at double; points
// within 1e-9 of the stability boundary (spectral radius 1) are discarded, where double rounding
// may legitimately put the two tests on different sides.
RC_GTEST_PROP(ObserverProperties, JuryRegionAgreesWithEigenvalues, ()) {
  const double TJ = 0.1;  // Table 2: T = 1 ms, J = 0.01
  const double l1 = *uniform(-1.5, 3.5);  // the region spans -1 < l1 < 3 ...
  const double l2 = *uniform(-30.0, 10.0);  // ... and -10 (1 + l1) < l2 < min(0, 20 (1 - l1))
  const Eigen::Matrix2d M = reference::observer_error_matrix(l1, l2, TJ);
  const Eigen::EigenSolver<Eigen::Matrix2d> es(M);
  const double rho = es.eigenvalues().cwiseAbs().maxCoeff();
  RC_PRE(std::abs(rho - 1.0) > 1e-9);
  const bool stable = rho < 1.0;
  RC_TAG(stable ? "stable" : "unstable");
  RC_ASSERT(reference::observer_gains_admissible(l1, l2, TJ) == stable);
  RC_ASSERT(reference::jury_stable(reference::observer_polynomial(l1, l2, TJ)) == stable);
}

// Table 2 gains (l1 = 0.5, l2 = -0.5, T/J = 0.1): eigenvalues 0.965891 and -0.465891 ([P2 (16)-(19)]).
TEST(ObserverProperties, Table2Eigenvalues) {
  const Eigen::Matrix2d M = reference::observer_error_matrix(0.5, -0.5, 0.1);
  Eigen::EigenSolver<Eigen::Matrix2d> es(M);
  std::vector<double> re{es.eigenvalues()(0).real(), es.eigenvalues()(1).real()};
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -0.465891, 5e-7);  // [P2 (16)-(19)] prints 6 decimals
  EXPECT_NEAR(re[1], 0.965891, 5e-7);
  EXPECT_TRUE(reference::observer_gains_admissible(0.5, -0.5, 0.1));
  EXPECT_FALSE(reference::observer_gains_admissible(0.5, 0.5, 0.1));     // l2 > 0: P(1) < 0
  EXPECT_TRUE(reference::observer_gains_admissible(1.0, -10.0, 0.1));    // deadbeat alternative
}

}  // namespace
}  // namespace imsmc::test::laws
