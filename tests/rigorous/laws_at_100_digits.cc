// The block controller at 100 digits (see laws_at_100_digits.hpp), written with 2-vectors:
// W(p) v = (p_a v_1 - p_b v_0, p_a v_0 + p_b v_1) and R(t) q the rotation by t.
#include "laws_at_100_digits.hpp"

namespace imsmc::test::rigorous {
namespace {

using V2 = std::array<Mp, 2>;

V2 rotation(const Mp& t, const V2& q) { return {cos(t) * q[0] - sin(t) * q[1], sin(t) * q[0] + cos(t) * q[1]}; }
Mp norm2(const V2& v) { return v[0] * v[0] + v[1] * v[1]; }

/// x2d = (1/|p|^2) W(p) (v0/c1, v1/c2) with v the speed and flux errors ([P2 step 8] to [P2 step 13]).
V2 desired(const MpCoefficients& c, const V2& p, const Mp& p2, const Mp& w, const Mp& load, const Mp& i2,
           const Mp& wr_now, const Mp& wr_next, const Mp& pr_now, const Mp& pr_next) {
  const Mp e_speed = c("k1") * (w - wr_now) - (w - load - wr_next);
  const Mp e_flux = c("k2") * (p2 - pr_now) - (c("a2") * p2 + c("m2") * i2 - pr_next);
  const Mp y0 = e_speed * c("inv_c1"), y1 = e_flux * c("inv_c2");
  return {(p[0] * y1 - p[1] * y0) / p2, (p[0] * y0 + p[1] * y1) / p2};
}

}  // namespace

MpStep mp_block(const MpCoefficients& c, const oracle::rigorous::BlockInput& in) {
  const V2 p{Mp(in.psi_alpha), Mp(in.psi_beta)}, i{Mp(in.i_alpha), Mp(in.i_beta)};
  const Mp w = in.omega, TL = in.TL, imh = in.Im_hat;
  const Mp i2 = norm2(i);
  const Mp imh1 = imh + c("g") * (sqrt(i2) - imh);
  const Mp torque = i[1] * p[0] - i[0] * p[1];
  const Mp load = c("T_over_J") * TL;
  const Mp w1 = w + c("c1") * torque - load;
  const Mp angle = c.observer_mode() ? Mp(c("npT") * w)
                                     : Mp(c("np") * (c("T_s") * w + c("c_theta") * torque - c("c_load_theta") * TL));
  const V2 q{c("a") * p[0] + c("m_i") * i[0], c("a") * p[1] + c("m_i") * i[1]};
  const V2 p1 = rotation(angle, q);
  const Mp psi = norm2(p), psi1 = norm2(q);
  MpStep r;
  const bool flux_ok = psi >= c("psi2_min") && psi1 >= c("psi2_min");
  r.decisions["flux_too_small"] = !flux_ok;
  if (!flux_ok) {
    for (const char* k : {"u[0]", "u[1]", "u_eq[0]", "u_eq[1]", "S[0]", "S[1]"}) r.values[k] = 0;
    r.values["Im_hat_next"] = imh;
    r.decisions["saturated"] = false;
    return r;
  }
  const V2 x2d = desired(c, p, psi, w, load, i2, in.omega_r[0], in.omega_r[1], in.psi_r[0], in.psi_r[1]);
  const V2 x2d1 = desired(c, p1, psi1, w1, load, imh1 * imh1, in.omega_r[1], in.omega_r[2], in.psi_r[1], in.psi_r[2]);
  const Mp cross = c("phi_wpsi") * w;
  const V2 phi{c("phi_ii") * i[0] + c("phi_ipsi") * p[0] + cross * p[1],
               c("phi_ii") * i[1] + c("phi_ipsi") * p[1] - cross * p[0]};
  const V2 ueq{c("sigma_over_T") * (x2d1[0] - phi[0]), c("sigma_over_T") * (x2d1[1] - phi[1])};
  const Mp n2 = norm2(ueq);
  const bool saturated = n2 > c("u0_sq");
  const Mp scale = saturated ? Mp(c("u0") / sqrt(n2)) : Mp(1);
  r.values["u[0]"] = ueq[0] * scale;
  r.values["u[1]"] = ueq[1] * scale;
  r.values["u_eq[0]"] = ueq[0];
  r.values["u_eq[1]"] = ueq[1];
  r.values["S[0]"] = x2d[0] - i[0];
  r.values["S[1]"] = x2d[1] - i[1];
  r.values["Im_hat_next"] = imh1;
  r.decisions["saturated"] = saturated;
  r.margins["saturated"] = n2 - c("u0_sq");
  return r;
}

}  // namespace imsmc::test::rigorous
