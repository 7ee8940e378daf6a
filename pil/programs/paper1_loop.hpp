// The closed loop of the paper-1 programs: the design model x' = A x + B u of [P1 defaults]
// sampled exactly with u held (Phi, Gamma from `imsmc eval` op zoh, generated header), simulated
// in double; the controller sees the state rounded to its scalar, as `imsmc simulate --impl
// float` does. x0 = (-3.14, 0), Ts = 0.01 s, 300 samples (docs/scenarios.md, paper 1).
#ifndef IMSMC_PIL_PROGRAMS_PAPER1_LOOP_HPP
#define IMSMC_PIL_PROGRAMS_PAPER1_LOOP_HPP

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

}  // namespace pil

#endif  // IMSMC_PIL_PROGRAMS_PAPER1_LOOP_HPP
