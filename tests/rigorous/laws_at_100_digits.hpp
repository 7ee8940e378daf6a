// The deployed laws evaluated independently of Arb: MPFR at 100 decimal digits (boost
// mpfr_float_100), from the same deployed coefficients (exact doubles), in the order the
// production cores write them down. Each value carries a relative rounding error below
// ~1e-98 per operation; the tests' tolerance derivation is in enclosure_property_test.cc.
#ifndef IMSMC_TESTS_RIGOROUS_LAWS_AT_100_DIGITS_HPP
#define IMSMC_TESTS_RIGOROUS_LAWS_AT_100_DIGITS_HPP

#include <boost/multiprecision/mpfr.hpp>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "imsmc/oracle/rigorous/enclosure.hpp"

namespace imsmc::test::rigorous {

using Mp = boost::multiprecision::mpfr_float_100;

/// Named outputs (vector outputs as name[0], name[1]) and decisions (0/1) of one step, plus
/// the decision margins (the quantity whose sign decides: > 0 means true).
struct MpStep {
  std::map<std::string, Mp> values;
  std::map<std::string, bool> decisions;
  std::map<std::string, Mp> margins;
};

class MpCoefficients {
 public:
  explicit MpCoefficients(const oracle::rigorous::DeployedCoefficients& g) : g_(g) {}
  Mp operator()(const char* name, std::size_t k = 0) const { return Mp(g_.at(name, k)); }
  std::size_t n() const { return g_.n; }
  bool hysteresis() const { return g_.hysteresis; }
  bool observer_mode() const { return g_.observer_mode; }

 private:
  const oracle::rigorous::DeployedCoefficients& g_;
};

/// [P1 (47)], [P1 (38)], [P1 (39)]: s, delta and the region quantities of a state.
inline MpStep mp_sector(const MpCoefficients& c, const std::vector<double>& x, bool discrete, int sigma_prev) {
  const char* Sn = discrete ? "S_d" : "S";
  const char* Dn = discrete ? "Delta_d" : "Delta";
  const std::size_t n = c.n();
  Mp s = 0, lin = 0, quad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    s += c(Sn, i) * x[i];
    lin += c(discrete ? "F" : "G", i) * x[i];
    for (std::size_t j = 0; j < n; ++j) {
      // upper triangle mirrored: the cores read Delta_ij for i <= j only
      quad += (i <= j ? c(Dn, i * n + j) : c(Dn, j * n + i)) * x[i] * x[j];
    }
  }
  const Mp delta = quad > 0 ? Mp(sqrt(quad)) : Mp(0);
  MpStep r;
  r.values["s"] = s;
  r.values["delta"] = delta;
  const Mp outside = abs(s) - delta, not_inner = abs(s) - c("alpha") * delta;
  bool on = false;
  if (discrete) {
    r.decisions["in_sector"] = outside <= 0;
    r.margins["in_sector"] = -outside;
    on = outside > 0 || (c.hysteresis() && not_inner > 0 && sigma_prev != 0);
    if (c.hysteresis()) r.decisions["sigma"] = on;
    const Mp kd = c("kd_over_abs_sg") * delta;
    r.values["u"] = on ? Mp(-(lin + (s > 0 ? kd : Mp(-kd)))) : Mp(0);
  } else {
    on = outside > 0 ? true : (not_inner <= 0 ? false : sigma_prev != 0);
    r.decisions["sigma"] = on;
    r.values["u"] = on ? Mp(-lin) : Mp(0);
  }
  return r;
}

/// [P2 (15)]: the observer's next estimates; in = {omega, i_a, i_b, omega_hat, TL_hat, psi_a, psi_b}.
inline MpStep mp_observer(const MpCoefficients& c, const oracle::rigorous::ObserverInput& in) {
  const Mp innovation = Mp(in.omega) - in.omega_hat;
  const Mp torque = Mp(in.i_beta) * in.psi_alpha - Mp(in.i_alpha) * in.psi_beta;
  const Mp th = c("npT") * in.omega;
  const Mp fa = c("a") * in.psi_alpha + c("m_i") * in.i_alpha, fb = c("a") * in.psi_beta + c("m_i") * in.i_beta;
  MpStep r;
  r.values["omega_hat"] = Mp(in.omega) + c("c1") * torque - c("T_over_J") * in.TL_hat + c("l1") * innovation;
  r.values["TL_hat"] = Mp(in.TL_hat) + c("l2") * innovation;
  r.values["psi_hat[0]"] = cos(th) * fa - sin(th) * fb;
  r.values["psi_hat[1]"] = sin(th) * fa + cos(th) * fb;
  return r;
}

/// [P2 (4)]: the next motor state.
inline MpStep mp_motor(const MpCoefficients& c, const oracle::rigorous::MotorInput& in) {
  const Mp torque = Mp(in.i_beta) * in.psi_alpha - Mp(in.i_alpha) * in.psi_beta;
  const Mp step_angle = c("T_s") * in.omega + c("c_theta") * torque - c("c_load_theta") * in.TL;
  const Mp th = c("np") * step_angle;
  const Mp fa = c("a") * in.psi_alpha + c("m_i") * in.i_alpha, fb = c("a") * in.psi_beta + c("m_i") * in.i_beta;
  const Mp cross = c("phi_wpsi") * in.omega;
  MpStep r;
  r.values["omega"] = Mp(in.omega) + c("c1") * torque - c("T_over_J") * in.TL;
  r.values["psi_alpha"] = cos(th) * fa - sin(th) * fb;
  r.values["psi_beta"] = sin(th) * fa + cos(th) * fb;
  r.values["i_alpha"] = c("phi_ii") * in.i_alpha + c("phi_ipsi") * in.psi_alpha + cross * in.psi_beta +
                        c("T_over_sigma") * in.u_alpha;
  r.values["i_beta"] = c("phi_ii") * in.i_beta + c("phi_ipsi") * in.psi_beta - cross * in.psi_alpha +
                       c("T_over_sigma") * in.u_beta;
  r.values["theta"] = Mp(in.theta) + step_angle;
  return r;
}

/// [P2 steps]: the block controller (flux guard, saturation) from its input.
MpStep mp_block(const MpCoefficients& c, const oracle::rigorous::BlockInput& in);

}  // namespace imsmc::test::rigorous

#endif  // IMSMC_TESTS_RIGOROUS_LAWS_AT_100_DIGITS_HPP
