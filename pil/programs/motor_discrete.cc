// Target-in-the-loop program of the discrete motor model ([P2 (4)]) as the plant of the
// full-state block-control loop (paper2_loop.hpp): the same block_control rows, with the motor
// step's instruction count in the column `insns`. Row k holds x_k, u_k and TL_k, row k+1 the
// x_{k+1} the motor computed from them, so consecutive rows judge the motor step.
#include <imsmc/production.hpp>

#include "paper2_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

int main() {
  auto gains = pil_gains::make_motor_discrete_gains();
  gains.a = pil::maybe_faulty(gains.a);
  return pil::run_full_state<IMSMC_PIL_SCALAR>("motor_discrete", pil_gains::make_block_control_gains(), gains, true);
}
