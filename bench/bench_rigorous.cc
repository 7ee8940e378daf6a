// Cost of the rigorous enclosures (docs/rigorous.md) against the 50-digit one-step reference
// evaluation they would replace in a comparison, on the same samples:
//   compare/rigorous/<core>/double      one enclosure of the deployed law (gains double)
//   compare/rigorous/<core>/reference50 one step of the reference at 50 digits (MpDyn)
// items/s = steps per second. Goal (docs/rigorous.md): the enclosure at most 20x the reference.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_inputs.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace {

namespace rig = imsmc::oracle::rigorous;
using imsmc::reference::MpDyn;

imsmc::oracle::Json spec_of(const char* text) { return imsmc::oracle::parse_json_exact(text); }

void bm_enclose_discrete(benchmark::State& state) {
  const imsmc::reference::ScopedDigits digits(50);
  const auto g = rig::deployed_coefficients(spec_of(imsmc::oracle::kPaper1DiscreteSpec), "spec",
                                            rig::GainsScalar::kDouble, imsmc::oracle::Core::kPrSectorDiscrete);
  const auto states = imsmc::bench::sector_states(40);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& x = states[k++ & (imsmc::bench::kInputs - 1)];
    auto e = rig::enclose_pr_sector_discrete(g, rig::SectorInput{{x[0], x[1]}, 0});
    benchmark::DoNotOptimize(e.precision_bits);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(bm_enclose_discrete)->Name("compare/rigorous/pr_sector_discrete/double");

void bm_reference_discrete(benchmark::State& state) {
  const imsmc::reference::ScopedDigits digits(50);
  const auto design = imsmc::reference::design_discrete_sector(
      imsmc::oracle::read_discrete_sector_spec<MpDyn>(spec_of(imsmc::oracle::kPaper1DiscreteSpec), "spec"));
  const auto states = imsmc::bench::sector_states(40);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& x = states[k++ & (imsmc::bench::kInputs - 1)];
    imsmc::reference::Vec<MpDyn> v(2);
    v << MpDyn(x[0]), MpDyn(x[1]);
    auto step = imsmc::reference::pr_sector_discrete_step(design, v, 0);
    benchmark::DoNotOptimize(step.u);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(bm_reference_discrete)->Name("compare/rigorous/pr_sector_discrete/reference50");

/// Block-control samples around paper 2's operating point (fixed seed).
std::vector<rig::BlockInput> block_inputs() {
  imsmc::bench::Rng r;
  std::vector<rig::BlockInput> v(imsmc::bench::kInputs);
  for (auto& in : v) {
    in.omega = r(-150, 150), in.psi_alpha = r(-1, 1), in.psi_beta = r(-1, 1);
    in.i_alpha = r(-10, 10), in.i_beta = r(-10, 10), in.TL = r(-5, 5), in.Im_hat = r(0, 10);
    in.omega_r = {in.omega + r(-1, 1), in.omega + r(-1, 1), in.omega + r(-1, 1)};
    in.psi_r = {r(0, 1), r(0, 1), r(0, 1)};
  }
  return v;
}

void bm_enclose_block(benchmark::State& state) {
  const imsmc::reference::ScopedDigits digits(50);
  const auto g = rig::deployed_coefficients(spec_of(imsmc::oracle::kPaper2BlockControlSpec), "spec",
                                            rig::GainsScalar::kDouble, imsmc::oracle::Core::kBlockControl);
  const auto inputs = block_inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    auto e = rig::enclose_block_control(g, inputs[k++ & (imsmc::bench::kInputs - 1)]);
    benchmark::DoNotOptimize(e.precision_bits);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(bm_enclose_block)->Name("compare/rigorous/block_control/double");

void bm_reference_block(benchmark::State& state) {
  const imsmc::reference::ScopedDigits digits(50);
  const auto spec = imsmc::oracle::read_block_control_spec<MpDyn>(spec_of(imsmc::oracle::kPaper2BlockControlSpec), "spec");
  const auto inputs = block_inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    const rig::BlockInput& b = inputs[k++ & (imsmc::bench::kInputs - 1)];
    imsmc::reference::BlockControlInput<MpDyn> in;
    in.omega = b.omega;
    in.psi = imsmc::reference::AlphaBetaVec<MpDyn>(MpDyn(b.psi_alpha), MpDyn(b.psi_beta));
    in.i = imsmc::reference::AlphaBetaVec<MpDyn>(MpDyn(b.i_alpha), MpDyn(b.i_beta));
    in.TL = b.TL;
    in.Im_hat = b.Im_hat;
    imsmc::reference::BlockControlRefs<MpDyn> refs;
    for (std::size_t j = 0; j < 3; ++j) {
      refs.omega_r[j] = b.omega_r[j];
      refs.psi_r[j] = b.psi_r[j];
    }
    auto step = imsmc::reference::block_control_step(spec, in, refs);
    benchmark::DoNotOptimize(step.saturated);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(bm_reference_block)->Name("compare/rigorous/block_control/reference50");

}  // namespace
