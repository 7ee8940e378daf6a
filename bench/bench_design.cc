// Design-core speed at 50 digits (the design core's speed targets): CARE and DARE for n = 2 (< 2 ms) and
// n = 10 (< 200 ms), ZOH for n = 6 (< 1 ms). Systems are fixed: n = 2 is paper 1's position
// model; larger n use a seeded random A in [-1, 1], B = [1 ... 1]^T, Q = I (controllable).
#include <benchmark/benchmark.h>

#include <random>

#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/riccati.hpp"
#include "imsmc/reference/scalar.hpp"

namespace {

using imsmc::reference::Mat;
using imsmc::reference::Mp50;

struct BenchSystem {
  Mat<Mp50> A, B, Q;
};

BenchSystem bench_system(int n) {
  BenchSystem s;
  if (n == 2) {
    s.A = Mat<Mp50>::Zero(2, 2);
    s.A(0, 1) = Mp50(1);
    s.A(1, 1) = Mp50("-0.1");
    s.B = Mat<Mp50>::Zero(2, 1);
    s.B(1, 0) = Mp50("182.655");
    s.Q = Mat<Mp50>::Identity(2, 2) * Mp50(100);
    return s;
  }
  std::mt19937 rng(20261212u + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  s.A.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.A(i, j) = Mp50(uniform(rng));
  s.B = Mat<Mp50>::Ones(n, 1);
  s.Q = Mat<Mp50>::Identity(n, n);
  return s;
}

// Times f() once per iteration; its result is kept from the optimiser.
template <typename F>
void time_each(benchmark::State& state, F f) {
  for (auto _ : state) {
    auto result = f();
    benchmark::DoNotOptimize(result);
  }
}

void BM_CareMp50(benchmark::State& state) {
  const BenchSystem s = bench_system(static_cast<int>(state.range(0)));
  time_each(state, [&] { return imsmc::reference::care(s.A, s.B, s.Q); });
}
BENCHMARK(BM_CareMp50)->Arg(2)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_DareMp50(benchmark::State& state) {
  const BenchSystem s = bench_system(static_cast<int>(state.range(0)));
  const auto z = imsmc::reference::zoh(s.A, s.B, Mp50("0.01"));
  time_each(state, [&] { return imsmc::reference::dare(z.Phi, z.Gamma, s.Q); });
}
BENCHMARK(BM_DareMp50)->Arg(2)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_ZohMp50(benchmark::State& state) {
  const BenchSystem s = bench_system(static_cast<int>(state.range(0)));
  const Mp50 Ts(state.range(1) == 0 ? "0.000025" : "0.01");
  time_each(state, [&] { return imsmc::reference::zoh(s.A, s.B, Ts); });
}
// Ts = 2.5e-5 (40 kHz, no squaring) and Ts = 0.01.
BENCHMARK(BM_ZohMp50)->Args({6, 0})->Args({6, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
