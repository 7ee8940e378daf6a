// Target-in-the-loop program of the discrete motor model ([P2 (4)]) as the plant of the
// full-state block-control loop (paper2_loop.hpp): the same block_control rows, with the motor
// step's instruction count in the column `insns`. Row k holds x_k, u_k and TL_k, row k+1 the
// x_{k+1} the motor computed from them, so consecutive rows judge the motor step.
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
  auto gains = pil_gains::make_motor_discrete_gains();
  gains.a = pil::maybe_faulty(gains.a);
  BlockControl<T> control(pil_gains::make_block_control_gains());
  MotorDiscrete<T> motor(gains, pil::paper2_initial_state<T>());
  const pil::InstructionCounter counter;
  pil::header_comment("motor_discrete", IMSMC_PIL_SCALAR_NAME, counter);
  const int faults = pil::run_full_state<T>(control, motor, counter, true, step_control, step_motor);
  pil::footer_comment(pil::kPaper2Samples, faults);
  return faults == 0 ? 0 : 1;
}
