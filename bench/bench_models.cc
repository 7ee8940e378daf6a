// Benchmarks of the motor models: paper 2's continuous flow over one 1 ms sample
// (target < 20 ms at 50 digits), through the reference function and through the eval op.
#include <benchmark/benchmark.h>

#include <string>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/paper_configs.hpp"

namespace {

using imsmc::reference::MotorState2;
using imsmc::reference::Voltage2;
using imsmc::test::dec;

template <typename R>
void BM_Paper2ContinuousFlow1ms(benchmark::State& state) {
  const imsmc::reference::ScopedDigits digits(static_cast<unsigned>(state.range(0)));
  const imsmc::reference::MotorParams<R> m = imsmc::test::table1_machine<R>();
  const MotorState2<R> x{dec<R>("-146.34"), dec<R>("-0.2879"), dec<R>("-0.4066"),
                         dec<R>("-0.9148"), dec<R>("1.328"),   dec<R>("1.598")};
  const Voltage2<R> u{dec<R>("119.2"), dec<R>("5.83")};
  const R TL = dec<R>("1.03"), T = dec<R>("0.001");
  imsmc::reference::FlowStats stats;
  for (auto _ : state) {
    auto next = imsmc::reference::paper2_continuous_flow(m, T, x, u, TL, &stats);
    benchmark::DoNotOptimize(next);
  }
  state.counters["taylor_steps"] = static_cast<double>(stats.steps);
  state.counters["taylor_order"] = stats.order;
}
BENCHMARK_TEMPLATE(BM_Paper2ContinuousFlow1ms, imsmc::reference::MpDyn)
    ->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Paper2ContinuousFlow1ms, imsmc::reference::Mp50)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Paper2ContinuousFlow1ms, imsmc::reference::Float128)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Paper2ContinuousFlow1ms, double)->Arg(50)->Unit(benchmark::kMillisecond);

/// The eval op end to end at 50 digits: JSON parse, exact decimal input, flow, decimal output.
void BM_EvalMotorContinuousFlow(benchmark::State& state) {
  const imsmc::reference::ScopedDigits digits(50);
  const std::string line =
      R"({"op": "motor.continuous_flow", "motor": {"Rs": "14", "Ls": "0.4", "M": "0.377", "Rr": "10.1", "Lr": "0.4128", "np": "2", "J": "0.01"}, "T": "0.001", "x": {"omega": "-146.34", "psi_alpha": "-0.2879", "psi_beta": "-0.4066", "i_alpha": "-0.9148", "i_beta": "1.328", "theta": "1.598"}, "u": {"u_alpha": "119.2", "u_beta": "5.83"}, "TL": "1.03"})";
  for (auto _ : state) {
    auto out = imsmc::oracle::evaluate_line(line);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_EvalMotorContinuousFlow)->Unit(benchmark::kMillisecond);

}  // namespace
