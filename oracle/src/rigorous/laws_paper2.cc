// Enclosures of paper 2's per-step laws at the deployed coefficients ([P2 steps], [P2 (15)],
// [P2 (4)]), as BlockControl, FluxLoadObserver::advance and MotorDiscrete::advance evaluate
// them in exact arithmetic. Each coefficient plays the role it plays in the core (a2, m2,
// inv_c1, inv_c2, sigma_over_T, u0_sq are the deployed members, not products of others).
//
// The polynomial prefix (i^2, tau, q, |Psi|^2, |Psi_{k+1}|^2, the current update) is dyadic
// and exact; the flux guard |Psi|^2 >= psi2_min, |Psi_{k+1}|^2 >= psi2_min is therefore an
// exact decision. sin/cos, sqrt and the divisions are balls at the working precision, so the
// saturation ||u_eq||^2 > u0^2 is the one decision that can stay undecided.
#include "attempt.hpp"

namespace imsmc::oracle::rigorous {
namespace {

/// The components of R(angle) q.
struct Rotated {
  Ball a, b;
};

Rotated rotate(const Ball& angle, const Ball& qa, const Ball& qb) {
  Ball s, c;
  sin_cos(angle, s, c);
  return Rotated{c * qa - s * qb, s * qa + c * qb};
}

/// k (w - w_r0) - ((w - load) - w_r1): the speed part of v ([P2 step 8], [P2 step 11]).
Ball speed_error(const Ball& k1, const Ball& w, const Ball& load, const Ball& wr0, const Ball& wr1) {
  return k1 * (w - wr0) - ((w - load) - wr1);
}

/// k2 (psi - psr0) - ((a2 psi + m2 i2) - psr1): the flux part of v.
Ball flux_error(const DeployedCoefficients& g, const Ball& psi, const Ball& i2, const Ball& psr0, const Ball& psr1) {
  return coefficient(g, "k2") * (psi - psr0) -
         ((coefficient(g, "a2") * psi + coefficient(g, "m2") * i2) - psr1);
}

/// (1/psi) W(Psi) diag(1/c1, 1/c2) v ([P2 step 10]): the desired current.
Rotated desired_current(const DeployedCoefficients& g, const Ball& inv_psi, const Ball& pa, const Ball& pb,
                        const Ball& v0, const Ball& v1) {
  const Ball w0 = v0 * coefficient(g, "inv_c1"), w1 = v1 * coefficient(g, "inv_c2");
  return Rotated{inv_psi * (pa * w1 - pb * w0), inv_psi * (pa * w0 + pb * w1)};
}

struct BlockExact {
  Ball w, ia, ib, pa, pb, TL, imh, i2, tau, load_w, w1, angle, qa, qb, psi, psi1;
  bool flux_ok = false;
};

BlockExact block_exact(const DeployedCoefficients& g, const BlockInput& in) {
  const PrecisionScope exact(ARF_PREC_EXACT);
  BlockExact e{Ball(in.omega), Ball(in.i_alpha), Ball(in.i_beta), Ball(in.psi_alpha), Ball(in.psi_beta),
               Ball(in.TL), Ball(in.Im_hat), {}, {}, {}, {}, {}, {}, {}, {}, {}, false};
  e.i2 = e.ia * e.ia + e.ib * e.ib;
  e.tau = e.ib * e.pa - e.ia * e.pb;
  e.load_w = coefficient(g, "T_over_J") * e.TL;
  e.w1 = e.w + coefficient(g, "c1") * e.tau - e.load_w;
  e.angle = g.observer_mode ? coefficient(g, "npT") * e.w
                            : coefficient(g, "np") * (coefficient(g, "T_s") * e.w + coefficient(g, "c_theta") * e.tau -
                                                      coefficient(g, "c_load_theta") * e.TL);
  e.qa = coefficient(g, "a") * e.pa + coefficient(g, "m_i") * e.ia;
  e.qb = coefficient(g, "a") * e.pb + coefficient(g, "m_i") * e.ib;
  e.psi = e.pa * e.pa + e.pb * e.pb;
  e.psi1 = e.qa * e.qa + e.qb * e.qb;
  const Ball min = coefficient(g, "psi2_min");
  e.flux_ok = sign_of(e.psi - min) != Sign::kNegative && sign_of(e.psi1 - min) != Sign::kNegative;
  return e;
}

Attempt block_attempt(const DeployedCoefficients& g, const BlockInput& in, const BlockExact& e) {
  Attempt a;
  const Ball imh_next = e.imh + coefficient(g, "g") * (sqrt_pos(e.i2) - e.imh);
  if (!e.flux_ok) {  // the core's fault output: zeros, Im_hat unchanged
    const Ball zero;
    a.pair("u", zero, zero);
    a.pair("u_eq", zero, zero);
    a.pair("S", zero, zero);
    a.scalar("Im_hat_next", e.imh);
    a.decision("saturated", Decision::kFalse);
    a.decision("flux_too_small", Decision::kTrue);
    return a;
  }
  const Ball inv_psi = Ball(1.0) / e.psi, inv_psi1 = Ball(1.0) / e.psi1;
  const Ball k1 = coefficient(g, "k1");
  const Ball wr0(in.omega_r[0]), wr1(in.omega_r[1]), wr2(in.omega_r[2]);
  const Ball psr0(in.psi_r[0]), psr1(in.psi_r[1]), psr2(in.psi_r[2]);
  const Rotated x2d = desired_current(g, inv_psi, e.pa, e.pb, speed_error(k1, e.w, e.load_w, wr0, wr1),
                                      flux_error(g, e.psi, e.i2, psr0, psr1));
  const Rotated p1 = rotate(e.angle, e.qa, e.qb);
  const Rotated x2d1 = desired_current(g, inv_psi1, p1.a, p1.b, speed_error(k1, e.w1, e.load_w, wr1, wr2),
                                       flux_error(g, e.psi1, imh_next * imh_next, psr1, psr2));
  // [P2 step 14]: phi_k; [P2 step 15]: u_eq = (sigma/T)(x2d_{k+1} - phi_k).
  const Ball w_psi = coefficient(g, "phi_wpsi") * e.w;
  const Ball phi_a = coefficient(g, "phi_ii") * e.ia + coefficient(g, "phi_ipsi") * e.pa + w_psi * e.pb;
  const Ball phi_b = coefficient(g, "phi_ii") * e.ib + coefficient(g, "phi_ipsi") * e.pb - w_psi * e.pa;
  const Ball ueq_a = coefficient(g, "sigma_over_T") * (x2d1.a - phi_a);
  const Ball ueq_b = coefficient(g, "sigma_over_T") * (x2d1.b - phi_b);
  // [P2 step 16]: saturation u = u0 u_eq / ||u_eq|| when ||u_eq||^2 > u0^2 (strict).
  const Ball n2 = ueq_a * ueq_a + ueq_b * ueq_b;
  const Decision saturated = decide(sign_of(n2 - coefficient(g, "u0_sq")), false);
  Ball ua = ueq_a, ub = ueq_b;
  if (saturated != Decision::kFalse) {
    const Ball scale = coefficient(g, "u0") / sqrt_pos(n2);
    ua = saturated == Decision::kTrue ? ueq_a * scale : hull(ueq_a, ueq_a * scale);
    ub = saturated == Decision::kTrue ? ueq_b * scale : hull(ueq_b, ueq_b * scale);
  }
  a.pair("u", ua, ub, saturated == Decision::kUndecided);
  a.pair("u_eq", ueq_a, ueq_b);
  a.pair("S", x2d.a - e.ia, x2d.b - e.ib);
  a.scalar("Im_hat_next", imh_next);
  a.decision("saturated", saturated);
  a.decision("flux_too_small", Decision::kFalse);
  return a;
}

}  // namespace

EnclosedStep enclose_block_control(const DeployedCoefficients& g, const BlockInput& in, const EncloseOptions& opt) {
  const BlockExact e = block_exact(g, in);
  return enclose_adaptively(opt, [&] { return block_attempt(g, in, e); });
}

EnclosedStep enclose_flux_load_observer(const DeployedCoefficients& g, const ObserverInput& in,
                                        const EncloseOptions& opt) {
  Ball w_next, tl_next, angle, qa, qb;
  {
    const PrecisionScope exact(ARF_PREC_EXACT);
    const Ball w(in.omega), ia(in.i_alpha), ib(in.i_beta), pa(in.psi_alpha), pb(in.psi_beta);
    const Ball d = w - Ball(in.omega_hat);
    const Ball tau = ib * pa - ia * pb;
    w_next = w + coefficient(g, "c1") * tau - coefficient(g, "T_over_J") * Ball(in.TL_hat) + coefficient(g, "l1") * d;
    tl_next = Ball(in.TL_hat) + coefficient(g, "l2") * d;
    angle = coefficient(g, "npT") * w;
    qa = coefficient(g, "a") * pa + coefficient(g, "m_i") * ia;
    qb = coefficient(g, "a") * pb + coefficient(g, "m_i") * ib;
  }
  return enclose_adaptively(opt, [&] {
    Attempt a;
    const Rotated psi = rotate(angle, qa, qb);
    a.scalar("omega_hat", w_next);
    a.scalar("TL_hat", tl_next);
    a.pair("psi_hat", psi.a, psi.b);
    return a;
  });
}

EnclosedStep enclose_motor_discrete(const DeployedCoefficients& g, const MotorInput& in, const EncloseOptions& opt) {
  Ball omega_next, angle, qa, qb, ia_next, ib_next, theta_next;
  {
    const PrecisionScope exact(ARF_PREC_EXACT);
    const Ball w(in.omega), ia(in.i_alpha), ib(in.i_beta), pa(in.psi_alpha), pb(in.psi_beta), load(in.TL);
    const Ball tau = ib * pa - ia * pb;
    omega_next = w + coefficient(g, "c1") * tau - coefficient(g, "T_over_J") * load;
    const Ball dtheta = coefficient(g, "T_s") * w + coefficient(g, "c_theta") * tau - coefficient(g, "c_load_theta") * load;
    angle = coefficient(g, "np") * dtheta;
    qa = coefficient(g, "a") * pa + coefficient(g, "m_i") * ia;
    qb = coefficient(g, "a") * pb + coefficient(g, "m_i") * ib;
    // [P2 (4)] current, Euler: i+ = phi_ii i + phi_ipsi Psi - phi_wpsi omega J Psi + (T/sigma) u.
    const Ball w_psi = coefficient(g, "phi_wpsi") * w;
    ia_next = coefficient(g, "phi_ii") * ia + coefficient(g, "phi_ipsi") * pa + w_psi * pb +
              coefficient(g, "T_over_sigma") * Ball(in.u_alpha);
    ib_next = coefficient(g, "phi_ii") * ib + coefficient(g, "phi_ipsi") * pb - w_psi * pa +
              coefficient(g, "T_over_sigma") * Ball(in.u_beta);
    theta_next = Ball(in.theta) + dtheta;
  }
  return enclose_adaptively(opt, [&] {
    Attempt a;
    const Rotated psi = rotate(angle, qa, qb);
    a.scalar("omega", omega_next);
    a.scalar("psi_alpha", psi.a);
    a.scalar("psi_beta", psi.b);
    a.scalar("i_alpha", ia_next);
    a.scalar("i_beta", ib_next);
    a.scalar("theta", theta_next);
    return a;
  });
}

}  // namespace imsmc::oracle::rigorous
