// Running-error evaluators of the paper-2 production cores (block control, flux/load observer,
// discrete motor): the ONE statement of their error budgets, used by the oracle (bounds computed
// in Float128 with the reference's exact coefficients: diff_paper2.cc, check_paper2.cc) and by
// the production's own tests (bounds computed in long double: tests/production/paper2_budget.hpp
// adapts the signatures).
//
// Each evaluator repeats the core's operation sequence (production/include/imsmc/production/
// {block_control,flux_load_observer,motor_discrete}.hpp) on Er<F, W> values: `v` is the value of
// that sequence in exact coefficients and W arithmetic, `e` a first-order-plus-product bound on
// |the sequence evaluated in F (coefficients rounded once to F) - exact|. These are the rules
// written next to the production's arithmetic (u = unit roundoff of F = eps_F / 2):
//   a +- b : E(a) + E(b) + u|a +- b|        a * b : |a|E(b) + |b|E(a) + E(a)E(b) + u|ab|
//   1/a    : E(a)/(|a|(|a| - E(a))) + u/|a|  sqrt a: sqrt(a) - sqrt(a - E(a)) + u sqrt(a)
//   cos, sin (production internal::sincos, <= 2u relative): E(angle) + 2u|.|
//   coefficient: rounded once to F, (u + 4 eps_W)|c| (the 4 eps_W covers the coefficient's own
//   error in W: the exact rational's conversion to Float128 = 2^-110, or long double's
//   transcription of the builder's formulas = 4 eps_LD = 2^-61);
//   input: an exact F value, E = 0 (or, `inputs_rounded`, a decimal rounded once to F, treated
//   as a coefficient).
// W is the working scalar the bounds are computed in (reference::Float128 by default, long double in the
// production tests). Requires E(a) < |a| for 1/a (guaranteed away from the kFluxTooSmall
// threshold).
#ifndef IMSMC_ORACLE_PAPER2_BUDGET_HPP
#define IMSMC_ORACLE_PAPER2_BUDGET_HPP

#include <array>
#include <cmath>
#include <limits>

#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle::budget {

/// A value of the exact operation sequence (in W) with a bound on the F-evaluation's error.
template <typename F, typename W = reference::Float128>
struct Er {
  W v;
  W e = 0;
  /// Unit roundoff of F, eps_F / 2 (2^-24 float, 2^-53 double).
  static W u() { return W(std::numeric_limits<F>::epsilon()) / 2; }
  /// An exact input value (E = 0).
  static Er in(const W& x) { return Er{x, W(0)}; }
  /// A coefficient (or a decimal input) rounded once to F from its value x in W.
  static Er coef(const W& x) {
    using std::abs;
    return Er{x, (u() + 4 * std::numeric_limits<W>::epsilon()) * abs(x)};
  }
};
template <typename F, typename W>
Er<F, W> operator+(const Er<F, W>& a, const Er<F, W>& b) {
  using std::abs;
  const W v = a.v + b.v;
  return {v, a.e + b.e + Er<F, W>::u() * abs(v)};
}
template <typename F, typename W>
Er<F, W> operator-(const Er<F, W>& a, const Er<F, W>& b) {
  using std::abs;
  const W v = a.v - b.v;
  return {v, a.e + b.e + Er<F, W>::u() * abs(v)};
}
template <typename F, typename W>
Er<F, W> operator*(const Er<F, W>& a, const Er<F, W>& b) {
  using std::abs;
  const W v = a.v * b.v;
  return {v, abs(a.v) * b.e + abs(b.v) * a.e + a.e * b.e + Er<F, W>::u() * abs(v)};
}
template <typename F, typename W>
Er<F, W> reciprocal(const Er<F, W>& a) {
  using std::abs;
  const W v = W(1) / a.v;
  return {v, a.e / (abs(a.v) * (abs(a.v) - a.e)) + Er<F, W>::u() * abs(v)};
}
template <typename F, typename W>
Er<F, W> er_sqrt(const Er<F, W>& a) {
  using std::sqrt;
  const W v = sqrt(a.v);
  const W lo_arg = a.v - a.e;
  const W lo = lo_arg > 0 ? W(sqrt(lo_arg)) : W(0);
  return {v, (v - lo) + Er<F, W>::u() * v};
}
// cos and sin: slope at most 1, so the argument's error passes at most unchanged; the library
// value v adds 2 u |v|.
template <typename F, typename W>
Er<F, W> er_unit_slope(const W& v, const Er<F, W>& a) {
  using std::abs;
  return {v, a.e + 2 * Er<F, W>::u() * abs(v)};
}
template <typename F, typename W>
Er<F, W> er_cos(const Er<F, W>& a) {
  using std::cos;
  return er_unit_slope(W(cos(a.v)), a);
}
template <typename F, typename W>
Er<F, W> er_sin(const Er<F, W>& a) {
  using std::sin;
  return er_unit_slope(W(sin(a.v)), a);
}

