// Per-step benchmarks of the production cores against the dynamic-Eigen baseline:
//   step/<core>/<impl>     one step on inputs prepared outside the timed loop (1024 samples
//                          cycled), DoNotOptimize on every output, counter allocs_per_step;
//   latency/<core>/<impl>  p50/p99/max [ns] of each step over 10^6 consecutive steps of a
//                          closed loop (lfence+rdtsc around each step, calibrated to ns;
//                          timer_ns is the cost of an empty timed region, included in the
//                          figures; max includes any preemption of the process).
// cores: pr_sector_discrete, pr_sector_continuous, block_control, flux_load_observer,
// motor_discrete; impls: production_float, production_double, baseline_eigen_dynamic
// (reference_float128 / reference_mp50 of the same cores: bench_reference_impls.cc).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#define IMSMC_BENCH_HAVE_TSC 1
#endif

#include "alloc_counter.hpp"
#include "step_bench.hpp"
#include "bench_inputs.hpp"
#include "production_inputs.hpp"
#include "baseline_eigen_dynamic.hpp"
#include "imsmc/production.hpp"

// ---- allocation counting (active only inside the measured regions) -------------------------
// A counting global operator new, plus (glibc) counting malloc/calloc/realloc interposers,
// because Eigen's dynamic matrices allocate through std::malloc, not operator new. Both
// forward to glibc's __libc_* entry points, so nothing is counted twice.
namespace {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_count{false};
inline void count_allocation() {
  if (g_count.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace imsmc::bench {
long allocations_counted() noexcept { return g_allocs.load(); }
void count_allocations(bool on) noexcept { g_count = on; }
}  // namespace imsmc::bench

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
  count_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  count_allocation();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  count_allocation();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"  // __libc_malloc/__libc_free pairing is correct
#endif
void* operator new(std::size_t n) {
  count_allocation();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace {

namespace prod = imsmc::production;
namespace base = imsmc::bench::baseline;

using imsmc::bench::block_control_inputs;
using imsmc::bench::kInputs;
using imsmc::bench::motor_samples;
using imsmc::bench::sector_states;

// ---- paper defaults ([P1 (40)], [P1 (47)], [P2 (1)]; 45-digit values of reference-vectors.jsonl)
const prod::Matrix<double, 2> kPhi{{{1.0, 0.00999500166625008331944642832344025}, {0.0, 0.999000499833374991668055357167656}}};
const prod::Vector<double, 2> kGamma{0.00912970651091031286512634582020593, 1.82563702934890896871348736541797941};
const prod::Vector<double, 2> kSd{10.0, 10.0902140374860260758083718206480514};
const prod::Matrix<double, 2> kDeltaD{{{91.0, 0.0}, {0.0, 91.0}}};
const prod::Matrix<double, 2> kA{{{0.0, 1.0}, {0.0, -0.1}}};
const prod::Vector<double, 2> kB{0.0, 182.655};
const prod::Vector<double, 2> kSc{1.0, 0.332543954942503556613876049546657061};  // Q = diag(1, 0.1)
const prod::Matrix<double, 2> kDeltaC{{{0.91, 0.0}, {0.0, 0.091}}};
const prod::MotorParameters<double> kMotor{14.0, 0.4, 0.377, 10.1, 0.4128, 2.0, 0.01};

Eigen::MatrixXd to_eigen(const prod::Matrix<double, 2>& m) {
  Eigen::MatrixXd e(2, 2);
  e << m[0][0], m[0][1], m[1][0], m[1][1];
  return e;
}
Eigen::VectorXd to_eigen(const prod::Vector<double, 2>& v) {
  Eigen::VectorXd e(2);
  e << v[0], v[1];
  return e;
}
Eigen::VectorXd vec2(double a, double b) {
  Eigen::VectorXd e(2);
  e << a, b;
  return e;
}

/// The `n`-state sector sweep as the production cores' scalar T takes it.
template <typename T>
std::vector<prod::Vector<T, 2>> production_sector_states(int n) {
  std::vector<prod::Vector<T, 2>> v;
  for (const auto& x : sector_states(n)) v.push_back({T(x[0]), T(x[1])});
  return v;
}

/// The same sweep as the Eigen baseline takes it.
std::vector<Eigen::VectorXd> baseline_sector_states(int n) {
  std::vector<Eigen::VectorXd> v;
  for (const auto& x : sector_states(n)) v.push_back(vec2(x[0], x[1]));
  return v;
}

// ---- adapters: one per (core, impl); each has Input, inputs(), step(const Input&) -----------
template <typename T>
struct DiscreteProd {
  using Input = prod::Vector<T, 2>;
  prod::PrSectorDiscrete<T, 2> core{prod::PrSectorDiscreteGains<T, 2>::from_design(kPhi, kGamma, kSd, kDeltaD, 0.012).gains};
  static std::vector<Input> inputs() { return production_sector_states<T>(40); }
  auto step(const Input& x) { return core.step(x); }
};
struct DiscreteBase {
  using Input = Eigen::VectorXd;
  base::PrSectorDiscrete core{to_eigen(kPhi), to_eigen(kDeltaD), to_eigen(kGamma), to_eigen(kSd).transpose(), 0.012};
  static std::vector<Input> inputs() { return baseline_sector_states(40); }
  double step(const Input& x) { return core.step(x); }
};

template <typename T>
struct ContinuousProd {
  using Input = prod::Vector<T, 2>;
  prod::PrSectorContinuous<T, 2> core{prod::PrSectorContinuousGains<T, 2>::from_design(kA, kB, kSc, kDeltaC, 45.0, 0.28).gains};
  static std::vector<Input> inputs() { return production_sector_states<T>(12); }
  auto step(const Input& x) { return core.step(x); }
};
struct ContinuousBase {
  using Input = Eigen::VectorXd;
  base::PrSectorContinuous core{to_eigen(kA), to_eigen(kDeltaC), to_eigen(kB), to_eigen(kSc).transpose(), 45.0, 0.28};
  static std::vector<Input> inputs() { return baseline_sector_states(12); }
  double step(const Input& x) { return core.step(x); }
};

template <typename T>
struct BlockProd {
  using Input = prod::BlockControlInput<T>;
  prod::BlockControl<T> core{prod::BlockControlGains<T>::from_motor(kMotor, 0.001, 0.9, 0.9, 330.0, 1.9,
                                                                     prod::BlockControlMode::kFullState).gains};
  static std::vector<Input> inputs() { return block_control_inputs<T>(); }
  auto step(const Input& in) { return core.step(in); }
};
struct BlockBase {
  using Input = base::BlockControl::Input;
  base::BlockControl core{base::Paper2(14.0, 0.4, 0.377, 10.1, 0.4128, 2.0, 0.01, 0.001), 0.9, 0.9, 330.0, 1.9};
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) {
      Eigen::VectorXd wr(3), pr(3);
      wr << s.omega, s.omega + 0.1, s.omega + 0.2;
      pr << 0.2, 0.2, 0.2;
      v.push_back({s.omega, vec2(s.ia, s.ib), vec2(s.pa, s.pb), s.TL, wr, pr});
    }
    return v;
  }
  Eigen::VectorXd step(const Input& in) { return core.step(in); }
};

template <typename T>
struct ObserverProd {
  struct Input {
    prod::FluxLoadEstimate<T> e;
    T omega, ia, ib;
  };
  prod::FluxLoadObserverGains<T> gains = prod::FluxLoadObserverGains<T>::from_motor(kMotor, 0.001, 0.5, -0.5).gains;
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) v.push_back({{T(s.omega + 1), T(s.TL), T(s.pa), T(s.pb)}, T(s.omega), T(s.ia), T(s.ib)});
    return v;
  }
  auto step(const Input& in) { return prod::FluxLoadObserver<T>::advance(gains, in.e, in.omega, in.ia, in.ib); }
};
struct ObserverBase {
  struct Input {
    base::FluxLoadObserver::Estimate e;
    double omega;
    Eigen::VectorXd i;
  };
  base::FluxLoadObserver core{base::Paper2(14.0, 0.4, 0.377, 10.1, 0.4128, 2.0, 0.01, 0.001), 0.5, -0.5};
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) v.push_back({{s.omega + 1, s.TL, vec2(s.pa, s.pb)}, s.omega, vec2(s.ia, s.ib)});
    return v;
  }
  auto step(const Input& in) { return core.step(in.e, in.omega, in.i); }
};

