// Throughput of `imsmc check` (streaming trace check): rows judged per second for the discrete
// PR-sector law in double, reading, splitting, parsing and judging each row against the float128
// reference with its tolerances, as the CLI does (without the report).
//   check/pr_sector_discrete/double/rows:N/threads:T   one check of an N-row trace file
//       (wall time; items/s = rows per second). Goal: >= 300 000 rows per second per core.
// The trace is the production double law in closed loop on the design model (6) with ZOH
// (paper 1 discrete scenario, x0 = (-3.14, 0)), restarted every 300 samples, as hex floats.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include "imsmc/oracle/check/trace_check.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"

namespace {

namespace oracle = imsmc::oracle;

/// Writes an N-row discrete trace to a temporary file (once per process and N; removed at exit)
/// and returns its path.
std::string discrete_trace_file(std::int64_t rows) {
  struct Removed {
    std::filesystem::path path;
    ~Removed() { std::filesystem::remove(path); }
  };
  static std::map<std::int64_t, Removed> written;
  const auto path = std::filesystem::temp_directory_path() /
                    ("imsmc_bench_check_" + std::to_string(::getpid()) + "_" + std::to_string(rows) + ".csv");
  if (written.count(rows) != 0) return path.string();
  imsmc::reference::ScopedDigits digits(50);
  const auto records = oracle::deploy(oracle::parse_json_exact(oracle::kPaper1DiscreteSpec), "").records;
  imsmc::production::PrSectorDiscrete<double, 2> law(oracle::discrete_sector_gains<double, 2>(records[0]));
  // Phi, Gamma of the design model (6) with a_f = 0.1, b = 182.655, T = 0.01 (closed form).
  const double a = 0.1, b = 182.655, T = 0.01, e = std::exp(-a * T);
  const double phi01 = (1 - e) / a, phi11 = e, g0 = b * (T - (1 - e) / a) / a, g1 = b * (1 - e) / a;
  const std::string tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << "k,x1,x2,u\n";
    double x1 = -3.14, x2 = 0;
    for (std::int64_t k = 0; k < rows; ++k) {
      if (k % 300 == 0) x1 = -3.14, x2 = 0;
      const double u = law.step({x1, x2}).u;
      out << k << ',' << imsmc::reference::to_hex(x1) << ',' << imsmc::reference::to_hex(x2) << ','
          << imsmc::reference::to_hex(u) << '\n';
      const double n1 = x1 + phi01 * x2 + g0 * u, n2 = phi11 * x2 + g1 * u;
      x1 = n1, x2 = n2;
    }
  }
  std::filesystem::rename(tmp, path);
  written[rows].path = path;
  return path.string();
}

void bm_check(benchmark::State& state) {
  const std::string path = discrete_trace_file(state.range(0));
  const oracle::Json spec = oracle::parse_json_exact(oracle::kPaper1DiscreteSpec);
  const auto threads = static_cast<unsigned>(state.range(1));
  for (auto _ : state) {
    oracle::TraceReader reader(path);
    const oracle::TraceCheck checked = oracle::check_trace(spec, reader, "double", threads);
    if (checked.tally.mismatch != 0) state.SkipWithError("the faithful trace mismatches");
    benchmark::DoNotOptimize(checked.tally.match);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(bm_check)
    ->Name("check/pr_sector_discrete/double")
    ->ArgNames({"rows", "threads"})
    ->ArgsProduct({{1 << 16, 1 << 19}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
