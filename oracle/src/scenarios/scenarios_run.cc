// run_scenario: the dispatch to the closed loops of each paper (scenarios_paper1.cc,
// scenarios_paper2.cc) and what they share (scenario_loops.hpp).
#include <cmath>
#include <optional>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"
#include "scenario_loops.hpp"

namespace imsmc::oracle {
namespace scenario_loops {

void check_status(production::Status st, double t) {
  if (st != production::Status::kOk && st != production::Status::kSaturated) {
    throw NumericalError(std::string("production core fault ") + production::to_string(st) + " at t = " +
                         std::to_string(t) + " s");
  }
}

/// Samples covering [0, duration): round(duration / period).
std::size_t sample_count(double duration, double period, const std::string& field) {
  const double n = std::round(duration / period);
  if (!(n >= 1.0) || n > 5e6) throw InputError("out_of_range", field, "duration / period must be in [1, 5e6]");
  return static_cast<std::size_t>(n);
}

}  // namespace scenario_loops

ScenarioResult run_scenario(const ScenarioConfig& config, Impl impl, unsigned digits) {
  // The MpDyn reference laws compute their design and every step at `digits`.
  std::optional<reference::ScopedDigits> scoped;
  if (impl == Impl::kReferenceMpDyn) scoped.emplace(digits);
  switch (config.kind) {
    case ScenarioKind::kPaper1Continuous:
    case ScenarioKind::kPaper1Discrete:
      return scenario_loops::run_paper1(config, impl, digits);
    case ScenarioKind::kPaper2FullState:
    case ScenarioKind::kPaper2Observer:
      return scenario_loops::run_paper2(config, impl, digits);
    case ScenarioKind::kPaper2OpenLoop:
      return scenario_loops::run_paper2_open_loop(config);
  }
  throw NumericalError("unknown scenario kind");
}

}  // namespace imsmc::oracle
