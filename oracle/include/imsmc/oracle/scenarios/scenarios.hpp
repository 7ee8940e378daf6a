// The papers' simulation scenarios (docs/scenarios.md; [P1 defaults], [P2 scenario]) behind
// `imsmc simulate`: configuration (built-in or from a scenario JSON file), the closed loops, the
// per-sample trace and the summary metrics.
//
// Plants are simulated in double (they are the "truth" against which a controller is judged;
// their error is far below the controller's rounding and the tracking tolerances):
// - paper 1, plant "design_model" (default): the design model (6) dx/dt = A x + B u, integrated
//   EXACTLY over each controller sample with u held (ZOH Phi = e^{A Ts}, Gamma = int_0^Ts e^{A t}
//   dt B): the sampled states are the exact continuous states, so "sampled" is the only
//   approximation of the continuous law.
// - paper 1, plant "dq_pi": the 5th-order dq model (1) with friction ([P1 (1)]) fed by
//   the synchronous-frame PI current loops of [P1 defaults] (reference::paper1_drive_rhs; Kp = sigma
//   Ls wc, Ki = sigma Ls gamma' wc, cross-coupling and EMF feed-forward), indirect field
//   orientation (frame speed np omega_m + slip of the references), the controller output u = i_qs*
//   held over each Ts; classical RK4 in double with dt = plant_dt ([P1 defaults]: 1e-5 s), pre-magnetised
//   initial state (psi_dr = psi_r*, psi_qr = 0, i_ds = psi_r*/Lm, i_qs = 0, PI integrators at
//   their steady state xi_d = i_ds*/wc, xi_q = 0).
// - paper 2: the continuous voltage-fed alpha-beta model ([P2 (1)]) integrated over
//   each sample T with u and T_L held (reference::paper2_continuous_flow, Taylor to working
//   precision in double).
// Controllers: `Impl::kReference` runs the reference laws at double on a reference design;
// kReferenceFloat128 / kReferenceMpDyn run the same reference laws and designs at
// reference::Float128 / MpDyn (the digits passed in), the double plant state converted exactly
// and u rounded once to double for the plant; kDouble / kFloat run the production cores on
// deployment gains computed at MpDyn (the digits passed in) and rounded once
// (oracle/deployment.hpp).
#ifndef IMSMC_ORACLE_SCENARIOS_HPP
#define IMSMC_ORACLE_SCENARIOS_HPP

#include <array>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {

/// Which closed loop a scenario runs.
enum class ScenarioKind {
  kPaper1Continuous,  ///< continuous PR-sector law (39) with hysteresis, sampled with ZOH at Ts
  kPaper1Discrete,    ///< discrete PR-sector law (sec. 5), at the design's Ts
  kPaper2FullState,   ///< block control with the plant's flux and load ([P2 steps])
  kPaper2Observer,    ///< block control on the flux/load observer's estimates ([P2 steps], [P2 (15)])
  kPaper2OpenLoop,    ///< Fig. 1: continuous model against the discrete model (4), same inputs
};

/// Controller implementation.
enum class Impl { kReference, kDouble, kFloat, kReferenceFloat128, kReferenceMpDyn };

/// "reference" | "double" | "float" | "reference_float128" | "reference_mpdyn";
/// @throws InputError("invalid_value", "impl", ...).
Impl parse_impl(const std::string& text);
const char* impl_name(Impl impl);
const char* scenario_kind_name(ScenarioKind kind);