template <typename T>
struct MotorProd {
  struct Input {
    prod::MotorState<T> x;
    T ua, ub, TL;
  };
  prod::MotorDiscreteGains<T> gains = prod::MotorDiscreteGains<T>::from_motor(kMotor, 0.001).gains;
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples())
      v.push_back({{T(s.omega), T(s.pa), T(s.pb), T(s.ia), T(s.ib), T(s.theta)}, T(s.ua), T(s.ub), T(s.TL)});
    return v;
  }
  auto step(const Input& in) { return prod::MotorDiscrete<T>::advance(gains, in.x, in.ua, in.ub, in.TL); }
};
struct MotorBase {
  struct Input {
    base::MotorDiscrete::State x;
    Eigen::VectorXd u;
    double TL;
  };
  base::MotorDiscrete core{base::Paper2(14.0, 0.4, 0.377, 10.1, 0.4128, 2.0, 0.01, 0.001)};
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) v.push_back({{s.omega, vec2(s.pa, s.pb), vec2(s.ia, s.ib), s.theta}, vec2(s.ua, s.ub), s.TL});
    return v;
  }
  auto step(const Input& in) { return core.step(in.x, in.u, in.TL); }
};

// ---- step/<core>/<impl> ----------------------------------------------------------------------

// ---- latency/<core>/<impl>: 10^6 consecutive closed-loop steps -------------------------------
constexpr int kLatencySteps = 1000000;

