// The closed loops of the papers' scenarios (see scenarios.hpp for plants and controllers).
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <random>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/production.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/events.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/motor_paper1.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/observers.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

using reference::Mat;
using reference::Vec;
using RowVec2 = reference::RowVec<double>;

const GainsRecord& find_record(const std::vector<GainsRecord>& records, const std::string& core) {
  for (const auto& r : records) {
    if (r.core == core) return r;
  }
  throw NumericalError("deployment records lack core " + core);
}

void check_status(production::Status st, double t) {
  if (st != production::Status::kOk && st != production::Status::kSaturated) {
    throw NumericalError(std::string("production core fault ") + production::to_string(st) + " at t = " +
                         std::to_string(t) + " s");
  }
}

/// A value as the controller under `impl` saw it (the float cores round their double inputs
/// once): the columns `imsmc check` reads carry these, so that a trace replays exactly.
double as_seen(Impl impl, double v) { return impl == Impl::kFloat ? static_cast<double>(static_cast<float>(v)) : v; }

/// The columns of a trace that `imsmc check` reads (bare names, no units), appended after the
/// plotted columns: paper 1 k, x1, x2, [sigma_prev, sigma (already there)], u.
void add_paper1_check_columns(ScenarioTrace& tr, bool continuous) {
  for (const char* c : {"k", "x1", "x2", "u"}) tr.columns.push_back(c);
  if (continuous) tr.columns.push_back("sigma_prev");
}

void add_paper1_check_values(std::vector<double>& row, Impl impl, std::size_t k, const Vec<double>& x, double u,
                             bool continuous, int sigma_prev) {
  for (double v : {static_cast<double>(k), as_seen(impl, x(0)), as_seen(impl, x(1)), u}) row.push_back(v);
  if (continuous) row.push_back(sigma_prev);
}

/// Samples covering [0, duration): round(duration / period).
std::size_t sample_count(double duration, double period, const std::string& field) {
  const double n = std::round(duration / period);
  if (!(n >= 1.0) || n > 5e6) throw InputError("out_of_range", field, "duration / period must be in [1, 5e6]");
  return static_cast<std::size_t>(n);
}

/// Slopes m of the lines x2 = m x1 where (S x)^2 = c^2 x^T Delta x (sector boundaries in the
/// phase plane): (S1 + S2 m)^2 - c^2 (D11 + 2 D12 m + D22 m^2) = 0.
std::vector<double> boundary_slopes(const RowVec2& S, const Mat<double>& D, double c) {
  const double qa = S(0, 1) * S(0, 1) - c * c * D(1, 1);
  const double qb = 2.0 * (S(0, 0) * S(0, 1) - c * c * D(0, 1));
  const double qc = S(0, 0) * S(0, 0) - c * c * D(0, 0);
  const double disc = qb * qb - 4.0 * qa * qc;
  if (!(disc >= 0.0) || qa == 0.0) return {};
  const double r = std::sqrt(disc);
  return {(-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)};
}

// ------------------------------------------------------------------------------------------
// Paper 1
// ------------------------------------------------------------------------------------------

struct Paper1Sample {
  double u, s, delta;
  int sigma;
  int region;  // 0 inner, 1 outer, 2 outside
  bool in_sector;
};

/// The reference PR-sector laws at scalar R on a design computed at R from the spec: the double
/// plant state is converted exactly to R, the outputs are rounded once to double. For R = double
/// this is the plain reference controller.
template <typename R>
std::function<Paper1Sample(const Vec<double>&)> reference_paper1_controller(const Json& spec, bool continuous,
                                                                            const std::string& field) {
  auto sigma_prev = std::make_shared<int>(0);
  auto to_r = [](const Vec<double>& x) {
    Vec<R> xr(2);
    xr << R(x(0)), R(x(1));
    return xr;
  };
  if (continuous) {
    auto d = std::make_shared<reference::ContinuousSectorDesign<R>>(
        reference::design_continuous_sector(read_continuous_sector_spec<R>(spec, field)));
    return [d, sigma_prev, to_r](const Vec<double>& x) {
      const auto o = reference::pr_sector_continuous_step(*d, to_r(x), *sigma_prev);
      *sigma_prev = o.sigma;
      return Paper1Sample{static_cast<double>(o.u), static_cast<double>(o.s), static_cast<double>(o.delta),
                          o.sigma, static_cast<int>(o.region), o.region != reference::SectorRegion::kOutside};
    };
  }
  auto d = std::make_shared<reference::DiscreteSectorDesign<R>>(
      reference::design_discrete_sector(read_discrete_sector_spec<R>(spec, field)));
  return [d, sigma_prev, to_r](const Vec<double>& x) {
    const auto o = reference::pr_sector_discrete_step(*d, to_r(x), *sigma_prev);
    *sigma_prev = o.sigma;
    return Paper1Sample{static_cast<double>(o.u), static_cast<double>(o.s), static_cast<double>(o.delta), o.sigma,
                        o.in_sector ? 0 : 2, o.in_sector};
  };
}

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
  double max_flux_deviation() const { return max_flux_dev_; }  ///< max over all RK4 nodes of |psi - psi_r*| [Wb]
  double max_abs_psi_qr() const { return max_psi_qr_; }
  double min_psi_dr() const { return min_psi_dr_; }
  double max_psi_dr() const { return max_psi_dr_; }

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