/// Values (in W) of the paper-2 deployment coefficients, named as the production Gains members
/// (the union of BlockControlGains, FluxLoadObserverGains, MotorDiscreteGains).
template <typename W>
struct BasicPaper2Coefficients {
  W T_s, a, a2, c1, inv_c1, inv_c2, T_over_J, c_theta, c_load_theta, np, npT, m_i, m2, phi_ii,
      phi_ipsi, phi_wpsi, sigma_over_T, T_over_sigma, k1, k2, u0, u0_sq, g, l1, l2;
};
/// The oracle's exact (Float128) coefficients.
using Paper2Coefficients = BasicPaper2Coefficients<reference::Float128>;

/// Budget of BlockControl::step: outputs and intermediates the oracle judges.
template <typename F, typename W = reference::Float128>
struct BlockControlBudget {
  std::array<Er<F, W>, 2> u_eq, S, u_sat;  ///< u_sat: the saturated branch u0 u_eq/||u_eq||
  Er<F, W> im_hat_next, psi, psi1;
  Er<F, W> n2;        ///< ||u_eq||^2 as the production evaluates it (the saturation test n2 > u0^2)
  Er<F, W> ueq_norm;  ///< ||u_eq|| evaluated as the production does (sqrt of n2)
};

/// Inputs of one block-control sample (F values, or decimals, held in W).
template <typename W>
struct BasicBlockControlPoint {
  W omega, i_alpha, i_beta, psi_alpha, psi_beta, TL, im_hat;
  std::array<W, 3> omega_r, psi_r;
};
using BlockControlPoint = BasicBlockControlPoint<reference::Float128>;

/// Evaluator of production BlockControl<F>::step (same operation order, both modes).
/// `inputs_rounded`: the inputs are decimals rounded once to F (else exact F values).
template <typename F, typename W>
BlockControlBudget<F, W> block_control_budget(const BasicPaper2Coefficients<W>& k, bool observer_mode,
                                              const BasicBlockControlPoint<W>& x, bool inputs_rounded = false) {
  using E = Er<F, W>;
  auto in = [&](const W& v) { return inputs_rounded ? E::coef(v) : E::in(v); };
  const E w = in(x.omega), ia = in(x.i_alpha), ib = in(x.i_beta), pa = in(x.psi_alpha), pb = in(x.psi_beta),
          TL = in(x.TL), imh = in(x.im_hat);
  const std::array<E, 3> wr{in(x.omega_r[0]), in(x.omega_r[1]), in(x.omega_r[2])};
  const std::array<E, 3> pr{in(x.psi_r[0]), in(x.psi_r[1]), in(x.psi_r[2])};
  const E a = E::coef(k.a), a2 = E::coef(k.a2), c1 = E::coef(k.c1), inv_c1 = E::coef(k.inv_c1),
          inv_c2 = E::coef(k.inv_c2), TJ = E::coef(k.T_over_J), cth = E::coef(k.c_theta),
          cL = E::coef(k.c_load_theta), np = E::coef(k.np), npT = E::coef(k.npT), mi = E::coef(k.m_i),
          m2 = E::coef(k.m2), phi_ii = E::coef(k.phi_ii), phi_ipsi = E::coef(k.phi_ipsi),
          phi_wpsi = E::coef(k.phi_wpsi), sOT = E::coef(k.sigma_over_T), K1 = E::coef(k.k1),
          K2 = E::coef(k.k2), G = E::coef(k.g), Ts = E::coef(k.T_s), U0 = E::coef(k.u0);
  BlockControlBudget<F, W> b{};
  const E i2 = ia * ia + ib * ib;
  b.im_hat_next = imh + G * (er_sqrt(i2) - imh);
  const E tau = ib * pa - ia * pb;
  const E load_w = TJ * TL;
  const E w1 = w + c1 * tau - load_w;
  const E angle = observer_mode ? npT * w : np * (Ts * w + cth * tau - cL * TL);
  const E qa = a * pa + mi * ia, qb = a * pb + mi * ib;
  const E c = er_cos(angle), s = er_sin(angle);
  const E p1a = c * qa - s * qb, p1b = s * qa + c * qb;
  b.psi = pa * pa + pb * pb;
  b.psi1 = qa * qa + qb * qb;
  const E r = reciprocal(b.psi * b.psi1);
  const E inv_psi = b.psi1 * r, inv_psi1 = b.psi * r;
  const E v0 = K1 * (w - wr[0]) - ((w - load_w) - wr[1]);
  const E v1 = K2 * (b.psi - pr[0]) - ((a2 * b.psi + m2 * i2) - pr[1]);
  const E w0 = v0 * inv_c1, wv1 = v1 * inv_c2;
  const E x2d_a = inv_psi * (pa * wv1 - pb * w0), x2d_b = inv_psi * (pa * w0 + pb * wv1);
  const E vb0 = K1 * (w1 - wr[1]) - ((w1 - load_w) - wr[2]);
  const E vb1 = K2 * (b.psi1 - pr[1]) - ((a2 * b.psi1 + m2 * (b.im_hat_next * b.im_hat_next)) - pr[2]);
  const E wb0 = vb0 * inv_c1, wb1 = vb1 * inv_c2;
  const E x2d1_a = inv_psi1 * (p1a * wb1 - p1b * wb0), x2d1_b = inv_psi1 * (p1a * wb0 + p1b * wb1);
  const E w_psi = phi_wpsi * w;
  const E phi_a = phi_ii * ia + phi_ipsi * pa + w_psi * pb;
  const E phi_b = phi_ii * ib + phi_ipsi * pb - w_psi * pa;
  b.u_eq = {sOT * (x2d1_a - phi_a), sOT * (x2d1_b - phi_b)};
  b.S = {x2d_a - ia, x2d_b - ib};
  b.n2 = b.u_eq[0] * b.u_eq[0] + b.u_eq[1] * b.u_eq[1];
  b.ueq_norm = er_sqrt(b.n2);
  const E scale = U0 * reciprocal(b.ueq_norm);
  b.u_sat = {b.u_eq[0] * scale, b.u_eq[1] * scale};
  return b;
}

