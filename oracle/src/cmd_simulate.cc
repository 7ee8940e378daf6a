// `imsmc simulate SCENARIO [--out DIR] [--impl reference|double|float] [--digits N]`
// (architecture.md): runs a paper scenario or a scenario file and writes trace.csv, summary.json,
// plots.gp and the PNG figures into DIR, atomically (a failed run leaves no DIR behind).
#include <chrono>
#include <iostream>

#include "imsmc/oracle/commands.hpp"
#include "imsmc/oracle/contract.hpp"
#include "imsmc/oracle/plots.hpp"
#include "imsmc/oracle/scenarios.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

int run_simulate(const SimulateOptions& options) {
  const Impl impl = parse_impl(options.impl);
  const ScenarioConfig config = resolve_scenario(options.scenario);
  if (config.kind == ScenarioKind::kPaper2OpenLoop && impl != Impl::kReference) {
    throw InputError("invalid_value", "impl", "paper2-open-loop has no controller: use --impl reference");
  }
  const auto start = std::chrono::steady_clock::now();
  ScenarioResult result = run_scenario(config, impl, options.digits);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  StagedDirectory out(options.out_dir);
  write_file_atomic(out.staging() / "trace.csv", trace_csv(result.trace));
  const PlotOutcome plots = write_plots(out.staging(), config, result);
  Json summary = result.summary;
  summary["run_time_s"] = seconds;
  summary["digits"] = options.digits;
  summary["trace"] = {{"file", "trace.csv"}, {"rows", result.trace.rows.size()}, {"columns", result.trace.columns}};
  summary["plots"] = {{"written", plots.written}, {"files", plots.files}, {"script", "plots.gp"}};
  if (!plots.written) summary["plots"]["skipped"] = plots.reason;
  write_file_atomic(out.staging() / "summary.json", summary.dump(2) + "\n");
  out.commit();
  std::cout << summary.dump(2) << "\n";
  if (!plots.written) std::cerr << "imsmc simulate: plots skipped: " << plots.reason << "\n";
  return kExitOk;
}

}  // namespace imsmc::oracle
