// main() of imsmc_bench: runs the selected benchmarks with the reporter chosen by
// --benchmark_format (console or json; csv takes the library's own path, without summary;
// --benchmark_out gets the library's file reporter), then prints the speed-goal summary of the
// per-step benchmarks (docs/benchmarks.md): for every core of step/<core>/<impl>, the production_double time and
// the ratios the goals are stated in. The summary goes to stdout after a console report and to
// stderr after a json report, so that a machine-readable stdout stays parseable.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

/// Times [ns] and allocation counters of one step/<core>/<impl> benchmark.
struct StepTimes {
  std::vector<double> repetitions_ns;  // one per repetition (iteration runs)
  double median_ns = -1;               // the median aggregate, when repetitions were run
  double allocs_per_step = 0;          // the largest over the runs
  double time_ns() const {
    if (median_ns >= 0) return median_ns;
    if (repetitions_ns.empty()) return -1;
    std::vector<double> v = repetitions_ns;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
};

/// Forwards everything to the reporter the flags asked for and keeps the step/ results.
class GoalsReporter : public benchmark::BenchmarkReporter {
 public:
  explicit GoalsReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner) : inner_(std::move(inner)) {}

  bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const std::string name = run.run_name.str();
      if (name.rfind("step/", 0) != 0) continue;
      const double ns = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e9;
      StepTimes& t = times_[name];
      const bool aggregate = run.run_type == Run::RT_Aggregate;
      if (aggregate && run.aggregate_name == "median") t.median_ns = ns;
      if (!aggregate) t.repetitions_ns.push_back(ns);
      // With --benchmark_report_aggregates_only only the aggregates arrive: read the counter
      // from the mean and median too (never from stddev or cv).
      const auto allocs = run.counters.find("allocs_per_step");
      if (allocs != run.counters.end() && (!aggregate || run.aggregate_name == "mean" || run.aggregate_name == "median")) {
        t.allocs_per_step = std::max(t.allocs_per_step, allocs->second.value);
      }
    }
    inner_->ReportRuns(runs);
  }

  void Finalize() override {
    inner_->Finalize();
    print_summary();
  }

  bool console = true;

 private:
  double time_of(const std::string& core, const std::string& impl) const {
    const auto it = times_.find("step/" + core + "/" + impl);
    return it == times_.end() ? -1 : it->second.time_ns();
  }

  void print_summary() const {
    std::vector<std::string> cores;
    for (const auto& [name, t] : times_) {
      const std::string rest = name.substr(5);
      const std::string core = rest.substr(0, rest.find('/'));
      if (std::find(cores.begin(), cores.end(), core) == cores.end()) cores.push_back(core);
    }
    if (cores.empty()) return;
    std::FILE* out = console ? stdout : stderr;
    std::fflush(stdout);
    std::fprintf(out,
                 "\nSpeed goals, real time per step%s:\n"
                 "  production_double >= 10x faster than baseline_eigen_dynamic and >= 1000x faster than\n"
                 "  reference_mp50; production_float no slower than production_double; 0 allocations per step.\n"
                 "  A ratio is time(other impl) / time(production_double); '-' = not run (filtered out).\n\n",
                 has_medians() ? " (median of the repetitions)" : " (one run each: use --benchmark_repetitions for medians)");
    std::fprintf(out, "  %-22s %12s %14s %17s %15s %12s  %s\n", "core", "double [ns]", "float/double",
                 "baseline/double", "mp50/double", "allocs/step", "goals");
    for (const std::string& core : cores) {
      const double d = time_of(core, "production_double");
      const double f = time_of(core, "production_float");
      const double b = time_of(core, "baseline_eigen_dynamic");
      const double m = time_of(core, "reference_mp50");
      double allocs = 0;
      bool allocs_known = false;
      for (const char* impl : {"production_double", "production_float"}) {
        const auto it = times_.find("step/" + core + "/" + impl);
        if (it != times_.end()) {
          allocs = std::max(allocs, it->second.allocs_per_step);
          allocs_known = true;
        }
      }
      auto ratio = [&](double other) { return (other > 0 && d > 0) ? other / d : -1.0; };
      auto cell = [](double v, const char* fmt) {
        char buf[32];
        if (v < 0) return std::string("-");
        std::snprintf(buf, sizeof buf, fmt, v);
        return std::string(buf);
      };
      std::string verdict;
      bool all_known = d > 0 && f > 0 && b > 0 && m > 0 && allocs_known;
      bool met = true;
      if (d > 0 && f > 0) met &= f <= d;
      if (b > 0 && d > 0) met &= b / d >= 10;
      if (m > 0 && d > 0) met &= m / d >= 1000;
      if (allocs_known) met &= allocs == 0;
      verdict = !met ? "MISSED" : (all_known ? "met" : "met so far (not all impls run)");
      std::fprintf(out, "  %-22s %12s %14s %17s %15s %12s  %s\n", core.c_str(), cell(d, "%.2f").c_str(),
                   cell(d > 0 && f > 0 ? f / d : -1, "%.2f").c_str(), cell(ratio(b), "%.1fx").c_str(),
                   cell(ratio(m), "%.0fx").c_str(), allocs_known ? cell(allocs, "%g").c_str() : "-",
                   verdict.c_str());
    }
    std::fflush(out);
  }

  bool has_medians() const {
    return std::any_of(times_.begin(), times_.end(), [](const auto& e) { return e.second.median_ns >= 0; });
  }

  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::map<std::string, StepTimes> times_;
};

/// The value of --benchmark_format (console if absent), read before benchmark::Initialize.
std::string format_flag(int argc, char** argv) {
  const char* prefix = "--benchmark_format=";
  std::string format = "console";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) == 0) format = argv[i] + std::strlen(prefix);
  }
  return format;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string format = format_flag(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (format != "console" && format != "json") {  // csv (deprecated upstream): the library's own path, no summary
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  }
  std::unique_ptr<benchmark::BenchmarkReporter> inner;
  if (format == "json") {
    inner = std::make_unique<benchmark::JSONReporter>();
  } else {
    // Colour only on a terminal (the library's default reporter does the same with --benchmark_color=auto).
    inner = std::make_unique<benchmark::ConsoleReporter>(isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_Color
                                                                                : benchmark::ConsoleReporter::OO_None);
  }
  GoalsReporter reporter(std::move(inner));
  reporter.console = format == "console";
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
