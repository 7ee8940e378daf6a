// Per-step benchmarks of the high-precision reference laws, the slow end of the speed goals'
// ratios (production_double vs reference_mp50 >= 1000x):
//   step/<core>/reference_float128   reference function at reference::Float128 (binary128)
//   step/<core>/reference_mp50       reference function at reference::Mp50 (50 decimal digits)
// cores: pr_sector_discrete, pr_sector_continuous, block_control, flux_load_observer,
// motor_discrete (same names and shape as bench_production.cc).
//
// Shape, as in bench_production.cc: 1024 inputs prepared outside the timed loop and cycled,
// DoNotOptimize on every output. The inputs are the production benchmarks' inputs: the same
// generator (mt19937_64 seeded 20261212, the same uniform ranges in the same draw order),
// each double converted exactly to the reference scalar. The designs are the paper
// configurations the production benchmarks' gains come from (oracle/paper_specs.hpp), designed
// once by the reference at that scalar outside the timed loop; per-design constants the API
// takes as arguments (Paper2Constants) are also computed once, those it computes itself
// (paper2_discrete_step's exp) are part of its step.
//
// allocs_per_step is counted with the program's one counting allocator (alloc_counter.hpp):
// the reference at Mp50 and Float128 is not allocation-free where it uses dynamic Eigen
// temporaries (the PR-sector laws), which is one reason the production exists.
#include <benchmark/benchmark.h>

#include "alloc_counter.hpp"
#include "step_bench.hpp"
#include "bench_inputs.hpp"

#include <cstddef>
#include <random>
#include <vector>

#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/observers.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace {

namespace ref = imsmc::reference;
namespace oracle = imsmc::oracle;

using imsmc::bench::kInputs;
using imsmc::bench::motor_samples;

template <typename T>
ref::Vec<T> vec2(double a, double b) {
  ref::Vec<T> v(2);
  v << T(a), T(b);
  return v;
}

/// The production benchmarks' sector-law states (bench_inputs.hpp), exactly in T.
template <typename T>
std::vector<ref::Vec<T>> sector_inputs(double hi2) {
  std::vector<ref::Vec<T>> v;
  for (const auto& x : imsmc::bench::sector_states(hi2)) v.push_back(vec2<T>(x[0], x[1]));
  return v;
}

template <typename T>
ref::BlockControlSpec<T> paper2_spec(ref::BlockControlMode mode) {
  ref::BlockControlSpec<T> spec =
      oracle::read_block_control_spec<T>(oracle::parse_json_exact(oracle::kPaper2BlockControlSpec));
  spec.mode = mode;
  return spec;
}

/// The paper-2 reference design in `kMode` and its constants (ref::paper2_constants): what the
/// block control and observer adapters step with, formed once per adapter outside the timed loop.
template <typename T, ref::BlockControlMode kMode>
struct Paper2Reference {
  ref::BlockControlSpec<T> spec = paper2_spec<T>(kMode);
  ref::Paper2Constants<T> constants = ref::paper2_constants(spec.motor, spec.T_s);
};

// ---- adapters: one per (core, scalar); each has Input, inputs(), step(const Input&) ---------
/// Printed discrete law (no hysteresis; DiscreteProd uses hysteresis = false), paper 1 sec. 5.
template <typename T>
struct DiscreteRef {
  using Input = ref::Vec<T>;
  ref::DiscreteSectorDesign<T> design = ref::design_discrete_sector(
      oracle::read_discrete_sector_spec<T>(oracle::parse_json_exact(oracle::kPaper1DiscreteSpec)));
  static std::vector<Input> inputs() { return sector_inputs<T>(40); }
  auto step(const Input& x) { return ref::pr_sector_discrete_step(design, x); }
};

/// Continuous law with Q = diag(1, 0.1) (the S, Delta of ContinuousProd), K = 45, alpha = 0.28.
/// The sigma state is carried from step to step, as the production core carries it.
template <typename T>
struct ContinuousRef {
  using Input = ref::Vec<T>;
  ref::ContinuousSectorDesign<T> design = ref::design_continuous_sector(oracle::read_continuous_sector_spec<T>(
      oracle::parse_json_exact(oracle::kPaper1ContinuousCertifiedSpec)));
  int sigma = 0;
  static std::vector<Input> inputs() { return sector_inputs<T>(12); }
  auto step(const Input& x) {
    auto out = ref::pr_sector_continuous_step(design, x, sigma);
    sigma = out.sigma;
    return out;
  }
};

