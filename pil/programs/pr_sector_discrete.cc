// Target-in-the-loop program of the discrete PR-sector core ([P1 (47)]): the closed loop of
// paper1_loop.hpp, one trace row per sample in the `imsmc check` format (k,x1,x2,u) with the
// step's instruction count in the extra column `insns`.
#include <imsmc/production.hpp>

#include "paper1_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

int main() {
  auto gains = pil_gains::make_pr_sector_discrete_gains();
  gains.F[0] = pil::maybe_faulty(gains.F[0]);
  imsmc::production::PrSectorDiscrete<IMSMC_PIL_SCALAR, 2> law(gains);
  return pil::run_paper1("pr_sector_discrete", "k,x1,x2,u,insns\n", law, [] {}, [](const auto&) {});
}
