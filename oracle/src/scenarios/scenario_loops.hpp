// Private to the scenarios room: what the closed loops of both papers share, and the loops
// themselves (scenarios_paper1.cc, scenarios_paper2.cc; run_scenario dispatches).
#ifndef IMSMC_ORACLE_SRC_SCENARIOS_SCENARIO_LOOPS_HPP
#define IMSMC_ORACLE_SRC_SCENARIOS_SCENARIO_LOOPS_HPP

#include <string>
#include <vector>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/production.hpp"

namespace imsmc::oracle::scenario_loops {

/// @throws NumericalError on a production fault status (saturation is not a fault).
void check_status(production::Status st, double t);

/// A value as the controller under `impl` saw it (the float cores round their double inputs
/// once): the columns `imsmc check` reads carry these, so that a trace replays exactly.
inline double as_seen(Impl impl, double v) {
  return impl == Impl::kFloat ? static_cast<double>(static_cast<float>(v)) : v;
}

/// Samples covering [0, duration): round(duration / period); @throws InputError outside [1, 5e6].
std::size_t sample_count(double duration, double period, const std::string& field);

ScenarioResult run_paper1(const ScenarioConfig& c, Impl impl, unsigned digits);
ScenarioResult run_paper2(const ScenarioConfig& c, Impl impl, unsigned digits);
ScenarioResult run_paper2_open_loop(const ScenarioConfig& c);

}  // namespace imsmc::oracle::scenario_loops

#endif  // IMSMC_ORACLE_SRC_SCENARIOS_SCENARIO_LOOPS_HPP
