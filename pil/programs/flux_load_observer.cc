// Target-in-the-loop program of the flux/load observer ([P2 (15)]) in the observer-mode loop:
// the block control runs on the observer's estimates psi_hat_k, TL_hat_k (taken before the
// observer's update for sample k), the production motor model is the plant (paper2_loop.hpp).
// One row per sample with both column sets of `imsmc check` (block_control+flux_load_observer),
// with the observer step's instruction count in the column `insns`.
#include <imsmc/production.hpp>

#include "paper2_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

namespace {

using T = IMSMC_PIL_SCALAR;
using imsmc::production::BlockControl;
using imsmc::production::FluxLoadObserver;
using imsmc::production::MotorDiscrete;

[[gnu::noinline]] void step_observer(FluxLoadObserver<T>& observer, T omega, T ia, T ib,
                                     FluxLoadObserver<T>::Output& out) {
  out = observer.step(omega, ia, ib);
}

}  // namespace

int main() {
  auto gains = pil_gains::make_flux_load_observer_gains();
  gains.a = pil::maybe_faulty(gains.a);
  FluxLoadObserver<T> observer(gains);
  BlockControl<T> control(pil_gains::make_block_control_gains());
  MotorDiscrete<T> motor(pil_gains::make_motor_discrete_gains(), pil::paper2_initial_state<T>());
  const pil::InstructionCounter counter;
  pil::header_comment("flux_load_observer", IMSMC_PIL_SCALAR_NAME, counter);
  pil::put(pil::kBlockControlHeader);
  pil::put(",omega_hat,TL_hat,psi_hat_alpha,psi_hat_beta,omega_hat_next,TL_hat_next,"
           "psi_hat_alpha_next,psi_hat_beta_next,insns\n");
  int faults = 0;
  for (int k = 0; k < pil::kPaper2Samples; ++k) {
    const imsmc::production::MotorState<T> x = motor.state();
    const imsmc::production::FluxLoadEstimate<T> est = observer.estimate();
    BlockControl<T>::Input in = pil::references_at<T>(k);
    in.omega = x.omega, in.i_alpha = x.i_alpha, in.i_beta = x.i_beta;
    in.psi_alpha = est.psi_hat_alpha, in.psi_beta = est.psi_hat_beta, in.TL = est.TL_hat;
    const T im_hat = control.im_hat();
    BlockControl<T>::Output out{};
    pil::step_control(control, in, out);
    FluxLoadObserver<T>::Output next{};
    const std::uint32_t insns = counter.count([&] { step_observer(observer, x.omega, x.i_alpha, x.i_beta, next); });
    if (imsmc::production::is_fault(out.status)) ++faults;
    if (imsmc::production::is_fault(next.status)) ++faults;
    pil::put_uint(static_cast<std::uint64_t>(k));
    pil::block_control_cells(in, x.theta, im_hat, out);
    for (T v : {est.omega_hat, est.TL_hat, est.psi_hat_alpha, est.psi_hat_beta}) pil::cell(v);
    for (T v : {next.next.omega_hat, next.next.TL_hat, next.next.psi_hat_alpha, next.next.psi_hat_beta}) pil::cell(v);
    pil::end_row(insns);
    const auto plant = motor.step(out.u[0], out.u[1], static_cast<T>(pil::kPaper2Load));
    if (imsmc::production::is_fault(plant.status)) ++faults;
  }
  pil::footer_comment(pil::kPaper2Samples, faults);
  return faults == 0 ? 0 : 1;
}