Json paper1_metrics(const ScenarioTrace& tr, double step, double duration) {
  const auto t = tr.values("t [s]");
  const auto x1 = tr.values("x1 [rad]");
  const auto u = tr.values("u [A]");
  const auto sigma = tr.values("sigma");
  const auto L = tr.values("L [-]");
  const double band = 0.02 * std::abs(step);
  double settling = 0.0;
  bool settled = false;
  for (std::size_t k = x1.size(); k-- > 0;) {
    if (std::abs(x1[k]) > band) {
      settling = k + 1 < t.size() ? t[k + 1] : duration;
      settled = k + 1 < t.size();
      break;
    }
    if (k == 0) settled = true;
  }
  double max_u = 0.0, max_L_increase = 0.0;
  std::size_t active = 0, switches = 0, zero_u_intervals = 0;
  bool in_zero = false;
  double min_switch_gap = std::numeric_limits<double>::infinity(), last_switch = -1.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    max_u = std::max(max_u, std::abs(u[k]));
    if (sigma[k] != 0.0) ++active;
    const int prev = k == 0 ? 0 : static_cast<int>(sigma[k - 1]);
    if (static_cast<int>(sigma[k]) != prev) {
      ++switches;
      if (last_switch >= 0.0) min_switch_gap = std::min(min_switch_gap, t[k] - last_switch);
      last_switch = t[k];
    }
    if (u[k] == 0.0 && !in_zero) ++zero_u_intervals;
    in_zero = u[k] == 0.0;
    if (k > 0) max_L_increase = std::max(max_L_increase, (L[k] - L[k - 1]) / L[0]);
  }
  Json m;
  m["step_rad"] = step;
  m["settling_time_2pct_s"] = settled ? Json(settling) : Json(nullptr);
  m["final_abs_x1_rad"] = std::abs(x1.back());
  m["final_abs_x1_over_step"] = std::abs(x1.back()) / std::abs(step);
  m["max_abs_u_A"] = max_u;
  m["active_samples"] = active;
  m["samples"] = t.size();
  m["sigma_switches"] = switches;
  m["min_time_between_switches_s"] = std::isfinite(min_switch_gap) ? Json(min_switch_gap) : Json(nullptr);
  m["zero_u_intervals"] = zero_u_intervals;
  m["max_relative_L_increase"] = max_L_increase;
  m["L_non_increasing"] = max_L_increase <= 0.0;
  return m;
}

