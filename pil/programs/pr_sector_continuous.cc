// Target-in-the-loop program of the sampled continuous PR-sector core ([P1 (39)], [P1 (38)]):
// the closed loop of paper1_loop.hpp, one trace row per sample in the `imsmc check` format
// (k,x1,x2,sigma_prev,sigma,u) with the step's instruction count in the extra column `insns`.
#include <imsmc/production.hpp>

#include "paper1_loop.hpp"
#include IMSMC_PIL_GAINS_HEADER

namespace {

using T = IMSMC_PIL_SCALAR;
using Law = imsmc::production::PrSectorContinuous<T, 2>;

[[gnu::noinline]] void step(Law& law, const Law::State& x, Law::Output& out) { out = law.step(x); }

}  // namespace

int main() {
  auto gains = pil_gains::make_pr_sector_continuous_gains();
  gains.G[0] = pil::maybe_faulty(gains.G[0]);
  Law law(gains);
  const pil::InstructionCounter counter;
  pil::header_comment("pr_sector_continuous", IMSMC_PIL_SCALAR_NAME, counter);
  pil::put("k,x1,x2,sigma_prev,sigma,u,insns\n");
  pil::Paper1Plant plant;
  int faults = 0;
  for (int k = 0; k < pil::kPaper1Samples; ++k) {
    const Law::State x{static_cast<T>(plant.x[0]), static_cast<T>(plant.x[1])};
    const bool sigma_prev = law.sigma();
    Law::Output out{};
    const std::uint32_t insns = counter.count([&] { step(law, x, out); });
    if (imsmc::production::is_fault(out.status)) ++faults;
    pil::put_uint(static_cast<std::uint64_t>(k));
    pil::cell(x[0]);
    pil::cell(x[1]);
    pil::put(sigma_prev ? ",1" : ",0");
    pil::put(out.sigma ? ",1" : ",0");
    pil::cell(out.u);
    pil::end_row(insns);
    plant.advance(static_cast<double>(out.u));
  }
  pil::footer_comment(pil::kPaper1Samples, faults);
  return faults == 0 ? 0 : 1;
}
