// The benchmark inputs shared by every implementation of a core (production, dynamic-Eigen
// baseline, reference), so that all of them are timed on the very same samples.
#ifndef IMSMC_BENCH_INPUTS_HPP
#define IMSMC_BENCH_INPUTS_HPP

#include <array>
#include <cstddef>
#include <random>
#include <vector>

namespace imsmc::bench {

inline constexpr std::size_t kInputs = 1024;  // power of two: index with a mask

/// Fixed-seed uniform draws (mt19937_64 seeded 20261212).
struct Rng {
  std::mt19937_64 gen{20261212};
  double operator()(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
};

/// Sector-law states x = (U(-4, 4) rad, U(-hi2, hi2) rad/s), drawn in that order (hi2 = 40 for
/// the discrete law, 12 for the continuous law).
inline std::vector<std::array<double, 2>> sector_states(double hi2) {
  Rng r;
  std::vector<std::array<double, 2>> v(kInputs);
  for (auto& x : v) {
    x[0] = r(-4, 4);
    x[1] = r(-hi2, hi2);
  }
  return v;
}

/// One paper-2 sample: state (omega [rad/s], psi [Wb], i [A], theta [rad]), voltage [V], load [N m].
struct MotorSample {
  double omega, pa, pb, ia, ib, theta, ua, ub, TL;
};
inline std::vector<MotorSample> motor_samples() {
  Rng r;
  std::vector<MotorSample> v(kInputs);
  for (auto& s : v) {
    s = {r(-150, 150), r(-0.6, 0.6), r(-0.6, 0.6), r(-6, 6), r(-6, 6), r(-3, 3), r(-300, 300), r(-300, 300), r(-1.1, 1.1)};
    if (s.pa * s.pa + s.pb * s.pb < 0.01) s.pa = 0.3;  // keep W(Psi) regular for block control
  }
  return v;
}

}  // namespace imsmc::bench

#endif  // IMSMC_BENCH_INPUTS_HPP
