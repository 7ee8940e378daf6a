// The files of one scenario run (trace.csv, plots.gp and the PNG figures, summary.json), shared
// by `imsmc simulate` and the evidence bundle.
#ifndef IMSMC_ORACLE_SCENARIO_OUTPUTS_HPP
#define IMSMC_ORACLE_SCENARIO_OUTPUTS_HPP

#include <filesystem>
#include <optional>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/scenarios/plots.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"

namespace imsmc::oracle {

struct ScenarioOutputs {
  Json summary;       ///< as written to summary.json
  PlotOutcome plots;  ///< which PNGs were written, or why plotting was skipped
  std::vector<std::string> files;  ///< every file written, relative to the directory
};

/// Writes trace.csv, plots.gp (+ PNGs when gnuplot runs) and summary.json into `dir` (which must
/// exist), each atomically. `run_time_s` goes into the summary only when given: the evidence
/// bundle leaves it out so that identical runs give identical bytes.
ScenarioOutputs write_scenario_outputs(const std::filesystem::path& dir, const ScenarioConfig& config,
                                       const ScenarioResult& result, unsigned digits,
                                       std::optional<double> run_time_s);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SCENARIO_OUTPUTS_HPP
