// RapidCheck generators for the motor models (tests/models): paper 2 operating points as
// doubles (exact in every reference scalar), away from zero flux.
#ifndef IMSMC_TESTS_SUPPORT_GEN_MODELS_HPP
#define IMSMC_TESTS_SUPPORT_GEN_MODELS_HPP

#include <rapidcheck.h>

#include <cmath>

#include "support/generators.hpp"

namespace imsmc::test {

/// A paper 2 operating point in double: state, voltage and load in the ranges of paper 2's
/// scenario (|omega| <= 170 rad/s ~ omega_n, flux magnitude in [0.1, 0.6] Wb at any angle,
/// |i| <= 6 A per component, |u| <= 330 V per component, |TL| <= 1.1 N m).
struct MotorPoint2 {
  double omega, psi_alpha, psi_beta, i_alpha, i_beta, theta;
  double u_alpha, u_beta, TL;
};

inline rc::Gen<MotorPoint2> gen_motor_point2() {
  return rc::gen::apply(
      [](double omega, double flux, double angle, double ia, double ib, double theta, double ua,
         double ub, double TL) {
        return MotorPoint2{omega, flux * std::cos(angle), flux * std::sin(angle), ia, ib, theta,
                           ua, ub, TL};
      },
      gen_real(-170.0, 170.0), gen_real(0.1, 0.6), gen_real(-3.14159, 3.14159),
      gen_real(-6.0, 6.0), gen_real(-6.0, 6.0), gen_real(-3.14159, 3.14159),
      gen_real(-330.0, 330.0), gen_real(-330.0, 330.0), gen_real(-1.1, 1.1));
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_GEN_MODELS_HPP
