// Target-in-the-loop program of the block-control core ([P2 steps]) in full-state mode on the
// production motor model (paper2_loop.hpp): one row per sample in the `imsmc check`
// block_control format, with the block-control step's instruction count in the column `insns`.
#include <imsmc/production.hpp>

#include "paper2_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

int main() {
  auto gains = pil_gains::make_block_control_gains();
  gains.inv_c1 = pil::maybe_faulty(gains.inv_c1);
  return pil::run_full_state<IMSMC_PIL_SCALAR>("block_control", gains, pil_gains::make_motor_discrete_gains(), false);
}