ScenarioResult run_paper1(const ScenarioConfig& c, Impl impl, unsigned digits) {
  const bool continuous = c.kind == ScenarioKind::kPaper1Continuous;
  const std::string sp = "scenario.spec";
  Mat<double> A, B, P, Delta;
  RowVec2 S;
  double Ts = c.Ts;
  Json design_json;
  std::vector<double> outer, inner;
  std::optional<reference::ContinuousSectorDesign<double>> cdesign;
  std::optional<reference::DiscreteSectorDesign<double>> ddesign;
  if (continuous) {
    cdesign = reference::design_continuous_sector(read_continuous_sector_spec<double>(c.spec, sp));
    A = cdesign->spec.A;
    B = cdesign->spec.B;
    P = cdesign->P;
    S = cdesign->S;
    Delta = cdesign->Delta;
    design_json = {{"law", "pr_sector_continuous"}, {"SB", cdesign->SB},      {"K0", cdesign->K0},
                   {"K_min", cdesign->K_min},       {"K", cdesign->spec.K}, {"K_ok", cdesign->K_ok},
                   {"alpha", cdesign->spec.alpha},  {"r", cdesign->spec.r}, {"S", {S(0, 0), S(0, 1)}}};
    outer = boundary_slopes(S, Delta, 1.0);
    inner = boundary_slopes(S, Delta, cdesign->spec.alpha);
  } else {
    ddesign = reference::design_discrete_sector(read_discrete_sector_spec<double>(c.spec, sp));
    A = ddesign->spec.A;
    B = ddesign->spec.B;
    P = ddesign->P;
    S = ddesign->S;
    Delta = ddesign->Delta;
    Ts = ddesign->spec.Ts;
    design_json = {{"law", "pr_sector_discrete"}, {"SGamma", ddesign->SGamma}, {"Kd", ddesign->spec.Kd},
                   {"r", ddesign->spec.r},         {"Ts", Ts},                  {"S", {S(0, 0), S(0, 1)}}};
    outer = boundary_slopes(S, Delta, 1.0);
  }
  if (A.rows() != 2) throw InputError("bad_dimension", sp + ".A", "paper 1 scenarios need the 2nd-order model (6)");
  // Exact ZOH flow of the design model over one controller period (plant).
  const auto z = reference::zoh<double>(A, B, Ts);
  const std::size_t n_samples = sample_count(c.duration, Ts, "scenario.duration");

  // Production cores (only for impl double/float).
  std::vector<GainsRecord> records;
  if (impl == Impl::kDouble || impl == Impl::kFloat) {
    reference::ScopedDigits scoped(digits);
    records = deployment_records(c.spec, "");
  }
  std::function<Paper1Sample(const Vec<double>&)> controller;
  if (impl == Impl::kReference) {
    controller = reference_paper1_controller<double>(c.spec, continuous, sp);
  } else if (impl == Impl::kReferenceFloat128) {
    controller = reference_paper1_controller<reference::Float128>(c.spec, continuous, sp);
  } else if (impl == Impl::kReferenceMpDyn) {
    controller = reference_paper1_controller<reference::MpDyn>(c.spec, continuous, sp);
  } else {
    auto make = [&]<typename F>(F) {
      if (continuous) {
        auto core = std::make_shared<production::PrSectorContinuous<F, 2>>(
            continuous_sector_gains<F, 2>(find_record(records, "pr_sector_continuous")));
        controller = [core](const Vec<double>& x) {
          const auto o = core->step({static_cast<F>(x(0)), static_cast<F>(x(1))});
          check_status(o.status, 0.0);
          return Paper1Sample{double(o.u), double(o.s), double(o.delta), o.sigma ? 1 : 0,
                              static_cast<int>(o.region), o.region != production::SectorRegion::kOutside};
        };
      } else {
        auto core = std::make_shared<production::PrSectorDiscrete<F, 2>>(
            discrete_sector_gains<F, 2>(find_record(records, "pr_sector_discrete")));
        controller = [core](const Vec<double>& x) {
          const auto o = core->step({static_cast<F>(x(0)), static_cast<F>(x(1))});
          check_status(o.status, 0.0);
          return Paper1Sample{double(o.u), double(o.s), double(o.delta), o.active ? 1 : 0,
                              o.in_sector ? 0 : 2, o.in_sector};
        };
      }
    };
    if (impl == Impl::kDouble) make(double{});
    else make(float{});
  }

  ScenarioResult res;
  res.trace.columns = {"t [s]",     "theta [rad]", "x1 [rad]",   "x2 [rad/s]", "u [A]", "s [-]",
                       "delta [-]", "sigma",       "region",     "in_sector",  "L [-]"};
  Vec<double> x(2);
  x << c.x0[0], c.x0[1];
  const bool event_located = continuous && c.evaluation == "event_located";
  std::size_t events = 0;
  if (event_located) {
    if (impl != Impl::kReference) {
      throw InputError("invalid_value", "scenario.evaluation", "event_located needs --impl reference");
    }
    // The law evaluated continuously ([P1 (38)]): mode sigma in {0, 1}; flows are exact
    // matrix exponentials of A (sigma = 0) and of the closed loop A - B G, G = (S A + K S)/SB
    // (sigma = 1, ds/dt = -K s); guards |s| - delta (switch on) and |s| - alpha delta (switch off).
    const Mat<double> G = (S * A + cdesign->spec.K * S) / cdesign->SB;
    const Mat<double> Acl = A - B * G;
    const double alpha = cdesign->spec.alpha;
    reference::HybridSystem<double> sys;
    sys.flow = [&](const Vec<double>& x0, int mode, const double&, const double& dt) -> Vec<double> {
      return reference::expm<double>((mode == 0 ? A : Acl) * dt) * x0;
    };
    sys.guard = [&](const Vec<double>& xx, int mode, const double&) {
      const double sv = (S * xx)(0, 0), dv = std::sqrt((xx.transpose() * Delta * xx)(0, 0));
      return std::abs(sv) - (mode == 0 ? 1.0 : alpha) * dv;
    };
    sys.reset = [](Vec<double>&, int& mode, const double&) { mode = 1 - mode; };
    reference::HybridOptions<double> opts;
    opts.max_step = Ts / 10.0;
    // sigma(0-) = 0: on at t = 0 iff |s0| > delta0 ([P1 (38)] convention).
    const double s0 = (S * x)(0, 0), d0 = std::sqrt((x.transpose() * Delta * x)(0, 0));
    int mode = std::abs(s0) > d0 ? 1 : 0;
    int event_sigma_prev = 0;
    for (std::size_t k = 0; k < n_samples; ++k) {
      const double t = static_cast<double>(k) * Ts;
      const double sv = (S * x)(0, 0), dv = std::sqrt((x.transpose() * Delta * x)(0, 0));
      const double u = mode == 1 ? -(G * x)(0, 0) : 0.0;
      const int region = std::abs(sv) <= alpha * dv ? 0 : std::abs(sv) <= dv ? 1 : 2;
      const double L = (x.transpose() * P * x)(0, 0);
      res.trace.rows.push_back({t, x(0) + c.position_step, x(0), x(1), u, sv, dv, double(mode), double(region),
                                region != 2 ? 1.0 : 0.0, L});
      add_paper1_check_values(res.trace.rows.back(), impl, k, x, u, continuous, event_sigma_prev);
      event_sigma_prev = mode;
      const auto h = reference::integrate_hybrid(sys, x, mode, t, t + Ts, opts);
      x = h.x;
      mode = h.mode;
      events += h.events.size();
    }
  }
  const bool dq = c.plant == "dq_pi";
  if (dq && event_located) throw InputError("invalid_value", "scenario.evaluation", "plant dq_pi needs evaluation \"sampled\"");
  std::optional<Paper1DqPlant> drive;
  if (dq) {
    drive.emplace(c, Ts);
    for (const char* col : {"psi_dr [Wb]", "psi_qr [Wb]", "psi_norm [Wb]", "i_ds [A]", "i_qs [A]", "i_ds_ref [A]",
                            "i_qs_ref [A]", "T_e [N m]", "omega_m [rad/s]", "v_ds [V]", "v_qs [V]"}) {
      res.trace.columns.push_back(col);
    }
  }
  add_paper1_check_columns(res.trace, continuous);
  int sigma_prev = 0;  // the continuous law's hysteresis state before sample k
  double max_sample_current_error = 0.0, max_torque_error = 0.0;
  for (std::size_t k = 0; k < (event_located ? 0 : n_samples); ++k) {
    const double t = static_cast<double>(k) * Ts;
    if (dq) x << drive->state().motor.theta_m - c.position_step, drive->state().motor.omega_m;
    const Paper1Sample o = controller(x);
    const double L = (x.transpose() * P * x)(0, 0);
    res.trace.rows.push_back({t, x(0) + c.position_step, x(0), x(1), o.u, o.s, o.delta, double(o.sigma),
                              double(o.region), o.in_sector ? 1.0 : 0.0, L});
    if (dq) {
      // The dq columns at t_k: the state before the new reference acts, and the PI voltages for
      // the new reference u_k (the loop's output at t_k+).
      const auto& m = drive->state().motor;
      const auto refs = drive->refs(o.u);
      const auto v = drive->voltage(o.u);
      const double Te = drive->torque();
      auto& row = res.trace.rows.back();
      for (double value : {m.psi_dr, m.psi_qr, std::hypot(m.psi_dr, m.psi_qr), m.i_ds, m.i_qs, refs.i_ds, refs.i_qs, Te,
                           m.omega_m, v.v_ds, v.v_qs}) {
        row.push_back(value);
      }
      add_paper1_check_values(row, impl, k, x, o.u, continuous, sigma_prev);
      if (k > 0) {
        max_sample_current_error = std::max(max_sample_current_error, std::abs(m.i_qs - res.trace.rows[k - 1][4]));
        const double Kt = reference::paper1_torque_constant(drive->motor(), c.psi_r_ref);
        max_torque_error = std::max(max_torque_error, std::abs(Te - Kt * res.trace.rows[k - 1][4]));
      }
      drive->advance(o.u);
    } else {
      add_paper1_check_values(res.trace.rows.back(), impl, k, x, o.u, continuous, sigma_prev);
      x = z.Phi * x + z.Gamma * o.u;
    }
    sigma_prev = o.sigma;
    if (!std::isfinite(x(0)) || !std::isfinite(x(1))) throw NumericalError("paper 1 plant state not finite");
  }
  Json s;
  s["scenario"] = c.name;
  s["kind"] = scenario_kind_name(c.kind);
  s["impl"] = impl_name(impl);
  s["plant_model"] = c.plant;
  if (dq) {
    std::ostringstream dt;
    dt.precision(17);
    dt << drive->h();
    s["plant"] = "dq_pi: 5th-order dq model (1) with friction and synchronous-frame PI current loops ([P1 defaults]), "
                 "indirect field orientation, classical RK4 in double, dt = " + dt.str() + " s";
    const auto& mo = drive->motor();
    const double Kt = reference::paper1_torque_constant(mo, c.psi_r_ref);
    s["plant_details"] = {{"model", "dq_pi"},
                          {"scalar", "double"},
                          {"integrator", "RK4"},
                          {"dt_s", drive->h()},
                          {"substeps_per_sample", drive->substeps()},
                          {"psi_r_ref_Wb", c.psi_r_ref},
                          {"omega_c_rad_s", drive->gains().omega_c},
                          {"Kp_V_per_A", drive->gains().Kp},
                          {"Ki_V_per_A_s", drive->gains().Ki},
                          {"Kt_Nm_per_A", Kt},
                          {"motor_b_Kt_over_J", Kt / mo.J},
                          {"design_b", B(1, 0)},
                          {"motor_f_over_J", mo.f / mo.J},
                          {"design_minus_A22", -A(1, 1)},
                          {"load_torque_Nm", c.load_torque},
                          {"motor", c.motor}};
  } else {
    s["plant"] = event_located ? "design model (6), exact flow" : "design model (6), exact ZOH flow over each controller period";
  }
  s["controller_period_s"] = Ts;
  s["duration_s"] = c.duration;
  if (continuous) {
    if (event_located) {
      s["evaluation"] =
          "continuous law (39) evaluated continuously: exact flows per mode, switching events located by "
          "integrate_hybrid; the trace samples the continuous trajectory at Ts (u is NOT held)";
      s["events"] = events;
    } else {
      s["evaluation"] =
          "continuous law (39) sampled at Ts with ZOH (hysteresis sigma evaluated at the samples; "
          "event-located continuous evaluation not used)";
    }
    s["K_ok"] = cdesign->K_ok;
    if (!cdesign->K_ok) {
      s["warning"] = "K = " + std::to_string(cdesign->spec.K) + " does NOT meet the sufficient condition K > K_min = " +
                     std::to_string(cdesign->K_min) + " ([P1 (40)]); the scenario runs anyway";
    }
  }
  s["design"] = design_json;
  s["metrics"] = paper1_metrics(res.trace, c.position_step, c.duration);
  if (dq) {
    Json& m = s["metrics"];
    m["max_flux_deviation_Wb"] = drive->max_flux_deviation();  // max |psi - psi_r*| over every RK4 node
    m["min_psi_dr_Wb"] = drive->min_psi_dr();
    m["max_psi_dr_Wb"] = drive->max_psi_dr();
    m["max_abs_psi_qr_Wb"] = drive->max_abs_psi_qr();
    m["max_abs_i_qs_error_at_samples_A"] = max_sample_current_error;  // |i_qs(t_k) - i_qs*_{k-1}|
    m["max_abs_torque_error_at_samples_Nm"] = max_torque_error;       // |T_e(t_k) - Kt i_qs*_{k-1}|
  }
  res.summary = s;
  res.sector_slopes = outer;
  res.inner_sector_slopes = inner;
  return res;
}

