// gnuplot output for `imsmc simulate`: PNG figures reproducing the papers' figures from a
// scenario's trace.csv (paper 1 Fig. 2 a-f / Fig. 3 a-f, paper 2 Figs. 1, 2, 4-9).
#ifndef IMSMC_ORACLE_PLOTS_HPP
#define IMSMC_ORACLE_PLOTS_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "imsmc/oracle/scenarios/scenarios.hpp"

namespace imsmc::oracle {

/// What plotting did.
struct PlotOutcome {
  bool written = false;             ///< gnuplot ran and every PNG exists
  std::vector<std::string> files;   ///< PNG file names (relative to the directory)
  std::string reason;               ///< why plots were skipped (empty when written)
};

/// The gnuplot script (pngcairo terminal) plotting `trace.csv` of `dir` for this scenario.
/// `files` receives the PNG names it writes.
std::string gnuplot_script(const ScenarioConfig& config, const ScenarioResult& result,
                           std::vector<std::string>& files);

/// Writes plots.gp into `dir` (which must already hold trace.csv) and runs gnuplot there if it
/// is on PATH (IMSMC_GNUPLOT overrides the executable; an empty value disables plotting).
/// Never throws for a missing or failing gnuplot: the outcome says why plots were skipped.
/// Runs gnuplot on the script file `script` in `dir` (IMSMC_GNUPLOT overrides the executable;
/// an empty value disables plotting); gnuplot's output goes to `dir`/<script stem>.log, removed
/// when every file of `files` exists afterwards. Never throws for a missing or failing gnuplot.
PlotOutcome run_gnuplot(const std::filesystem::path& dir, const std::string& script,
                        const std::vector<std::string>& files);

PlotOutcome write_plots(const std::filesystem::path& dir, const ScenarioConfig& config,
                        const ScenarioResult& result);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_PLOTS_HPP