/// Evaluator of production FluxLoadObserver<F>::advance: omega_hat, TL_hat, psi_hat_a, psi_hat_b.
template <typename F, typename W>
std::array<Er<F, W>, 4> observer_budget(const BasicPaper2Coefficients<W>& k, const W& omega, const W& i_alpha,
                                        const W& i_beta, const W& omega_hat, const W& TL_hat,
                                        const W& psi_hat_alpha, const W& psi_hat_beta, bool inputs_rounded = false) {
  using E = Er<F, W>;
  auto in = [&](const W& v) { return inputs_rounded ? E::coef(v) : E::in(v); };
  const E w = in(omega), ia = in(i_alpha), ib = in(i_beta), wh = in(omega_hat), tlh = in(TL_hat),
          pha = in(psi_hat_alpha), phb = in(psi_hat_beta);
  const E c1 = E::coef(k.c1), TJ = E::coef(k.T_over_J), l1 = E::coef(k.l1), l2 = E::coef(k.l2),
          a = E::coef(k.a), mi = E::coef(k.m_i), npT = E::coef(k.npT);
  const E d = w - wh;
  const E tau = ib * pha - ia * phb;
  const E w_next = w + c1 * tau - TJ * tlh + l1 * d;
  const E tl_next = tlh + l2 * d;
  const E angle = npT * w;
  const E c = er_cos(angle), s = er_sin(angle);
  const E qa = a * pha + mi * ia, qb = a * phb + mi * ib;
  return {w_next, tl_next, c * qa - s * qb, s * qa + c * qb};
}

/// Evaluator of production MotorDiscrete<F>::advance: omega, psi_a, psi_b, i_a, i_b, theta.
template <typename F, typename W>
std::array<Er<F, W>, 6> motor_budget(const BasicPaper2Coefficients<W>& k, const std::array<W, 6>& x,
                                     const W& u_alpha, const W& u_beta, const W& load, bool inputs_rounded = false) {
  using E = Er<F, W>;
  auto in = [&](const W& v) { return inputs_rounded ? E::coef(v) : E::in(v); };
  const E w = in(x[0]), pa = in(x[1]), pb = in(x[2]), ia = in(x[3]), ib = in(x[4]), th = in(x[5]);
  const E ua = in(u_alpha), ub = in(u_beta), TL = in(load);
  const E a = E::coef(k.a), c1 = E::coef(k.c1), TJ = E::coef(k.T_over_J), cth = E::coef(k.c_theta),
          cL = E::coef(k.c_load_theta), np = E::coef(k.np), mi = E::coef(k.m_i), phi_ii = E::coef(k.phi_ii),
          phi_ipsi = E::coef(k.phi_ipsi), phi_wpsi = E::coef(k.phi_wpsi), TS = E::coef(k.T_over_sigma),
          Ts = E::coef(k.T_s);
  const E tau = ib * pa - ia * pb;
  const E w1 = w + c1 * tau - TJ * TL;
  const E dth = Ts * w + cth * tau - cL * TL;
  const E angle = np * dth;
  const E c = er_cos(angle), s = er_sin(angle);
  const E qa = a * pa + mi * ia, qb = a * pb + mi * ib;
  const E w_psi = phi_wpsi * w;
  return {w1,
          c * qa - s * qb,
          s * qa + c * qb,
          phi_ii * ia + phi_ipsi * pa + w_psi * pb + TS * ua,
          phi_ii * ib + phi_ipsi * pb - w_psi * pa + TS * ub,
          th + dth};
}

}  // namespace imsmc::oracle::budget

#endif  // IMSMC_ORACLE_PAPER2_BUDGET_HPP
