// Production-core inputs built from the shared benchmark samples (bench_inputs.hpp), for the
// benchmark's production adapters and for tests/production's vectoriser bit-identity test, which
// replays exactly the samples the benchmark times.
#ifndef IMSMC_BENCH_PRODUCTION_INPUTS_HPP
#define IMSMC_BENCH_PRODUCTION_INPUTS_HPP

#include <vector>

#include "bench_inputs.hpp"
#include "imsmc/production/block_control.hpp"

namespace imsmc::bench {

/// Block-control inputs from motor_samples(): the measured state, speed references
/// omega, omega + 0.1, omega + 0.2 rad/s and a flux-magnitude reference of 0.2 Wb.
template <typename T>
std::vector<production::BlockControlInput<T>> block_control_inputs() {
  std::vector<production::BlockControlInput<T>> v;
  for (const auto& s : motor_samples()) {
    const T w = T(s.omega), p = T(0.2);
    v.push_back({w, T(s.ia), T(s.ib), T(s.pa), T(s.pb), T(s.TL), {w, T(w + 0.1), T(w + 0.2)}, {p, p, p}});
  }
  return v;
}

}  // namespace imsmc::bench

#endif  // IMSMC_BENCH_PRODUCTION_INPUTS_HPP
