// Target-in-the-loop program of the block-control core ([P2 steps]) in full-state mode on the
// production motor model (paper2_loop.hpp): one row per sample in the `imsmc check`
// block_control format, with the block-control step's instruction count in the column `insns`.
#include <imsmc/production.hpp>

#include "paper2_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

namespace {

using T = IMSMC_PIL_SCALAR;
using imsmc::production::BlockControl;
using imsmc::production::MotorDiscrete;

[[gnu::noinline]] void step_control(BlockControl<T>& law, const BlockControl<T>::Input& in,
                                    BlockControl<T>::Output& out) {
  out = law.step(in);
}

[[gnu::noinline]] void step_motor(MotorDiscrete<T>& motor, T ua, T ub, T load, MotorDiscrete<T>::Output& out) {
  out = motor.step(ua, ub, load);
}

}  // namespace

int main() {
  auto gains = pil_gains::make_block_control_gains();
  gains.inv_c1 = pil::maybe_faulty(gains.inv_c1);
  BlockControl<T> control(gains);
  MotorDiscrete<T> motor(pil_gains::make_motor_discrete_gains(), pil::paper2_initial_state<T>());
  const pil::InstructionCounter counter;
  pil::header_comment("block_control", IMSMC_PIL_SCALAR_NAME, counter);
  const int faults = pil::run_full_state<T>(control, motor, counter, false, step_control, step_motor);
  pil::footer_comment(pil::kPaper2Samples, faults);
  return faults == 0 ? 0 : 1;
}
