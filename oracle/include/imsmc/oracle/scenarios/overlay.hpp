// Production against reference for one scenario (docs/scenarios.md, "Production against the
// reference"): the scenario run with the float and the double production cores and with the
// reference laws at MpDyn, overlay figures of the scenario's main signals, a deviation figure
// |production - reference| on a log axis, and the largest deviation per signal and scalar.
#ifndef IMSMC_ORACLE_SCENARIOS_OVERLAY_HPP
#define IMSMC_ORACLE_SCENARIOS_OVERLAY_HPP

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/scenarios/plots.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"

namespace imsmc::oracle {

/// One compared signal: its trace column (with unit) and a short name for legends.
struct OverlaySignal {
  std::string column;  ///< e.g. "x1 [rad]"
  std::string name;    ///< e.g. "x1 = theta - theta_ref"
};

/// The largest |production - reference| of one signal under one production scalar.
struct SignalDeviation {
  std::string column;         ///< the signal's trace column (with unit)
  std::string impl;           ///< "double" or "float"
  double max_abs = 0;         ///< max over all samples of |production - reference| [signal unit]
  double t_at_max = 0;        ///< time of that maximum [s]
  double max_abs_agreed = 0;  ///< the same maximum over the samples before the first decision divergence
  double scale = 0;           ///< S = max over the samples of |reference| [signal unit]
  double bound = 0;           ///< N * kOverlayBudgetUlps * u_F * S (docs/scenarios.md) [signal unit]
};

/// Per-sample budget in units of u_F * S (the derivation is in docs/scenarios.md).
constexpr double kOverlayBudgetUlps = 32.0;

/// The three runs of one scenario and their comparison.
struct OverlayResult {
  ScenarioResult reference, production_double, production_float;
  std::vector<OverlaySignal> signals;
  std::string decision;  ///< the trace column of the discrete decision compared ("sigma", "saturated")
  /// Per scalar ("double", "float"): the time of the first sample whose decision differs from
  /// the reference's, if any [s].
  std::optional<double> divergence_double, divergence_float;
  std::vector<SignalDeviation> deviations;  ///< signals x {double, float}, in that order
  unsigned digits = 0;                      ///< MpDyn digits of the reference and the deployment
};

/// True for the scenarios that run a controller (every kind except kPaper2OpenLoop).
bool scenario_has_controller(const ScenarioConfig& config);

/// Runs `config` with Impl::kReferenceMpDyn, kDouble and kFloat at `digits` and compares the
/// signals. Precondition: scenario_has_controller(config). @throws as run_scenario.
OverlayResult run_overlay(const ScenarioConfig& config, unsigned digits);

/// {"reference", "digits", "decision", "divergence": {"double", "float"}, "deviations": [...]}:
/// every number of the comparison (times in s, deviations in the signal's unit).
Json overlay_json(const OverlayResult& result);

/// One report cell from overlay_json's value: per signal the largest |impl - reference| with
/// its bound, and the first decision difference. `impl`: "double" or "float".
std::string overlay_summary(const Json& deviations, const std::string& impl);

/// What write_overlay_outputs wrote.
struct OverlayOutputs {
  PlotOutcome plots;
  std::vector<std::string> files;  ///< every file written, relative to the directory
  Json deviations;                 ///< overlay_json of the result
};

/// Writes overlay.csv (t and each signal for reference, double, float), overlay.gp (+ the PNGs
/// when gnuplot runs, see write_plots) and deviation.json into `dir` (created if absent).
OverlayOutputs write_overlay_outputs(const std::filesystem::path& dir, const ScenarioConfig& config,
                                     const OverlayResult& result);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SCENARIOS_OVERLAY_HPP
