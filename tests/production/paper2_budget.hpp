// Exact paper-2 constants (long double, formulas.md items 5-7) and the running-error
// evaluators of the block-control, observer and motor cores: each evaluator repeats the core's
// operation sequence on Ev<T> values, so its .e is the core's budget for those inputs.
#ifndef IMSMC_TESTS_PRODUCTION_PAPER2_BUDGET_HPP
#define IMSMC_TESTS_PRODUCTION_PAPER2_BUDGET_HPP

#include <array>
#include <cmath>

#include "production_test_util.hpp"

namespace imsmc::production::test {

/// Item 5 constants for T = 1 ms and the Table 1 machine, in long double.
struct Paper2Exact {
  LD T = 0.001L, alpha, sigma, beta, gamma, mu, a, c1, c2, c_theta, J, M, np;
};
inline Paper2Exact paper2_exact() {
  const MotorParameters<LD> m = paper2_motor();
  Paper2Exact p{};
  p.J = m.J;
  p.M = m.M;
  p.np = m.np;
  p.alpha = m.Rr / m.Lr;
  p.sigma = m.Ls - m.M * m.M / m.Lr;
  p.beta = m.M / (p.sigma * m.Lr);
  p.gamma = m.M * m.M * m.Rr / (p.sigma * m.Lr * m.Lr) + m.Rs / p.sigma;
  p.mu = 1.5L * m.np * m.M / (m.J * m.Lr);
  p.a = std::exp(-p.alpha * p.T);
  p.c1 = p.mu / p.alpha * (1 - p.a);
  p.c2 = 2 * p.a * (1 - p.a) * m.M;
  // T - (1-a)/alpha: alpha T = 0.0245, so direct evaluation loses ~2 of long double's 19
  // digits, still far below double's 16 (this is an independent transcription of the builder).
  p.c_theta = p.mu / p.alpha * (p.T - (1 - p.a) / p.alpha);
  return p;
}

template <typename T>
struct BlockControlBudget {
  std::array<Ev<T>, 2> u, ueq, S;
  Ev<T> imh_next;
  bool saturated;
};

/// Evaluator of BlockControl::step (same operation order). `rounded` says whether the inputs
/// were rounded to T (decimal vectors) or are exact T values (property tests).
template <typename T>
BlockControlBudget<T> block_control_budget(bool observer_mode, LD k1, LD k2, LD u0, LD g_obs,
                                           LD w_, LD ia_, LD ib_, LD pa_, LD pb_, LD TL_,
                                           const std::array<LD, 3>& wr_, const std::array<LD, 3>& pr_,
                                           LD imh_, bool rounded) {
  using E = Ev<T>;
  const Paper2Exact p = paper2_exact();
  auto in = [&](LD x) { return rounded ? E::coef(x) : E::in(x, false); };
  const E w = in(w_), ia = in(ia_), ib = in(ib_), pa = in(pa_), pb = in(pb_), TL = in(TL_), imh = in(imh_);
  const std::array<E, 3> wr{in(wr_[0]), in(wr_[1]), in(wr_[2])}, pr{in(pr_[0]), in(pr_[1]), in(pr_[2])};
  const E a = E::coef(p.a), a2 = E::coef(p.a * p.a), c1 = E::coef(p.c1), inv_c1 = E::coef(1 / p.c1),
          inv_c2 = E::coef(1 / p.c2), TJ = E::coef(p.T / p.J), cth = E::coef(p.c_theta),
          cL = E::coef(p.T * p.T / (2 * p.J)), np = E::coef(p.np), npT = E::coef(p.np * p.T),
          mi = E::coef((1 - p.a) * p.M), m2 = E::coef((1 - p.a) * (1 - p.a) * p.M * p.M),
          phi_ii = E::coef(1 - p.T * p.gamma), phi_ipsi = E::coef(p.T * p.alpha * p.beta),
          phi_wpsi = E::coef(p.T * p.np * p.beta), sOT = E::coef(p.sigma / p.T),
          K1 = E::coef(k1), K2 = E::coef(k2), G = E::coef(g_obs), Ts = E::coef(p.T);
  BlockControlBudget<T> b{};
  const E i2 = ia * ia + ib * ib;
  b.imh_next = imh + G * (sqrt(i2) - imh);
  const E tau = ib * pa - ia * pb;
  const E load_w = TJ * TL;
  const E w1 = w + c1 * tau - load_w;
  const E angle = observer_mode ? npT * w : np * (Ts * w + cth * tau - cL * TL);
  const E qa = a * pa + mi * ia, qb = a * pb + mi * ib;
  const E c = cos(angle), s = sin(angle);
  const E p1a = c * qa - s * qb, p1b = s * qa + c * qb;
  const E psi = pa * pa + pb * pb, psi1 = qa * qa + qb * qb;
  const E r = reciprocal(psi * psi1);
  const E inv_psi = psi1 * r, inv_psi1 = psi * r;
  const E v0 = K1 * (w - wr[0]) - ((w - load_w) - wr[1]);
  const E v1 = K2 * (psi - pr[0]) - ((a2 * psi + m2 * i2) - pr[1]);
  const E w0 = v0 * inv_c1, wv1 = v1 * inv_c2;
  const E x2d_a = inv_psi * (pa * wv1 - pb * w0), x2d_b = inv_psi * (pa * w0 + pb * wv1);
  const E vb0 = K1 * (w1 - wr[1]) - ((w1 - load_w) - wr[2]);
  const E vb1 = K2 * (psi1 - pr[1]) - ((a2 * psi1 + m2 * (b.imh_next * b.imh_next)) - pr[2]);
  const E wb0 = vb0 * inv_c1, wb1 = vb1 * inv_c2;
  const E x2d1_a = inv_psi1 * (p1a * wb1 - p1b * wb0), x2d1_b = inv_psi1 * (p1a * wb0 + p1b * wb1);
  const E w_psi = phi_wpsi * w;
  const E phi_a = phi_ii * ia + phi_ipsi * pa + w_psi * pb;
  const E phi_b = phi_ii * ib + phi_ipsi * pb - w_psi * pa;
  b.ueq = {sOT * (x2d1_a - phi_a), sOT * (x2d1_b - phi_b)};
  b.S = {x2d_a - ia, x2d_b - ib};
  const E n2 = b.ueq[0] * b.ueq[0] + b.ueq[1] * b.ueq[1];
  b.saturated = n2.v > u0 * u0;
  b.u = b.ueq;
  if (b.saturated) {
    const E scale = E::coef(u0) * reciprocal(sqrt(n2));
    b.u = {b.ueq[0] * scale, b.ueq[1] * scale};
  }
  return b;
}

/// Evaluator of MotorDiscrete::advance (same operation order): omega, psi_a, psi_b, i_a, i_b, theta.
template <typename T>
std::array<Ev<T>, 6> motor_budget(const std::array<LD, 6>& x_, LD ua_, LD ub_, LD TL_, bool rounded) {
  using E = Ev<T>;
  const Paper2Exact p = paper2_exact();
  auto in = [&](LD v) { return rounded ? E::coef(v) : E::in(v, false); };
  const E w = in(x_[0]), pa = in(x_[1]), pb = in(x_[2]), ia = in(x_[3]), ib = in(x_[4]), th = in(x_[5]);
  const E ua = in(ua_), ub = in(ub_), TL = in(TL_);
  const E a = E::coef(p.a), c1 = E::coef(p.c1), TJ = E::coef(p.T / p.J), cth = E::coef(p.c_theta),
          cL = E::coef(p.T * p.T / (2 * p.J)), np = E::coef(p.np), mi = E::coef((1 - p.a) * p.M),
          phi_ii = E::coef(1 - p.T * p.gamma), phi_ipsi = E::coef(p.T * p.alpha * p.beta),
          phi_wpsi = E::coef(p.T * p.np * p.beta), TS = E::coef(p.T / p.sigma), Ts = E::coef(p.T);
  const E tau = ib * pa - ia * pb;
  const E w1 = w + c1 * tau - TJ * TL;
  const E dth = Ts * w + cth * tau - cL * TL;
  const E angle = np * dth;
  const E c = cos(angle), s = sin(angle);
  const E qa = a * pa + mi * ia, qb = a * pb + mi * ib;
  const E w_psi = phi_wpsi * w;
  return {w1,
          c * qa - s * qb,
          s * qa + c * qb,
          phi_ii * ia + phi_ipsi * pa + w_psi * pb + TS * ua,
          phi_ii * ib + phi_ipsi * pb - w_psi * pa + TS * ub,
          th + dth};
}

/// Evaluator of FluxLoadObserver::advance: omega_hat, TL_hat, psi_hat_a, psi_hat_b.
template <typename T>
std::array<Ev<T>, 4> observer_budget(LD l1_, LD l2_, LD w_, LD ia_, LD ib_, LD wh_, LD tlh_, LD pha_,
                                     LD phb_, bool rounded) {
  using E = Ev<T>;
  const Paper2Exact p = paper2_exact();
  auto in = [&](LD v) { return rounded ? E::coef(v) : E::in(v, false); };
  const E w = in(w_), ia = in(ia_), ib = in(ib_), wh = in(wh_), tlh = in(tlh_), pha = in(pha_), phb = in(phb_);
  const E c1 = E::coef(p.c1), TJ = E::coef(p.T / p.J), l1 = E::coef(l1_), l2 = E::coef(l2_),
          a = E::coef(p.a), mi = E::coef((1 - p.a) * p.M), npT = E::coef(p.np * p.T);
  const E d = w - wh;
  const E tau = ib * pha - ia * phb;
  const E w_next = w + c1 * tau - TJ * tlh + l1 * d;
  const E tl_next = tlh + l2 * d;
  const E angle = npT * w;
  const E c = cos(angle), s = sin(angle);
  const E qa = a * pha + mi * ia, qb = a * phb + mi * ib;
  return {w_next, tl_next, c * qa - s * qb, s * qa + c * qb};
}

}  // namespace imsmc::production::test

#endif  // IMSMC_TESTS_PRODUCTION_PAPER2_BUDGET_HPP