/// A scenario. Times in s, angles in rad, speeds in rad/s, flux in Wb (psi_r: Wb^2), torque N m,
/// voltage V. Defaults are those of docs/equations.md [P1 defaults] and [P2 scenario].
struct ScenarioConfig {
  std::string name;
  ScenarioKind kind = ScenarioKind::kPaper1Discrete;
  Json spec;                ///< design spec (as for `imsmc design`; its "law" must match `kind`)
  double duration = 3.0;    ///< simulated time [s] (> 0)
  // Paper 1.
  double Ts = 0.01;                          ///< controller period of the continuous law [s]
  std::array<double, 2> x0{-3.14, 0.0};      ///< initial design-model state (x1 = theta - theta_ref [rad], x2 [rad/s])
  double position_step = 3.14;               ///< theta_ref [rad] (theta = x1 + position_step)
  /// Continuous law only: "sampled" (sigma and u at t_k, ZOH; every impl) or "event_located"
  /// (law evaluated continuously with located switching events; --impl reference only).
  std::string evaluation = "sampled";
  /// "design_model" (model (6), exact ZOH flow) or "dq_pi" (5th-order dq model with PI current
  /// loops, RK4; see the file comment). "dq_pi" needs evaluation "sampled".
  std::string plant = "design_model";
  /// dq_pi only: motor as in a block_control spec {"Rs", "Ls", "M", "Rr", "Lr", "np", "J", "f"}
  /// (default: paper 2 Table 1 with f = 1e-3 N m s/rad, [P1 defaults]).
  Json motor;
  double psi_r_ref = 1.0;                   ///< dq_pi: rotor flux reference psi_r* [Wb] (> 0)
  double current_loop_omega_c = 3141.592653589793;  ///< dq_pi: PI bandwidth wc [rad/s] (2 pi 500)
  double plant_dt = 1e-5;                   ///< dq_pi: RK4 step [s]; Ts/plant_dt is rounded to an integer
  double load_torque = 0.0;                 ///< dq_pi: constant load T_L [N m]
  /// dq_pi: field weakening [P1 field weakening] above this mechanical speed [rad/s]: psi_r* =
  /// psi_r_ref up to it, psi_r_ref omega_rated/|omega_m| above it (omega_m measured at each
  /// sample, psi_r* held over Ts), and i_qs* = (u + u_ff) psi_r_ref/psi_r* (paper 1 (3) at the
  /// torque T* = Kt u_total of the rated flux). 0 = off (psi_r* = psi_r_ref).
  double omega_rated = 0.0;
  /// dq_pi: speed set point [rad/s] of the moving reference omega_ref(t) = omega_set min(t/t_ramp, 1),
  /// theta_ref(t) = position_step + integral of omega_ref; the law sees x = (theta_m - theta_ref,
  /// omega_m - omega_ref) and the feed-forward u_ff of the design model (6) is added. 0 = off.
  double speed_set_point = 0.0;
  double speed_ramp_time = 1.0;             ///< dq_pi: t_ramp [s] (> 0) of the speed reference
  // Paper 2.
  double omega_r_amplitude = 70.0;   ///< omega_r(t) = A sin(w t) [rad/s]
  double omega_r_frequency = 3.0;    ///< w [rad/s]
  double psi_r_final = 0.2;          ///< psi_r(t) = P (1 - exp(-t/tau)) [Wb^2]
  double psi_r_tau = 0.01;           ///< tau [s] (> 0)
  double load_amplitude = 1.1;       ///< T_L(t) = -A for (t mod period) < period/2, else +A [N m]
  double load_period = 2.0;          ///< [s] (> 0)
  std::array<double, 2> psi0{0.001, 0.001};  ///< initial plant flux AND observer flux estimate [Wb]
  double open_loop_voltage = 100.0;    ///< open loop: u = U (cos 2 pi f t, sin 2 pi f t) [V]
  double open_loop_frequency = 5.0;    ///< f [Hz]
  /// Paper 2 (closed loops): additive white noise on T_L, one N(0, std^2) draw per sample T held
  /// over the sample ([P2 scenario]; 0 = off, the default) [N m] (>= 0).
  double load_noise_std = 0.0;
  /// Seed of the load noise: std::mt19937_64 (its output sequence is fixed by the C++ standard),
  /// 53-bit uniforms in (0, 1), Box-Muller (see scenarios_paper2.cc).
  unsigned long long seed = 1;
};

/// The built-in names of docs/scenarios.md, plus the dq-plant variants paper1-continuous-dq,
/// paper1-continuous-certified-dq and paper1-discrete-dq (plant "dq_pi") and
/// paper1-field-weakening-dq (the continuous law on the dq plant, speed set point above rated).
std::vector<std::string> builtin_scenario_names();
/// @throws InputError("unknown_scenario", "scenario", ...) for an unknown name.
ScenarioConfig builtin_scenario(const std::string& name);
/// A scenario file: {"scenario": NAME-OR-LABEL, "kind": "paper1-continuous" | "paper1-discrete" |
/// "paper2-full-state" | "paper2-observer" | "paper2-open-loop", "base": BUILTIN (optional; its
/// values are the defaults), "spec": {...}, and any field of ScenarioConfig by its name}
/// ("seed": a non-negative integer, as a JSON integer or a decimal string).
/// Numbers may be JSON numbers or decimal strings. @throws InputError naming the field
/// (e.g. "scenario.duration").
ScenarioConfig read_scenario(const Json& j);
/// A name of builtin_scenario_names() or a path to a scenario JSON file.
ScenarioConfig resolve_scenario(const std::string& name_or_path);

/// Per-sample trace: column names with units, one row per sample.
struct ScenarioTrace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Index of a column; @throws std::out_of_range if absent.
  std::size_t column(const std::string& name) const;
  std::vector<double> values(const std::string& name) const;
};

struct ScenarioResult {
  ScenarioTrace trace;
  Json summary;  ///< scenario, impl, metrics (see docs/scenarios.md)
  /// Extra values the plots need (e.g. sector-line slopes of the phase plane).
  std::vector<double> sector_slopes;        ///< outer sector lines x2 = m x1 (paper 1)
  std::vector<double> inner_sector_slopes;  ///< inner sector lines (continuous law)
};

/// Runs the scenario. `digits`: MpDyn precision of the deployment-gain computation (production
/// impls). @throws InputError for invalid specs/fields, NumericalError on plant failure.
ScenarioResult run_scenario(const ScenarioConfig& config, Impl impl, unsigned digits);

/// CSV text: header row, then rows with 17 significant digits (round-trip double).
std::string trace_csv(const ScenarioTrace& trace);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SCENARIOS_HPP
