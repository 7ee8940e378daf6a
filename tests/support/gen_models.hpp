// RapidCheck generators for the motor models (tests/models): paper 2 operating points as
// doubles (exact in every reference scalar), down to the production cores' flux threshold.
#ifndef IMSMC_TESTS_SUPPORT_GEN_MODELS_HPP
#define IMSMC_TESTS_SUPPORT_GEN_MODELS_HPP

#include <rapidcheck.h>

#include <cmath>

#include "support/generators.hpp"

namespace imsmc::test {

/// The smallest flux magnitude generated [Wb]: sqrt of the production block control's fault
/// threshold |Psi|^2 >= psi2_min = 1e-10 Wb^2 (production/gains.hpp kDefaultPsi2Min).
inline constexpr double kMinFluxMagnitude = 1e-5;

/// A flux magnitude [Wb]: half the cases uniform in paper 2's operating range [0.1, 0.6], the
/// rest near zero: log-spread over [1e-5, 0.1) (m 10^e, e in -5..-2) or exactly the threshold.
inline rc::Gen<double> gen_flux_magnitude() {
  return rc::gen::apply(
      [](int pick, double uniform, double near_zero) {
        return pick < 2 ? uniform : pick == 2 ? near_zero : kMinFluxMagnitude;
      },
      rc::gen::inRange(0, 4), gen_real(0.1, 0.6),
      rc::gen::map(gen_log_real(-5, -2), [](double v) { return std::abs(v); }));
}

/// A paper 2 operating point in double: state, voltage and load in the ranges of paper 2's
/// scenario (|omega| <= 170 rad/s ~ omega_n, flux magnitude from gen_flux_magnitude at any
/// angle, |i| <= 6 A per component, |u| <= 330 V per component, |TL| <= 1.1 N m). Generated at
/// RapidCheck's nominal size, so the values spread over the whole ranges from the first case on
/// instead of crowding at the low end.
struct MotorPoint2 {
  double omega, psi_alpha, psi_beta, i_alpha, i_beta, theta;
  double u_alpha, u_beta, TL;
};

inline rc::Gen<MotorPoint2> gen_motor_point2() {
  return rc::gen::resize(rc::kNominalSize, rc::gen::apply(
      [](double omega, double flux, double angle, double ia, double ib, double theta, double ua,
         double ub, double TL) {
        return MotorPoint2{omega, flux * std::cos(angle), flux * std::sin(angle), ia, ib, theta,
                           ua, ub, TL};
      },
      gen_real(-170.0, 170.0), gen_flux_magnitude(), gen_real(-3.14159, 3.14159),
      gen_real(-6.0, 6.0), gen_real(-6.0, 6.0), gen_real(-3.14159, 3.14159),
      gen_real(-330.0, 330.0), gen_real(-330.0, 330.0), gen_real(-1.1, 1.1)));
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_GEN_MODELS_HPP
