// `imsmc simulate SCENARIO [--out DIR] [--impl reference|double|float] [--digits N]`
// runs a paper scenario or a scenario file and writes trace.csv, spec.json (the spec of the
// controller, for `imsmc check --spec DIR/spec.json --trace DIR/trace.csv`), summary.json,
// plots.gp and the PNG figures into DIR, atomically (a failed run leaves no DIR behind).
#include <chrono>
#include <iostream>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/scenarios/scenario_outputs.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

ScenarioOutputs write_scenario_outputs(const std::filesystem::path& dir, const ScenarioConfig& config,
                                       const ScenarioResult& result, unsigned digits,
                                       std::optional<double> run_time_s) {
  ScenarioOutputs out;
  write_file_atomic(dir / "trace.csv", trace_csv(result.trace));
  const bool has_controller = config.kind != ScenarioKind::kPaper2OpenLoop;
  if (has_controller) write_file_atomic(dir / "spec.json", config.spec.dump(2) + "\n");
  out.plots = write_plots(dir, config, result);
  out.summary = result.summary;
  if (run_time_s) out.summary["run_time_s"] = *run_time_s;
  out.summary["digits"] = digits;
  out.summary["trace"] = {{"file", "trace.csv"}, {"rows", result.trace.rows.size()}, {"columns", result.trace.columns}};
  out.summary["plots"] = {{"written", out.plots.written}, {"files", out.plots.files}, {"script", "plots.gp"}};
  if (has_controller) out.summary["spec_file"] = "spec.json";
  if (!out.plots.written) out.summary["plots"]["skipped"] = out.plots.reason;
  write_file_atomic(dir / "summary.json", out.summary.dump(2) + "\n");
  out.files = {"trace.csv", "plots.gp"};
  if (has_controller) out.files.push_back("spec.json");
  if (std::filesystem::exists(dir / "plots.log")) out.files.push_back("plots.log");  // gnuplot failed
  if (out.plots.written) out.files.insert(out.files.end(), out.plots.files.begin(), out.plots.files.end());
  out.files.push_back("summary.json");
  return out;
}

int run_simulate(const SimulateOptions& options) {
  const Impl impl = parse_impl(options.impl);
  const ScenarioConfig config = resolve_scenario(options.scenario);
  if (config.kind == ScenarioKind::kPaper2OpenLoop && impl != Impl::kReference) {
    throw InputError("invalid_value", "impl", "paper2-open-loop has no controller: use --impl reference");
  }
  StagedDirectory out(options.out_dir, options.force);  // refuses a bad --out before the run
  const auto start = std::chrono::steady_clock::now();
  ScenarioResult result = run_scenario(config, impl, options.digits);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const ScenarioOutputs written = write_scenario_outputs(out.staging(), config, result, options.digits, seconds);
  out.commit();
  std::cout << written.summary.dump(2) << "\n";
  if (!written.plots.written) std::cerr << "imsmc simulate: plots skipped: " << written.plots.reason << "\n";
  return kExitOk;
}

}  // namespace imsmc::oracle