// ------------------------------------------------------------------------------------------
// Paper 2
// ------------------------------------------------------------------------------------------

struct Paper2Refs {
  const ScenarioConfig& c;
  double omega_r(double t) const { return c.omega_r_amplitude * std::sin(c.omega_r_frequency * t); }
  double psi_r(double t) const { return c.psi_r_final * (1.0 - std::exp(-t / c.psi_r_tau)); }
  double load(double t) const {
    const double phase = std::fmod(t, c.load_period);
    return phase < 0.5 * c.load_period ? -c.load_amplitude : c.load_amplitude;
  }
};

/// N(0, 1) draws, reproducible across platforms up to libm's log/sqrt/cos/sin: std::mt19937_64
/// (its sequence is fixed by the C++ standard; std::normal_distribution is not), 53-bit uniforms
/// u = (floor(w / 2^11) + 1/2) 2^-53 in (0, 1), and the Box-Muller pair
/// sqrt(-2 ln u1) (cos 2 pi u2, sin 2 pi u2), used in that order.
class StandardNormalSource {
 public:
  explicit StandardNormalSource(unsigned long long seed) : gen_(seed) {}
  double next() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    have_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  double uniform() { return (static_cast<double>(gen_() >> 11) + 0.5) * 0x1p-53; }
  std::mt19937_64 gen_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

struct Paper2ControlOut {
  double u_alpha, u_beta, S_alpha, S_beta, Im_hat_next;
  bool saturated;
};

ScenarioResult run_paper2_open_loop(const ScenarioConfig& c) {
  const auto spec = read_block_control_spec<double>(c.spec, "scenario.spec");
  const double T = spec.T_s;
  const std::size_t n = sample_count(c.duration, T, "scenario.duration");
  reference::MotorState2<double> xc{0.0, c.psi0[0], c.psi0[1], 0.0, 0.0, 0.0};
  auto xd = xc;
  ScenarioResult res;
  res.trace.columns = {"t [s]",
                       "u_alpha [V]",
                       "u_beta [V]",
                       "omega_continuous [rad/s]",
                       "omega_discrete [rad/s]",
                       "omega_difference [rad/s]",
                       "psi2_continuous [Wb^2]",
                       "psi2_discrete [Wb^2]",
                       "i_alpha_continuous [A]",
                       "i_alpha_discrete [A]"};
  double max_diff = 0.0, max_omega = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double ph = 2.0 * std::numbers::pi * c.open_loop_frequency * t;
    const reference::Voltage2<double> u{c.open_loop_voltage * std::cos(ph), c.open_loop_voltage * std::sin(ph)};
    const double dw = xc.omega - xd.omega;
    max_diff = std::max(max_diff, std::abs(dw));
    max_omega = std::max(max_omega, std::abs(xc.omega));
    res.trace.rows.push_back({t, u.u_alpha, u.u_beta, xc.omega, xd.omega, dw,
                              xc.psi_alpha * xc.psi_alpha + xc.psi_beta * xc.psi_beta,
                              xd.psi_alpha * xd.psi_alpha + xd.psi_beta * xd.psi_beta, xc.i_alpha, xd.i_alpha});
    xc = reference::paper2_continuous_flow(spec.motor, T, xc, u, 0.0);
    xd = reference::paper2_discrete_step(spec.motor, T, xd, u, 0.0);
  }
  Json s;
  s["scenario"] = c.name;
  s["kind"] = scenario_kind_name(c.kind);
  s["impl"] = "reference";
  s["plant"] = "continuous alpha-beta model (exact Taylor flow, double) vs discrete model (4) with c1 = (mu/alpha)(1-a)";
  s["inputs"] = {{"voltage_amplitude_V", c.open_loop_voltage}, {"frequency_Hz", c.open_loop_frequency},
                 {"load_Nm", 0.0}};
  s["duration_s"] = c.duration;
  s["metrics"] = {{"max_abs_omega_difference_rad_s", max_diff},
                  {"max_abs_omega_continuous_rad_s", max_omega},
                  {"final_omega_continuous_rad_s", xc.omega},
                  {"final_omega_discrete_rad_s", xd.omega}};
  res.summary = s;
  return res;
}