/// Full-state block control (BlockProd: kFullState, k1 = k2 = 0.9, u0 = 330, g = 1.9), with
/// the current-magnitude observer state Im_hat carried from step to step as the core does.
template <typename T>
struct BlockRef : Paper2Reference<T, ref::BlockControlMode::kFullState> {
  struct Input {
    ref::BlockControlInput<T> in;
    ref::BlockControlRefs<T> refs;
  };
  T Im_hat = T(0);
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) {
      Input i;
      i.in.omega = T(s.omega);
      i.in.psi << T(s.pa), T(s.pb);
      i.in.i << T(s.ia), T(s.ib);
      i.in.TL = T(s.TL);
      i.in.Im_hat = T(0);
      // BlockProd<double> forms w + 0.1, w + 0.2 in double; the same values here.
      i.refs.omega_r = {T(s.omega), T(s.omega + 0.1), T(s.omega + 0.2)};
      i.refs.psi_r = {T(0.2), T(0.2), T(0.2)};
      v.push_back(i);
    }
    return v;
  }
  // The prepared inputs stay untouched: each step copies its input into `work`, whose vectors
  // already have their size (Eigen then reuses the storage: no allocation in the timed loop),
  // and sets the carried Im_hat.
  ref::BlockControlInput<T> work = [] {
    ref::BlockControlInput<T> w;
    w.psi.resize(2);
    w.i.resize(2);
    return w;
  }();
  auto step(const Input& in) {
    work = in.in;
    work.Im_hat = Im_hat;
    auto out = ref::block_control_step(this->spec, this->constants, work, in.refs);
    Im_hat = out.Im_hat_next;
    return out;
  }
};

/// Flux/load observer (15), l1 = 0.5, l2 = -0.5 (ObserverProd).
template <typename T>
struct ObserverRef : Paper2Reference<T, ref::BlockControlMode::kObserver> {
  struct Input {
    ref::FluxLoadEstimate<T> e;
    T omega;
    ref::AlphaBetaVec<T> i;
  };
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) {
      Input i;
      i.e.omega_hat = T(s.omega + 1);
      i.e.TL_hat = T(s.TL);
      i.e.psi_hat << T(s.pa), T(s.pb);
      i.omega = T(s.omega);
      i.i << T(s.ia), T(s.ib);
      v.push_back(i);
    }
    return v;
  }
  auto step(const Input& in) {
    return ref::flux_load_observer_step(this->spec, this->constants, in.omega, in.i, in.e);
  }
};

/// Discrete motor model, paper 2 eq. (4) corrected (MotorProd), Ts = 0.001 s.
template <typename T>
struct MotorRef {
  struct Input {
    ref::MotorState2<T> x;
    ref::Voltage2<T> u;
    T TL;
  };
  ref::MotorParams<T> motor = paper2_spec<T>(ref::BlockControlMode::kFullState).motor;
  T Ts = paper2_spec<T>(ref::BlockControlMode::kFullState).T_s;
  static std::vector<Input> inputs() {
    std::vector<Input> v;
    for (const auto& s : motor_samples()) {
      v.push_back({{T(s.omega), T(s.pa), T(s.pb), T(s.ia), T(s.ib), T(s.theta)}, {T(s.ua), T(s.ub)}, T(s.TL)});
    }
    return v;
  }
  auto step(const Input& in) { return ref::paper2_discrete_step(motor, Ts, in.x, in.u, in.TL); }
};


}  // namespace

#define IMSMC_REF_BENCH(core, Adapter)                                                           \
  BENCHMARK(imsmc::bench::bm_step<Adapter<ref::Float128>>)->Name("step/" core "/reference_float128"); \
  BENCHMARK(imsmc::bench::bm_step<Adapter<ref::Mp50>>)->Name("step/" core "/reference_mp50")
IMSMC_REF_BENCH("pr_sector_discrete", DiscreteRef);
IMSMC_REF_BENCH("pr_sector_continuous", ContinuousRef);
IMSMC_REF_BENCH("block_control", BlockRef);
IMSMC_REF_BENCH("flux_load_observer", ObserverRef);
IMSMC_REF_BENCH("motor_discrete", MotorRef);
#undef IMSMC_REF_BENCH
