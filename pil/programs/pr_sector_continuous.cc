// Target-in-the-loop program of the sampled continuous PR-sector core ([P1 (39)], [P1 (38)]):
// the closed loop of paper1_loop.hpp, one trace row per sample in the `imsmc check` format
// (k,x1,x2,sigma_prev,sigma,u) with the step's instruction count in the extra column `insns`.
#include <imsmc/production.hpp>

#include "paper1_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

using Law = imsmc::production::PrSectorContinuous<IMSMC_PIL_SCALAR, 2>;

int main() {
  auto gains = pil_gains::make_pr_sector_continuous_gains();
  gains.G[0] = pil::maybe_faulty(gains.G[0]);
  Law law(gains);
  bool sigma_prev = false;
  return pil::run_paper1(
      "pr_sector_continuous", "k,x1,x2,sigma_prev,sigma,u,insns\n", law, [&] { sigma_prev = law.sigma(); },
      [&](const Law::Output& out) {
        pil::put(sigma_prev ? ",1" : ",0");
        pil::put(out.sigma ? ",1" : ",0");
      });
}
