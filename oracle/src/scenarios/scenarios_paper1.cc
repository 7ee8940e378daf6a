// The closed loops of paper 1's scenarios (docs/scenarios.md): the PR-sector laws, continuous
// [P1 (39)] or discrete [P1 (47)], on the design model (6) with exact ZOH, on the same model
// with the continuous law evaluated event-located, or on the dq drive "dq_pi".
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/events.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/field_weakening.hpp"
#include "imsmc/reference/motor_paper1.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "paper1_dq_plant.hpp"
#include "scenario_loops.hpp"

namespace imsmc::oracle::scenario_loops {
namespace {

using reference::Mat;
using reference::Vec;
using RowVec2 = reference::RowVec<double>;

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

struct Paper1Sample {
  double u, s, delta;
  int sigma;
  int region;  // 0 inner, 1 outer, 2 outside
  bool in_sector = false;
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

using Paper1Controller = std::function<Paper1Sample(const Vec<double>&)>;

/// The production core of the law at F on the deployed gains (exact coefficients rounded once).
template <typename F>
Paper1Controller production_paper1_controller(const Deployment& deployment, bool continuous) {
  if (continuous) {
    auto core = std::make_shared<production::PrSectorContinuous<F, 2>>(
        required(deployment.gains<F>().pr_sector_continuous, Core::kPrSectorContinuous));
    return [core](const Vec<double>& x) {
      const auto o = core->step({static_cast<F>(x(0)), static_cast<F>(x(1))});
      check_status(o.status, 0.0);
      return Paper1Sample{double(o.u), double(o.s), double(o.delta), o.sigma ? 1 : 0,
                          static_cast<int>(o.region), o.region != production::SectorRegion::kOutside};
    };
  }
  auto core = std::make_shared<production::PrSectorDiscrete<F, 2>>(
      required(deployment.gains<F>().pr_sector_discrete, Core::kPrSectorDiscrete));
  return [core](const Vec<double>& x) {
    const auto o = core->step({static_cast<F>(x(0)), static_cast<F>(x(1))});
    check_status(o.status, 0.0);
    return Paper1Sample{double(o.u), double(o.s), double(o.delta), o.active ? 1 : 0, o.in_sector ? 0 : 2,
                        o.in_sector};
  };
}

Paper1Controller make_paper1_controller(const ScenarioConfig& c, Impl impl, unsigned digits, bool continuous) {
  const std::string sp = "scenario.spec";
  if (impl == Impl::kReference) return reference_paper1_controller<double>(c.spec, continuous, sp);
  if (impl == Impl::kReferenceFloat128) return reference_paper1_controller<reference::Float128>(c.spec, continuous, sp);
  if (impl == Impl::kReferenceMpDyn) return reference_paper1_controller<reference::MpDyn>(c.spec, continuous, sp);
  const Deployment deployment = [&] {
    reference::ScopedDigits scoped(digits);
    return deploy(c.spec, "");
  }();
  return impl == Impl::kDouble ? production_paper1_controller<double>(deployment, continuous)
                               : production_paper1_controller<float>(deployment, continuous);
}

/// The design at double the loops and plots use: the model, P, S, Delta, the sector lines.
struct Paper1Design {
  bool continuous = false;
  Mat<double> A, B, P, Delta;
  RowVec2 S;
  double Ts = 0.0;
  Json json;
  std::vector<double> outer, inner;  ///< slopes of the outer and inner sector lines
  std::optional<reference::ContinuousSectorDesign<double>> cdesign;
};

Paper1Design design_paper1(const ScenarioConfig& c) {
  const std::string sp = "scenario.spec";
  Paper1Design d;
  d.continuous = c.kind == ScenarioKind::kPaper1Continuous;
  d.Ts = c.Ts;
  if (d.continuous) {
    d.cdesign = reference::design_continuous_sector(read_continuous_sector_spec<double>(c.spec, sp));
    const auto& cd = *d.cdesign;
    d.A = cd.spec.A, d.B = cd.spec.B, d.P = cd.P, d.S = cd.S, d.Delta = cd.Delta;
    d.json = {{"law", "pr_sector_continuous"}, {"SB", cd.SB},      {"K0", cd.K0},
              {"K_min", cd.K_min},             {"K", cd.spec.K}, {"K_ok", cd.K_ok},
              {"alpha", cd.spec.alpha},        {"r", cd.spec.r}, {"S", {d.S(0, 0), d.S(0, 1)}}};
    d.outer = boundary_slopes(d.S, d.Delta, 1.0);
    d.inner = boundary_slopes(d.S, d.Delta, cd.spec.alpha);
  } else {
    const auto dd = reference::design_discrete_sector(read_discrete_sector_spec<double>(c.spec, sp));
    d.A = dd.spec.A, d.B = dd.spec.B, d.P = dd.P, d.S = dd.S, d.Delta = dd.Delta;
    d.Ts = dd.spec.Ts;
    d.json = {{"law", "pr_sector_discrete"}, {"SGamma", dd.SGamma}, {"Kd", dd.spec.Kd},
              {"r", dd.spec.r},              {"Ts", d.Ts},          {"S", {d.S(0, 0), d.S(0, 1)}}};
    d.outer = boundary_slopes(d.S, d.Delta, 1.0);
  }
  if (d.A.rows() != 2) throw InputError("bad_dimension", sp + ".A", "paper 1 scenarios need the 2nd-order model (6)");
  return d;
}

/// The continuous law evaluated continuously ([P1 (38)]), sampled at Ts into the trace; returns
/// the number of switching events. Mode sigma in {0, 1}; flows are exact matrix exponentials of
/// A (sigma = 0) and of the closed loop A - B G, G = (S A + K S)/SB (sigma = 1, ds/dt = -K s);
/// guards |s| - delta (switch on) and |s| - alpha delta (switch off).
std::size_t run_event_located(const ScenarioConfig& c, Impl impl, const Paper1Design& d, std::size_t n_samples,
                              ScenarioTrace& trace) {
  const Mat<double>& A = d.A;
  const Mat<double>& S = d.S;
  const Mat<double>& Delta = d.Delta;
  const Mat<double> G = (S * A + d.cdesign->spec.K * S) / d.cdesign->SB;
  const Mat<double> Acl = A - d.B * G;
  const double alpha = d.cdesign->spec.alpha;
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
  opts.max_step = d.Ts / 10.0;
  Vec<double> x(2);
  x << c.x0[0], c.x0[1];
  // sigma(0-) = 0: on at t = 0 iff |s0| > delta0 ([P1 (38)] convention).
  const double s0 = (S * x)(0, 0), d0 = std::sqrt((x.transpose() * Delta * x)(0, 0));
  int mode = std::abs(s0) > d0 ? 1 : 0;
  int event_sigma_prev = 0;
  std::size_t events = 0;
  for (std::size_t k = 0; k < n_samples; ++k) {
    const double t = static_cast<double>(k) * d.Ts;
    const double sv = (S * x)(0, 0), dv = std::sqrt((x.transpose() * Delta * x)(0, 0));
    const double u = mode == 1 ? -(G * x)(0, 0) : 0.0;
    const int region = std::abs(sv) <= alpha * dv ? 0 : std::abs(sv) <= dv ? 1 : 2;
    const double L = (x.transpose() * d.P * x)(0, 0);
    trace.rows.push_back({t, x(0) + c.position_step, x(0), x(1), u, sv, dv, double(mode), double(region),
                          region != 2 ? 1.0 : 0.0, L});
    add_paper1_check_values(trace.rows.back(), impl, k, x, u, true, event_sigma_prev);
    event_sigma_prev = mode;
    const auto h = reference::integrate_hybrid(sys, x, mode, t, t + d.Ts, opts);
    x = h.x;
    mode = h.mode;
    events += h.events.size();
  }
  return events;
}

/// How closely the dq drive follows the current reference at the samples.
struct DqTracking {
  double max_sample_current_error = 0.0;  ///< |i_qs(t_k) - i_qs*_{k-1}| [A]
  double max_torque_error = 0.0;          ///< |T_e(t_k) - Kt (u + u_ff)_{k-1}| [N m]
};

/// The moving reference of the dq scenarios with a speed set point (scenarios.hpp): omega_ref(t)
/// = omega_set min(t/t_ramp, 1), theta_ref(t) = position_step + its integral. Without a set
/// point theta_ref = position_step and omega_ref = 0.
struct MotionReference {
  double theta, omega;
};

MotionReference motion_reference(const ScenarioConfig& c, double t) {
  if (c.speed_set_point == 0.0) return {c.position_step, 0.0};
  const double w = c.speed_set_point, tr = c.speed_ramp_time;
  if (t < tr) return {c.position_step + 0.5 * w * t * t / tr, w * t / tr};
  return {c.position_step + 0.5 * w * tr + w * (t - tr), w};
}

/// The feed-forward over [t_k, t_k + Ts) that makes the tracking error x = (theta - theta_ref,
/// omega - omega_ref) obey the design model (6) on average over the period: b u_ff Ts =
/// Delta omega_ref - A22 Delta theta_ref (dx2/dt = A22 x2 + b u + A22 omega_ref - d omega_ref/dt).
double feed_forward(const ScenarioConfig& c, const Paper1Design& d, double t) {
  if (c.speed_set_point == 0.0) return 0.0;
  const MotionReference r0 = motion_reference(c, t), r1 = motion_reference(c, t + d.Ts);
  return ((r1.omega - r0.omega) - d.A(1, 1) * (r1.theta - r0.theta)) / (d.B(1, 0) * d.Ts);
}

/// The dq columns at t_k: the state before the new reference acts, the PI voltages for the new
/// reference (the loop's output at t_k+), and with a moving reference or field weakening the
/// references; then the check columns. Sets the flux reference and returns i_qs*.
double dq_sample(const ScenarioConfig& c, Impl impl, const Paper1Design& d, std::size_t k, const Vec<double>& x,
                 const Paper1Sample& o, int sigma_prev, Paper1DqPlant& drive, std::vector<double>& row) {
  const bool moving = c.speed_set_point != 0.0 || c.omega_rated > 0.0;
  const auto& m = drive.state().motor;
  double iqs_ref = o.u, u_ff = 0.0;
  if (moving) {
    // [P1 field weakening] on the measured speed; paper 1 (3): i_qs* = Lr T*/(np Lm psi_r*) with
    // T* = Kt(psi_r_ref) (u + u_ff), i.e. (u + u_ff) psi_r_ref / psi_r*.
    const double psi = c.omega_rated > 0.0
                           ? reference::field_weakening_flux_reference(c.psi_r_ref, c.omega_rated, m.omega_m)
                           : c.psi_r_ref;
    drive.set_flux_reference(psi);
    u_ff = feed_forward(c, d, static_cast<double>(k) * d.Ts);
    iqs_ref = (o.u + u_ff) * (c.psi_r_ref / psi);
  }
  const auto refs = drive.refs(iqs_ref);
  const auto v = drive.voltage(iqs_ref);
  for (double value : {m.psi_dr, m.psi_qr, std::hypot(m.psi_dr, m.psi_qr), m.i_ds, m.i_qs, refs.i_ds, refs.i_qs,
                       drive.torque(), m.omega_m, v.v_ds, v.v_qs}) {
    row.push_back(value);
  }
  if (moving) {
    const MotionReference r = motion_reference(c, static_cast<double>(k) * d.Ts);
    for (double value : {r.theta, r.omega, drive.flux_reference(), u_ff, o.u + u_ff}) row.push_back(value);
  }
  add_paper1_check_values(row, impl, k, x, o.u, d.continuous, sigma_prev);
  return iqs_ref;
}

/// The sampled law in closed loop: on the design model with exact ZOH, or on the dq drive.
void run_sampled(const ScenarioConfig& c, Impl impl, const Paper1Design& d, const Paper1Controller& controller,
                 std::size_t n_samples, std::optional<Paper1DqPlant>& drive, ScenarioTrace& trace, DqTracking& dq) {
  const auto z = reference::zoh<double>(d.A, d.B, d.Ts);  // exact flow of model (6) over one period
  Vec<double> x(2);
  x << c.x0[0], c.x0[1];
  int sigma_prev = 0;  // the continuous law's hysteresis state before sample k
  double prev_iqs_ref = 0.0, prev_torque_ref = 0.0;
  const double Kt = drive ? reference::paper1_torque_constant(drive->motor(), c.psi_r_ref) : 0.0;
  for (std::size_t k = 0; k < n_samples; ++k) {
    const double t = static_cast<double>(k) * d.Ts;
    if (drive) {
      const MotionReference r = motion_reference(c, t);
      x << drive->state().motor.theta_m - r.theta, drive->state().motor.omega_m - r.omega;
    }
    const Paper1Sample o = controller(x);
    const double L = (x.transpose() * d.P * x)(0, 0);
    trace.rows.push_back({t, x(0) + motion_reference(c, t).theta, x(0), x(1), o.u, o.s, o.delta, double(o.sigma),
                          double(o.region), o.in_sector ? 1.0 : 0.0, L});
    if (drive) {
      auto& row = trace.rows.back();
      const double i_qs = drive->state().motor.i_qs, Te = drive->torque();
      const double iqs_ref = dq_sample(c, impl, d, k, x, o, sigma_prev, *drive, row);
      if (k > 0) {
        dq.max_sample_current_error = std::max(dq.max_sample_current_error, std::abs(i_qs - prev_iqs_ref));
        dq.max_torque_error = std::max(dq.max_torque_error, std::abs(Te - Kt * prev_torque_ref));
      }
      prev_iqs_ref = iqs_ref;
      prev_torque_ref = o.u + feed_forward(c, d, t);
      drive->advance(iqs_ref);
    } else {
      add_paper1_check_values(trace.rows.back(), impl, k, x, o.u, d.continuous, sigma_prev);
      x = z.Phi * x + z.Gamma * o.u;
    }
    sigma_prev = o.sigma;
    if (!std::isfinite(x(0)) || !std::isfinite(x(1))) throw NumericalError("paper 1 plant state not finite");
  }
}

/// The summary's description of the dq drive and its parameters.
void describe_dq_plant(const ScenarioConfig& c, const Paper1Design& d, const Paper1DqPlant& drive, Json& s) {
  std::ostringstream dt;
  dt.precision(17);
  dt << drive.h();
  s["plant"] = "dq_pi: 5th-order dq model (1) with friction and synchronous-frame PI current loops ([P1 defaults]), "
               "indirect field orientation, classical RK4 in double, dt = " + dt.str() + " s";
  const auto& mo = drive.motor();
  const double Kt = reference::paper1_torque_constant(mo, c.psi_r_ref);
  s["plant_details"] = {{"model", "dq_pi"},
                        {"scalar", "double"},
                        {"integrator", "RK4"},
                        {"dt_s", drive.h()},
                        {"substeps_per_sample", drive.substeps()},
                        {"psi_r_ref_Wb", c.psi_r_ref},
                        {"omega_c_rad_s", drive.gains().omega_c},
                        {"Kp_V_per_A", drive.gains().Kp},
                        {"Ki_V_per_A_s", drive.gains().Ki},
                        {"Kt_Nm_per_A", Kt},
                        {"motor_b_Kt_over_J", Kt / mo.J},
                        {"design_b", d.B(1, 0)},
                        {"motor_f_over_J", mo.f / mo.J},
                        {"design_minus_A22", -d.A(1, 1)},
                        {"load_torque_Nm", c.load_torque},
                        {"motor", c.motor}};
}

/// How the continuous law was evaluated, and the warning when K misses [P1 (40)].
void describe_continuous_evaluation(const Paper1Design& d, bool event_located, std::size_t events, Json& s) {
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
  const auto& cd = *d.cdesign;
  s["K_ok"] = cd.K_ok;
  if (!cd.K_ok) {
    s["warning"] = "K = " + std::to_string(cd.spec.K) + " does NOT meet the sufficient condition K > K_min = " +
                   std::to_string(cd.K_min) + " ([P1 (40)]); the scenario runs anyway";
  }
}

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

/// The moving reference and the field weakening in the summary: the set point, the final speed
/// and flux reference, and how closely |psi| followed psi_r* at the samples.
void field_weakening_metrics(const ScenarioConfig& c, const ScenarioTrace& tr, Json& s) {
  s["field_weakening"] = {{"omega_rated_rad_s", c.omega_rated},
                          {"psi_rated_Wb", c.psi_r_ref},
                          {"speed_set_point_rad_s", c.speed_set_point},
                          {"speed_ramp_time_s", c.speed_ramp_time},
                          {"flux_reference", c.omega_rated > 0.0 ? "psi_rated min(1, omega_rated/|omega_m(t_k)|), held over Ts"
                                                                 : "psi_rated (field weakening off)"}};
  const auto omega = tr.values("omega_m [rad/s]"), psi = tr.values("psi_norm [Wb]"), ref = tr.values("psi_ref [Wb]");
  double max_err = 0.0, min_ref = ref.front(), max_omega = 0.0;
  for (std::size_t k = 1; k < psi.size(); ++k) max_err = std::max(max_err, std::abs(psi[k] - ref[k - 1]));
  for (std::size_t k = 0; k < psi.size(); ++k) {
    min_ref = std::min(min_ref, ref[k]);
    max_omega = std::max(max_omega, std::abs(omega[k]));
  }
  Json& m = s["metrics"];
  m["final_omega_m_rad_s"] = omega.back();
  m["max_abs_omega_m_rad_s"] = max_omega;
  m["final_psi_ref_Wb"] = ref.back();
  m["final_psi_norm_Wb"] = psi.back();
  m["min_psi_ref_Wb"] = min_ref;
  m["max_abs_psi_norm_minus_held_psi_ref_at_samples_Wb"] = max_err;  // |psi(t_k)| - psi_r*_{k-1}
}

}  // namespace

ScenarioResult run_paper1(const ScenarioConfig& c, Impl impl, unsigned digits) {
  const Paper1Design d = design_paper1(c);
  const std::size_t n_samples = sample_count(c.duration, d.Ts, "scenario.duration");
  const bool event_located = d.continuous && c.evaluation == "event_located";
  const bool dq = c.plant == "dq_pi";
  if (event_located && impl != Impl::kReference) {
    throw InputError("invalid_value", "scenario.evaluation", "event_located needs --impl reference");
  }
  if (dq && event_located) throw InputError("invalid_value", "scenario.evaluation", "plant dq_pi needs evaluation \"sampled\"");
  const Paper1Controller controller = make_paper1_controller(c, impl, digits, d.continuous);

  ScenarioResult res;
  res.trace.columns = {"t [s]",     "theta [rad]", "x1 [rad]",   "x2 [rad/s]", "u [A]", "s [-]",
                       "delta [-]", "sigma",       "region",     "in_sector",  "L [-]"};
  std::optional<Paper1DqPlant> drive;
  if (dq) {
    drive.emplace(c, d.Ts);
    for (const char* col : {"psi_dr [Wb]", "psi_qr [Wb]", "psi_norm [Wb]", "i_ds [A]", "i_qs [A]", "i_ds_ref [A]",
                            "i_qs_ref [A]", "T_e [N m]", "omega_m [rad/s]", "v_ds [V]", "v_qs [V]"}) {
      res.trace.columns.push_back(col);
    }
    if (c.speed_set_point != 0.0 || c.omega_rated > 0.0) {
      for (const char* col : {"theta_ref [rad]", "omega_ref [rad/s]", "psi_ref [Wb]", "u_ff [A]", "u_total [A]"}) {
        res.trace.columns.push_back(col);
      }
    }
  }
  add_paper1_check_columns(res.trace, d.continuous);
  std::size_t events = 0;
  DqTracking tracking;
  if (event_located) {
    events = run_event_located(c, impl, d, n_samples, res.trace);
  } else {
    run_sampled(c, impl, d, controller, n_samples, drive, res.trace, tracking);
  }

  Json s;
  s["scenario"] = c.name;
  s["kind"] = scenario_kind_name(c.kind);
  s["impl"] = impl_name(impl);
  s["plant_model"] = c.plant;
  if (dq) {
    describe_dq_plant(c, d, *drive, s);
  } else {
    s["plant"] = event_located ? "design model (6), exact flow" : "design model (6), exact ZOH flow over each controller period";
  }
  s["controller_period_s"] = d.Ts;
  s["duration_s"] = c.duration;
  if (d.continuous) describe_continuous_evaluation(d, event_located, events, s);
  s["design"] = d.json;
  s["metrics"] = paper1_metrics(res.trace, c.position_step, c.duration);
  if (dq) {
    Json& m = s["metrics"];
    m["max_flux_deviation_Wb"] = drive->max_flux_deviation();  // max |psi - psi_r*| over every RK4 node
    m["min_psi_dr_Wb"] = drive->min_psi_dr();
    m["max_psi_dr_Wb"] = drive->max_psi_dr();
    m["max_abs_psi_qr_Wb"] = drive->max_abs_psi_qr();
    m["max_abs_i_qs_error_at_samples_A"] = tracking.max_sample_current_error;
    m["max_abs_torque_error_at_samples_Nm"] = tracking.max_torque_error;
    if (c.speed_set_point != 0.0 || c.omega_rated > 0.0) field_weakening_metrics(c, res.trace, s);
  }
  res.summary = s;
  res.sector_slopes = d.outer;
  res.inner_sector_slopes = d.inner;
  return res;
}

}  // namespace imsmc::oracle::scenario_loops
