// The per-step benchmark loop shared by every implementation of a core: inputs prepared outside
// the timed loop and cycled, DoNotOptimize on every output, allocations per step counted.
#ifndef IMSMC_BENCH_STEP_BENCH_HPP
#define IMSMC_BENCH_STEP_BENCH_HPP

#include <benchmark/benchmark.h>

#include <cstddef>

#include "alloc_counter.hpp"
#include "bench_inputs.hpp"

namespace imsmc::bench {

/// step/<core>/<impl>: `Adapter` has `static std::vector<Input> inputs()` (kInputs of them)
/// and `step(const Input&)`.
template <typename Adapter>
void bm_step(benchmark::State& state) {
  Adapter a;
  const auto inputs = Adapter::inputs();
  std::size_t k = 0;
  AllocationScope allocations;
  for (auto _ : state) {
    auto out = a.step(inputs[k]);
    benchmark::DoNotOptimize(out);
    k = (k + 1) & (kInputs - 1);
  }
  state.counters["allocs_per_step"] = allocations.per_step(static_cast<long long>(state.iterations()));
}

}  // namespace imsmc::bench

#endif  // IMSMC_BENCH_STEP_BENCH_HPP
