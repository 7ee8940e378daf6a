// The closed loop of the paper-1 programs: the design model x' = A x + B u of [P1 defaults]
// sampled exactly with u held (Phi, Gamma from `imsmc eval` op zoh, generated header), simulated
// in double; the controller sees the state rounded to its scalar, as `imsmc simulate --impl
// float` does. x0 = (-3.14, 0), Ts = 0.01 s, 300 samples (docs/scenarios.md, paper 1).
#ifndef IMSMC_PIL_PROGRAMS_PAPER1_LOOP_HPP
#define IMSMC_PIL_PROGRAMS_PAPER1_LOOP_HPP

#include <imsmc/production.hpp>

#include <array>
#include <cstdint>

#include "pil.hpp"
#include "pil_plant_paper1.hpp"

namespace pil {

inline constexpr int kPaper1Samples = 300;

/// The sampled plant, in double.
struct Paper1Plant {
  std::array<double, 2> x{-3.14, 0.0};
  void advance(double u) {
    const std::array<double, 2> p = x;
    x[0] = plant::kPhi[0][0] * p[0] + plant::kPhi[0][1] * p[1] + plant::kGamma[0] * u;
    x[1] = plant::kPhi[1][0] * p[0] + plant::kPhi[1][1] * p[1] + plant::kGamma[1] * u;
  }
};

/// The out-of-line step the programs measure (a template in namespace pil, whose symbol
/// scripts/pil names as the root of the stack chain), so that the measured interval is one call
/// as firmware makes it.
template <typename Law>
[[gnu::noinline]] void step(Law& law, const typename Law::State& x, typename Law::Output& out) {
  out = law.step(x);
}

/// The paper-1 program: header comments, the `columns` line, then one row per sample: k, x1, x2
/// (the state the law saw), what `cells(out)` prints, u and the instruction count of the step
/// (`before()` runs just before it, outside the measured interval); the footer comment. Returns
/// the program's exit status (0 when no step returned a fault status).
template <typename Law, typename Before, typename Cells>
int run_paper1(const char* core, const char* columns, Law& law, Before before, Cells cells) {
  using T = typename Law::State::value_type;
  const InstructionCounter counter;
  header_comment(core, IMSMC_PIL_SCALAR_NAME, counter);
  put(columns);
  Paper1Plant plant;
  int faults = 0;
  for (int k = 0; k < kPaper1Samples; ++k) {
    const typename Law::State x{static_cast<T>(plant.x[0]), static_cast<T>(plant.x[1])};
    before();
    typename Law::Output out{};
    const std::uint32_t insns = counter.count([&] { step(law, x, out); });
    if (imsmc::production::is_fault(out.status)) ++faults;
    put_uint(static_cast<std::uint64_t>(k));
    cell(x[0]);
    cell(x[1]);
    cells(out);
    cell(out.u);
    end_row(insns);
    plant.advance(static_cast<double>(out.u));
  }
  footer_comment(kPaper1Samples, faults);
  return faults == 0 ? 0 : 1;
}

}  // namespace pil

#endif  // IMSMC_PIL_PROGRAMS_PAPER1_LOOP_HPP