ScenarioResult run_paper2(const ScenarioConfig& c, Impl impl, unsigned digits) {
  const bool observer = c.kind == ScenarioKind::kPaper2Observer;
  const auto spec = read_block_control_spec<double>(c.spec, "scenario.spec");
  const double T = spec.T_s;
  const std::size_t n = sample_count(c.duration, T, "scenario.duration");
  const Paper2Refs refs{c};

  // Observer estimate (both impls keep it here as doubles; production runs its own core).
  reference::FluxLoadEstimate<double> est{0.0, 0.0, reference::AlphaBetaVec<double>(c.psi0[0], c.psi0[1])};
  double im_hat = 0.0;

  std::function<Paper2ControlOut(const reference::MotorState2<double>&, double, double)> control;
  std::function<void(const reference::MotorState2<double>&)> observe;
  std::vector<GainsRecord> records;
  if (impl == Impl::kDouble || impl == Impl::kFloat) {
    reference::ScopedDigits scoped(digits);
    records = deployment_records(c.spec, "");
  }
  auto psi_used = [&](const reference::MotorState2<double>& x) {
    return observer ? est.psi_hat : reference::AlphaBetaVec<double>(x.psi_alpha, x.psi_beta);
  };
  // Reference laws at scalar R (double for kReference): the controller and observer keep their
  // own estimates at R; `est` and `im_hat` (double) mirror them for the trace.
  auto make_reference = [&]<typename R>(R) {
    struct State {
      reference::BlockControlSpec<R> spec;
      reference::Paper2Constants<R> constants;
      reference::FluxLoadEstimate<R> est;
      R im_hat;
    };
    auto st = std::make_shared<State>();
    st->spec = read_block_control_spec<R>(c.spec, "scenario.spec");
    st->constants = reference::paper2_constants(st->spec.motor, st->spec.T_s);
    st->est = {R(0), R(0), reference::AlphaBetaVec<R>(R(c.psi0[0]), R(c.psi0[1]))};
    st->im_hat = R(0);
    control = [&, st](const reference::MotorState2<double>& x, double t, double TL) {
      const reference::AlphaBetaVec<R> psi =
          observer ? st->est.psi_hat : reference::AlphaBetaVec<R>(R(x.psi_alpha), R(x.psi_beta));
      reference::BlockControlInput<R> in{R(x.omega), psi, reference::AlphaBetaVec<R>(R(x.i_alpha), R(x.i_beta)),
                                         observer ? st->est.TL_hat : R(TL), st->im_hat};
      reference::BlockControlRefs<R> r{{R(refs.omega_r(t)), R(refs.omega_r(t + T)), R(refs.omega_r(t + 2 * T))},
                                       {R(refs.psi_r(t)), R(refs.psi_r(t + T)), R(refs.psi_r(t + 2 * T))}};
      const auto o = reference::block_control_step(st->spec, st->constants, in, r);
      st->im_hat = o.Im_hat_next;
      return Paper2ControlOut{static_cast<double>(o.u(0)), static_cast<double>(o.u(1)), static_cast<double>(o.S(0)),
                              static_cast<double>(o.S(1)), static_cast<double>(o.Im_hat_next), o.saturated};
    };
    observe = [&, st](const reference::MotorState2<double>& x) {
      st->est = reference::flux_load_observer_step(st->spec, st->constants, R(x.omega),
                                                   reference::AlphaBetaVec<R>(R(x.i_alpha), R(x.i_beta)), st->est);
      est.omega_hat = static_cast<double>(st->est.omega_hat);
      est.TL_hat = static_cast<double>(st->est.TL_hat);
      est.psi_hat = {static_cast<double>(st->est.psi_hat(0)), static_cast<double>(st->est.psi_hat(1))};
    };
  };
  if (impl == Impl::kReference) {
    make_reference(double{});
  } else if (impl == Impl::kReferenceFloat128) {
    make_reference(reference::Float128{});
  } else if (impl == Impl::kReferenceMpDyn) {
    make_reference(reference::MpDyn{});
  } else {
    auto make = [&]<typename F>(F) {
      auto bc = std::make_shared<production::BlockControl<F>>(block_control_gains<F>(find_record(records, "block_control")));
      auto ob = std::make_shared<production::FluxLoadObserver<F>>(
          flux_load_observer_gains<F>(find_record(records, "flux_load_observer")),
          production::FluxLoadEstimate<F>{F(0), F(0), static_cast<F>(c.psi0[0]), static_cast<F>(c.psi0[1])});
      control = [&, bc](const reference::MotorState2<double>& x, double t, double TL) {
        const auto psi = psi_used(x);
        production::BlockControlInput<F> in{
            F(x.omega),
            F(x.i_alpha),
            F(x.i_beta),
            F(psi(0)),
            F(psi(1)),
            F(observer ? est.TL_hat : TL),
            {F(refs.omega_r(t)), F(refs.omega_r(t + T)), F(refs.omega_r(t + 2 * T))},
            {F(refs.psi_r(t)), F(refs.psi_r(t + T)), F(refs.psi_r(t + 2 * T))}};
        const auto o = bc->step(in);
        check_status(o.status, t);
        return Paper2ControlOut{double(o.u[0]), double(o.u[1]), double(o.S[0]), double(o.S[1]), double(o.Im_hat_next),
                                o.saturated};
      };
      observe = [&, ob](const reference::MotorState2<double>& x) {
        const auto o = ob->step(F(x.omega), F(x.i_alpha), F(x.i_beta));
        check_status(o.status, 0.0);
        est.omega_hat = o.next.omega_hat;
        est.TL_hat = o.next.TL_hat;
        est.psi_hat = {o.next.psi_hat_alpha, o.next.psi_hat_beta};
      };
    };
    if (impl == Impl::kDouble) make(double{});
    else make(float{});
  }

  ScenarioResult res;
  res.trace.columns = {"t [s]",
                       "omega [rad/s]",
                       "omega_r [rad/s]",
                       "e_omega [rad/s]",
                       "psi2 [Wb^2]",
                       "psi2_r [Wb^2]",
                       "e_psi2 [Wb^2]",
                       "psi_alpha [Wb]",
                       "psi_beta [Wb]",
                       "i_alpha [A]",
                       "i_beta [A]",
                       "Im [A]",
                       "Im_hat [A]",
                       "u_alpha [V]",
                       "u_beta [V]",
                       "u_norm [V]",
                       "saturated",
                       "S_alpha [A]",
                       "S_beta [A]",
                       "TL [N m]",
                       "TL_hat [N m]",
                       "omega_hat [rad/s]",
                       "psi_hat_alpha [Wb]",
                       "psi_hat_beta [Wb]"};
  // The columns `imsmc check` reads, as the controller (and the observer) saw them: in observer
  // mode psi_alpha, psi_beta and TL are the estimates the block control was fed.
  for (const char* col : {"k", "omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta", "TL", "Im_hat",
                          "omega_r0", "omega_r1", "omega_r2", "psi_r0", "psi_r1", "psi_r2", "u_alpha", "u_beta"}) {
    res.trace.columns.push_back(col);
  }
  if (observer) {
    for (const char* col : {"omega_hat", "TL_hat", "psi_hat_alpha", "psi_hat_beta", "omega_hat_next", "TL_hat_next",
                            "psi_hat_alpha_next", "psi_hat_beta_next"}) {
      res.trace.columns.push_back(col);
    }
  }
  auto seen = [impl](double v) { return as_seen(impl, v); };
  reference::MotorState2<double> x{0.0, c.psi0[0], c.psi0[1], 0.0, 0.0, 0.0};
  const bool noisy = c.load_noise_std > 0.0;
  StandardNormalSource noise(c.seed);
  double max_ew = 0.0, max_ep = 0.0, max_u = 0.0, max_eTL = 0.0, max_epsi_est = 0.0, max_ew_all = 0.0;
  std::size_t saturated = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double TL = refs.load(t) + (noisy ? c.load_noise_std * noise.next() : 0.0);
    const double Im = std::hypot(x.i_alpha, x.i_beta);
    const auto est_k = est;  // estimates at k, before the observer's update with sample k
    const Paper2ControlOut o = control(x, t, TL);
    const double un = std::hypot(o.u_alpha, o.u_beta);
    const double psi2 = x.psi_alpha * x.psi_alpha + x.psi_beta * x.psi_beta;
    const double ew = x.omega - refs.omega_r(t), ep = psi2 - refs.psi_r(t);
    res.trace.rows.push_back({t,
                              x.omega,
                              refs.omega_r(t),
                              ew,
                              psi2,
                              refs.psi_r(t),
                              ep,
                              x.psi_alpha,
                              x.psi_beta,
                              x.i_alpha,
                              x.i_beta,
                              Im,
                              im_hat,
                              o.u_alpha,
                              o.u_beta,
                              un,
                              o.saturated ? 1.0 : 0.0,
                              o.S_alpha,
                              o.S_beta,
                              TL,
                              est_k.TL_hat,
                              est_k.omega_hat,
                              est_k.psi_hat(0),
                              est_k.psi_hat(1)});
    std::vector<double>& row = res.trace.rows.back();
    const auto psi_in = observer ? est_k.psi_hat : reference::AlphaBetaVec<double>(x.psi_alpha, x.psi_beta);
    for (double v : {static_cast<double>(k), seen(x.omega), seen(psi_in(0)), seen(psi_in(1)), seen(x.i_alpha),
                     seen(x.i_beta), seen(x.theta), seen(observer ? est_k.TL_hat : TL), seen(im_hat),
                     seen(refs.omega_r(t)), seen(refs.omega_r(t + T)), seen(refs.omega_r(t + 2 * T)), seen(refs.psi_r(t)),
                     seen(refs.psi_r(t + T)), seen(refs.psi_r(t + 2 * T)), o.u_alpha, o.u_beta}) {
      row.push_back(v);
    }
    if (observer) {
      for (double v : {seen(est_k.omega_hat), seen(est_k.TL_hat), seen(est_k.psi_hat(0)), seen(est_k.psi_hat(1))}) {
        row.push_back(v);
      }
    }
    max_u = std::max(max_u, un);
    if (o.saturated) ++saturated;
    max_ew_all = std::max(max_ew_all, std::abs(ew));
    if (t >= 2.0 && t <= 4.0) {
      max_ew = std::max(max_ew, std::abs(ew));
      max_ep = std::max(max_ep, std::abs(ep));
      max_eTL = std::max(max_eTL, std::abs(TL - est_k.TL_hat));
      max_epsi_est = std::max(max_epsi_est, std::hypot(x.psi_alpha - est_k.psi_hat(0), x.psi_beta - est_k.psi_hat(1)));
    }
    observe(x);
    if (observer) {
      for (double v : {seen(est.omega_hat), seen(est.TL_hat), seen(est.psi_hat(0)), seen(est.psi_hat(1))}) {
        res.trace.rows.back().push_back(v);
      }
    }
    im_hat = o.Im_hat_next;
    x = reference::paper2_continuous_flow(spec.motor, T, x, {o.u_alpha, o.u_beta}, TL);
    if (!std::isfinite(x.omega) || !std::isfinite(x.i_alpha)) throw NumericalError("paper 2 plant state not finite");
  }
  Json s;
  s["scenario"] = c.name;
  s["kind"] = scenario_kind_name(c.kind);
  s["impl"] = impl_name(impl);
  s["mode"] = observer ? "observer" : "full_state";
  s["load"] = {{"square_wave_amplitude_Nm", c.load_amplitude},
               {"period_s", c.load_period},
               {"noise_std_Nm", c.load_noise_std},
               {"noise", noisy ? "additive N(0, std^2), one draw per sample held over T; std::mt19937_64 + Box-Muller"
                               : "off"},
               {"seed", c.seed}};
  s["plant"] = "continuous voltage-fed alpha-beta model, exact Taylor flow in double over each T with u, T_L held";
  s["duration_s"] = c.duration;
  Json m;
  const bool window = c.duration > 2.0;
  m["window_s"] = {2.0, std::min(4.0, c.duration)};
  m["max_abs_e_omega_window_rad_s"] = window ? Json(max_ew) : Json(nullptr);
  m["max_abs_e_psi2_window_Wb2"] = window ? Json(max_ep) : Json(nullptr);
  m["max_abs_e_omega_rad_s"] = max_ew_all;
  m["max_u_norm_V"] = max_u;
  m["u0_V"] = spec.u0;
  m["saturated_samples"] = saturated;
  m["samples"] = n;
  if (observer) {
    m["max_abs_TL_estimate_error_window_Nm"] = window ? Json(max_eTL) : Json(nullptr);
    m["max_flux_estimate_error_window_Wb"] = window ? Json(max_epsi_est) : Json(nullptr);
  }
  s["metrics"] = m;
  res.summary = s;
  return res;
}

}  // namespace

ScenarioResult run_scenario(const ScenarioConfig& config, Impl impl, unsigned digits) {
  // The MpDyn reference laws compute their design and every step at `digits`.
  std::optional<reference::ScopedDigits> scoped;
  if (impl == Impl::kReferenceMpDyn) scoped.emplace(digits);
  switch (config.kind) {
    case ScenarioKind::kPaper1Continuous:
    case ScenarioKind::kPaper1Discrete:
      return run_paper1(config, impl, digits);
    case ScenarioKind::kPaper2FullState:
    case ScenarioKind::kPaper2Observer:
      return run_paper2(config, impl, digits);
    case ScenarioKind::kPaper2OpenLoop:
      return run_paper2_open_loop(config);
  }
  throw NumericalError("unknown scenario kind");
}

}  // namespace imsmc::oracle
