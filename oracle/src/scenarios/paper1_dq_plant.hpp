// Private to the scenarios room: the paper-1 drive of plant "dq_pi" (docs/scenarios.md).
#ifndef IMSMC_ORACLE_SRC_SCENARIOS_PAPER1_DQ_PLANT_HPP
#define IMSMC_ORACLE_SRC_SCENARIOS_PAPER1_DQ_PLANT_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/motor_paper1.hpp"

namespace imsmc::oracle::scenario_loops {

/// The paper-1 drive of plant "dq_pi" (scenarios.hpp): model (1) + PI current loops, RK4.
class Paper1DqPlant {
 public:
  using Drive = reference::DriveState1<double>;

  Paper1DqPlant(const ScenarioConfig& c, double Ts)
      : motor_(read_motor<double>(c.motor, "scenario.motor")),
        psi_ref_(c.psi_r_ref),
        gains_(reference::paper1_current_loop_gains(motor_, c.current_loop_omega_c)),
        TL_(c.load_torque) {
    const double n = std::round(Ts / c.plant_dt);
    if (!(n >= 1.0) || n > 1e6) throw InputError("out_of_range", "scenario.plant_dt", "Ts / plant_dt must be in [1, 1e6]");
    substeps_ = static_cast<std::size_t>(n);
    h_ = Ts / n;
    // Pre-magnetised steady state for i_qs* = 0 ([P1 defaults]). The d loop is then at rest:
    // with the feed-forward, di_ds/dt = -gamma' i_ds + wc e_d + gamma' wc xi_d, zero for e_d = 0 and
    // xi_d = i_ds*/wc.
    const double ids = psi_ref_ / motor_.M;
    x_.motor = {psi_ref_, 0.0, ids, 0.0, c.x0[1], c.x0[0] + c.position_step};
    x_.xi_d = ids / gains_.omega_c;
    x_.xi_q = 0.0;
  }

  const Drive& state() const { return x_; }
  const reference::MotorParams<double>& motor() const { return motor_; }
  const reference::CurrentLoopGains<double>& gains() const { return gains_; }
  double h() const { return h_; }
  std::size_t substeps() const { return substeps_; }
  double max_flux_deviation() const { return max_flux_dev_; }  ///< max over all RK4 nodes of |psi - psi_r*| (the held psi_r*) [Wb]
  double max_abs_psi_qr() const { return max_psi_qr_; }
  double min_psi_dr() const { return min_psi_dr_; }
  double max_psi_dr() const { return max_psi_dr_; }
  double flux_reference() const { return psi_ref_; }  ///< the psi_r* of refs() and advance() [Wb]
  /// Field weakening: psi_r* [Wb] (> 0) for the following refs(), voltage() and advance().
  void set_flux_reference(double psi) { psi_ref_ = psi; }

  reference::FocReferences<double> refs(double i_qs_ref) const {
    return reference::foc_references_from_current(motor_, psi_ref_, i_qs_ref);
  }
  reference::VoltageDq<double> voltage(double i_qs_ref) const {
    return reference::paper1_current_loop_voltage(motor_, gains_, x_, refs(i_qs_ref));
  }
  double torque() const { return reference::paper1_torque(motor_, x_.motor); }

  /// Advances one controller period with i_qs* = u held (classical RK4, substeps of h).
  void advance(double u) {
    const auto r = refs(u);
    auto f = [&](const Drive& x) { return reference::paper1_drive_rhs(motor_, gains_, x, r, TL_); };
    for (std::size_t j = 0; j < substeps_; ++j) {
      const Drive k1 = f(x_);
      const Drive k2 = f(axpy(x_, 0.5 * h_, k1));
      const Drive k3 = f(axpy(x_, 0.5 * h_, k2));
      const Drive k4 = f(axpy(x_, h_, k3));
      x_ = combine(x_, h_ / 6.0, k1, k2, k3, k4);
      track();
    }
    if (!std::isfinite(x_.motor.omega_m) || !std::isfinite(x_.motor.i_qs) || !std::isfinite(x_.motor.psi_dr)) {
      throw NumericalError("paper 1 dq plant state not finite");
    }
  }

 private:
  static Drive axpy(const Drive& x, double a, const Drive& d) {
    Drive y;
    y.motor = {x.motor.psi_dr + a * d.motor.psi_dr, x.motor.psi_qr + a * d.motor.psi_qr, x.motor.i_ds + a * d.motor.i_ds,
               x.motor.i_qs + a * d.motor.i_qs,     x.motor.omega_m + a * d.motor.omega_m,
               x.motor.theta_m + a * d.motor.theta_m};
    y.xi_d = x.xi_d + a * d.xi_d;
    y.xi_q = x.xi_q + a * d.xi_q;
    return y;
  }
  static double rk4(double x, double a, double k1, double k2, double k3, double k4) {
    return x + a * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  static Drive combine(const Drive& x, double a, const Drive& k1, const Drive& k2, const Drive& k3, const Drive& k4) {
    Drive y;
    y.motor.psi_dr = rk4(x.motor.psi_dr, a, k1.motor.psi_dr, k2.motor.psi_dr, k3.motor.psi_dr, k4.motor.psi_dr);
    y.motor.psi_qr = rk4(x.motor.psi_qr, a, k1.motor.psi_qr, k2.motor.psi_qr, k3.motor.psi_qr, k4.motor.psi_qr);
    y.motor.i_ds = rk4(x.motor.i_ds, a, k1.motor.i_ds, k2.motor.i_ds, k3.motor.i_ds, k4.motor.i_ds);
    y.motor.i_qs = rk4(x.motor.i_qs, a, k1.motor.i_qs, k2.motor.i_qs, k3.motor.i_qs, k4.motor.i_qs);
    y.motor.omega_m = rk4(x.motor.omega_m, a, k1.motor.omega_m, k2.motor.omega_m, k3.motor.omega_m, k4.motor.omega_m);
    y.motor.theta_m = rk4(x.motor.theta_m, a, k1.motor.theta_m, k2.motor.theta_m, k3.motor.theta_m, k4.motor.theta_m);
    y.xi_d = rk4(x.xi_d, a, k1.xi_d, k2.xi_d, k3.xi_d, k4.xi_d);
    y.xi_q = rk4(x.xi_q, a, k1.xi_q, k2.xi_q, k3.xi_q, k4.xi_q);
    return y;
  }
  void track() {
    const double dev = std::hypot(x_.motor.psi_dr - psi_ref_, x_.motor.psi_qr);
    max_flux_dev_ = std::max(max_flux_dev_, dev);
    max_psi_qr_ = std::max(max_psi_qr_, std::abs(x_.motor.psi_qr));
    min_psi_dr_ = std::min(min_psi_dr_, x_.motor.psi_dr);
    max_psi_dr_ = std::max(max_psi_dr_, x_.motor.psi_dr);
  }

  reference::MotorParams<double> motor_;
  double psi_ref_;
  reference::CurrentLoopGains<double> gains_;
  double TL_;
  std::size_t substeps_ = 1;
  double h_ = 0.0;
  Drive x_{};
  double max_flux_dev_ = 0.0, max_psi_qr_ = 0.0;
  double min_psi_dr_ = std::numeric_limits<double>::infinity(), max_psi_dr_ = -std::numeric_limits<double>::infinity();
};

}  // namespace imsmc::oracle::scenario_loops

#endif  // IMSMC_ORACLE_SRC_SCENARIOS_PAPER1_DQ_PLANT_HPP