/// Per-step timer: the time-stamp counter (lfence-serialised rdtsc, calibrated against
/// steady_clock) where available, else steady_clock. Returns raw ticks; ns_per_tick converts.
inline std::uint64_t ticks() {
#ifdef IMSMC_BENCH_HAVE_TSC
  _mm_lfence();
  const std::uint64_t t = __rdtsc();
  _mm_lfence();
  return t;
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}
double ns_per_tick() {
#ifdef IMSMC_BENCH_HAVE_TSC
  using clock = std::chrono::steady_clock;
  const auto c0 = clock::now();
  const std::uint64_t t0 = ticks();
  while (clock::now() - c0 < std::chrono::milliseconds(20)) {
  }
  const auto c1 = clock::now();
  const std::uint64_t t1 = ticks();
  return std::chrono::duration<double, std::nano>(c1 - c0).count() / static_cast<double>(t1 - t0);
#else
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::duration(1)).count();
#endif
}

double timer_overhead_ns(double npt) {
  std::vector<double> d(10000);
  for (auto& x : d) {
    const std::uint64_t t0 = ticks();
    const std::uint64_t t1 = ticks();
    x = static_cast<double>(t1 - t0) * npt;
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

void report(benchmark::State& state, std::vector<double>& ns, double npt) {
  for (auto& x : ns) x *= npt;  // ticks -> ns
  std::sort(ns.begin(), ns.end());
  state.counters["p50_ns"] = ns[ns.size() / 2];
  state.counters["p99_ns"] = ns[static_cast<std::size_t>(0.99 * static_cast<double>(ns.size()))];
  state.counters["max_ns"] = ns.back();
  state.counters["timer_ns"] = timer_overhead_ns(npt);
  state.counters["steps"] = static_cast<double>(ns.size());
}

/// Times `timed()` once per step of a closed loop `loop(timed)`; the loop drives the plant.
template <typename Loop>
void bm_latency(benchmark::State& state, Loop loop) {
  std::vector<double> ns(kLatencySteps);
  const double npt = ns_per_tick();
  for (auto _ : state) {
    loop([&](int k, auto&& fn) {
      const std::uint64_t t0 = ticks();
      auto out = fn();
      const std::uint64_t t1 = ticks();
      benchmark::DoNotOptimize(out);
      ns[static_cast<std::size_t>(k)] = static_cast<double>(t1 - t0);
      return out;
    });
  }
  report(state, ns, npt);
}

/// Paper-1 position loop (discrete or sampled continuous law) on the exact ZOH plant; the pi
/// step is re-applied every 3 s so the loop keeps switching.
template <typename T, bool kContinuous>
void latency_sector(benchmark::State& state) {
  bm_latency(state, [](auto&& timed) {
    using Core = std::conditional_t<kContinuous, prod::PrSectorContinuous<T, 2>, prod::PrSectorDiscrete<T, 2>>;
    Core core = [] {
      if constexpr (kContinuous) {
        return Core(prod::PrSectorContinuousGains<T, 2>::from_design(kA, kB, kSc, kDeltaC, 45.0, 0.28).gains);
      } else {
        return Core(prod::PrSectorDiscreteGains<T, 2>::from_design(kPhi, kGamma, kSd, kDeltaD, 0.012).gains);
      }
    }();
    T x0 = T(-3.14), x1 = T(0);
    for (int k = 0; k < kLatencySteps; ++k) {
      if (k % 300 == 0) x0 = T(-3.14), x1 = T(0);
      const auto out = timed(k, [&] { return core.step({x0, x1}); });
      const T n0 = T(kPhi[0][0]) * x0 + T(kPhi[0][1]) * x1 + T(kGamma[0]) * out.u;
      const T n1 = T(kPhi[1][1]) * x1 + T(kGamma[1]) * out.u;
      x0 = n0;
      x1 = n1;
    }
  });
}
template <bool kContinuous>
void latency_sector_base(benchmark::State& state) {
  bm_latency(state, [](auto&& timed) {
    base::PrSectorDiscrete d{to_eigen(kPhi), to_eigen(kDeltaD), to_eigen(kGamma), to_eigen(kSd).transpose(), 0.012};
    base::PrSectorContinuous c{to_eigen(kA), to_eigen(kDeltaC), to_eigen(kB), to_eigen(kSc).transpose(), 45.0, 0.28};
    const Eigen::MatrixXd Phi = to_eigen(kPhi);
    const Eigen::VectorXd Gamma = to_eigen(kGamma);
    Eigen::VectorXd x = vec2(-3.14, 0);
    for (int k = 0; k < kLatencySteps; ++k) {
      if (k % 300 == 0) x = vec2(-3.14, 0);
      const double u = timed(k, [&] { return kContinuous ? c.step(x) : d.step(x); });
      x = Phi * x + Gamma * u;
    }
  });
}

/// Paper-2 scenario ([P2 scenario]) with the observer-based block control on the production motor;
/// `which` selects the timed core: 0 block control, 1 observer, 2 motor.
template <typename T>
void latency_paper2(benchmark::State& state, int which) {
  bm_latency(state, [which](auto&& timed) {
    prod::BlockControl<T> ctl(prod::BlockControlGains<T>::from_motor(kMotor, 0.001, 0.9, 0.9, 330.0, 1.9,
                                                                      prod::BlockControlMode::kObserver).gains);
    prod::FluxLoadObserver<T> obs(prod::FluxLoadObserverGains<T>::from_motor(kMotor, 0.001, 0.5, -0.5).gains);
    prod::MotorDiscrete<T> plant(prod::MotorDiscreteGains<T>::from_motor(kMotor, 0.001).gains,
                                 prod::MotorState<T>{T(0), T(0.001), T(0.001), T(0), T(0), T(0)});
    for (int k = 0; k < kLatencySteps; ++k) {
      const double t = 0.001 * (k % 5000);  // restart the 5 s scenario every 5000 steps
      if (k % 5000 == 0) {
        plant.reset();
        obs.reset();
        ctl.reset();
      }
      const T w[3] = {T(70 * std::sin(3 * t)), T(70 * std::sin(3 * (t + 0.001))), T(70 * std::sin(3 * (t + 0.002)))};
      const T p[3] = {T(0.2 * (1 - std::exp(-t / 0.01))), T(0.2 * (1 - std::exp(-(t + 0.001) / 0.01))),
                      T(0.2 * (1 - std::exp(-(t + 0.002) / 0.01)))};
      const T load = T(std::fmod(t, 2.0) < 1.0 ? -1.1 : 1.1);
      const auto x = plant.state();
      const auto e = obs.estimate();
      const prod::BlockControlInput<T> in{x.omega, x.i_alpha, x.i_beta, e.psi_hat_alpha, e.psi_hat_beta, e.TL_hat,
                                          {w[0], w[1], w[2]}, {p[0], p[1], p[2]}};
      auto ctl_step = [&] { return ctl.step(in); };
      auto obs_step = [&] { return obs.step(x.omega, x.i_alpha, x.i_beta); };
      const auto u = (which == 0) ? timed(k, ctl_step) : ctl_step();
      if (which == 1) {
        timed(k, obs_step);
      } else {
        obs_step();
      }
      if (which == 2) {
        timed(k, [&] { return plant.step(u.u[0], u.u[1], load); });
      } else {
        plant.step(u.u[0], u.u[1], load);
      }
    }
  });
}
void latency_paper2_base(benchmark::State& state, int which) {
  bm_latency(state, [which](auto&& timed) {
    const base::Paper2 p2(14.0, 0.4, 0.377, 10.1, 0.4128, 2.0, 0.01, 0.001);
    base::BlockControl ctl{p2, 0.9, 0.9, 330.0, 1.9};
    const base::FluxLoadObserver obs{p2, 0.5, -0.5};
    const base::MotorDiscrete plant{p2};
    base::MotorDiscrete::State x{0, vec2(0.001, 0.001), vec2(0, 0), 0};
    base::FluxLoadObserver::Estimate e{0, 0, vec2(0.001, 0.001)};
    for (int k = 0; k < kLatencySteps; ++k) {
      const double t = 0.001 * (k % 5000);
      if (k % 5000 == 0) {
        x = {0, vec2(0.001, 0.001), vec2(0, 0), 0};
        e = {0, 0, vec2(0.001, 0.001)};
        ctl.imh = 0;
      }
      Eigen::VectorXd wr(3), pr(3);
      wr << 70 * std::sin(3 * t), 70 * std::sin(3 * (t + 0.001)), 70 * std::sin(3 * (t + 0.002));
      pr << 0.2 * (1 - std::exp(-t / 0.01)), 0.2 * (1 - std::exp(-(t + 0.001) / 0.01)), 0.2 * (1 - std::exp(-(t + 0.002) / 0.01));
      const double load = std::fmod(t, 2.0) < 1.0 ? -1.1 : 1.1;
      const base::BlockControl::Input in{x.omega, x.i, e.psi_hat, e.TL_hat, wr, pr};
      auto ctl_step = [&] { return ctl.step(in); };
      auto obs_step = [&] { return obs.step(e, x.omega, x.i); };
      const Eigen::VectorXd u = (which == 0) ? timed(k, ctl_step) : ctl_step();
      e = (which == 1) ? timed(k, obs_step) : obs_step();
      x = (which == 2) ? timed(k, [&] { return plant.step(x, u, load); }) : plant.step(x, u, load);
    }
  });
}

// The paper-2 latency benchmarks with the timed core (`which`) fixed.
template <typename T, int Which>
void latency_paper2_of(benchmark::State& state) {
  latency_paper2<T>(state, Which);
}
template <int Which>
void latency_paper2_base_of(benchmark::State& state) {
  latency_paper2_base(state, Which);
}

}  // namespace

// One benchmark per implementation of a core: production float, production double and the
// Eigen baseline.
#define IMSMC_EACH_IMPL(BENCH, core, prod_float, prod_double, base) \
  BENCH(core, "production_float", prod_float);                      \
  BENCH(core, "production_double", prod_double);                    \
  BENCH(core, "baseline_eigen_dynamic", base)

#define IMSMC_STEP_BENCH(core, impl, Adapter) BENCHMARK(imsmc::bench::bm_step<Adapter>)->Name("step/" core "/" impl)
IMSMC_EACH_IMPL(IMSMC_STEP_BENCH, "pr_sector_discrete", DiscreteProd<float>, DiscreteProd<double>, DiscreteBase);
IMSMC_EACH_IMPL(IMSMC_STEP_BENCH, "pr_sector_continuous", ContinuousProd<float>, ContinuousProd<double>,
                ContinuousBase);
IMSMC_EACH_IMPL(IMSMC_STEP_BENCH, "block_control", BlockProd<float>, BlockProd<double>, BlockBase);
IMSMC_EACH_IMPL(IMSMC_STEP_BENCH, "flux_load_observer", ObserverProd<float>, ObserverProd<double>, ObserverBase);
IMSMC_EACH_IMPL(IMSMC_STEP_BENCH, "motor_discrete", MotorProd<float>, MotorProd<double>, MotorBase);
#undef IMSMC_STEP_BENCH

#define IMSMC_LATENCY_BENCH(core, impl, fn) \
  BENCHMARK(fn)->Name("latency/" core "/" impl)->Iterations(1)->Unit(benchmark::kMillisecond)
IMSMC_EACH_IMPL(IMSMC_LATENCY_BENCH, "pr_sector_discrete", (latency_sector<float, false>),
                (latency_sector<double, false>), latency_sector_base<false>);
IMSMC_EACH_IMPL(IMSMC_LATENCY_BENCH, "pr_sector_continuous", (latency_sector<float, true>),
                (latency_sector<double, true>), latency_sector_base<true>);
IMSMC_EACH_IMPL(IMSMC_LATENCY_BENCH, "block_control", (latency_paper2_of<float, 0>), (latency_paper2_of<double, 0>),
                latency_paper2_base_of<0>);
IMSMC_EACH_IMPL(IMSMC_LATENCY_BENCH, "flux_load_observer", (latency_paper2_of<float, 1>),
                (latency_paper2_of<double, 1>), latency_paper2_base_of<1>);
IMSMC_EACH_IMPL(IMSMC_LATENCY_BENCH, "motor_discrete", (latency_paper2_of<float, 2>), (latency_paper2_of<double, 2>),
                latency_paper2_base_of<2>);
#undef IMSMC_LATENCY_BENCH
#undef IMSMC_EACH_IMPL
