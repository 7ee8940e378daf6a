// Speed of the oracle itself: one-step comparisons per second of the discrete
// PR-sector law (production double against the float128 reference, with the tolerances and the
// boundary classification), through the campaign driver.
//   compare/pr_sector_discrete/double/cases:N/threads:T   a whole campaign of N cases on T
//       threads (wall time; items/s = comparisons per second). Goal: >= 200 000 per second per
//       core; cost linear in N (the N = 2^12..2^16 rows, and the fitted complexity);
//       2 threads >= 1.8x one thread.
//   compare/closed_loop/pr_sector_discrete/double: one 300-step closed-loop trajectory per
//       iteration (items/s = judged steps per second).
#include <benchmark/benchmark.h>

#include "imsmc/oracle/diff/diff.hpp"

namespace {

using imsmc::oracle::CoreBinding;

void bm_campaign(benchmark::State& state) {
  std::vector<std::unique_ptr<CoreBinding>> bindings;
  bindings.push_back(imsmc::oracle::make_pr_sector_discrete_binding(false));
  const auto cases = static_cast<std::uint64_t>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto summary = imsmc::oracle::run_campaign(bindings, "all", cases, seed++, {}, threads, {});
    benchmark::DoNotOptimize(summary);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(bm_campaign)
    ->Name("compare/pr_sector_discrete/double")
    ->ArgNames({"cases", "threads"})
    ->ArgsProduct({{1 << 12, 1 << 14, 1 << 16}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void bm_one_step(benchmark::State& state) {
  const auto binding = imsmc::oracle::make_pr_sector_discrete_binding(false);
  std::uint64_t index = 0;
  for (auto _ : state) {
    auto v = binding->run_case(7, index++);
    benchmark::DoNotOptimize(v.verdict);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(bm_one_step)->Name("compare/pr_sector_discrete/double/one_case");

void bm_closed_loop(benchmark::State& state) {
  const auto binding = imsmc::oracle::make_closed_loop_sector_binding(true, false);
  std::uint64_t index = 0;
  for (auto _ : state) {
    auto v = binding->run_case(7, index++);
    benchmark::DoNotOptimize(v.verdict);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * binding->samples_per_case()));
}
BENCHMARK(bm_closed_loop)->Name("compare/closed_loop/pr_sector_discrete/double")->Unit(benchmark::kMillisecond);

}  // namespace
