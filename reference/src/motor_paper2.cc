// Paper 2 alpha-beta model: continuous right-hand side and the discrete model (4)
// (motor_paper2.hpp; [P2 (1)], [P2 (4)]).
#include <cmath>

#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/transforms.hpp"

namespace imsmc::reference {

template <typename T>
MotorState2<T> paper2_continuous_rhs(const MotorParams<T>& m, const MotorState2<T>& x,
                                     const Voltage2<T>& u, const T& TL) {
  // Constants do not depend on the sampling period; any Ts gives the same alpha..mu.
  const Paper2Constants<T> c = paper2_constants(m, T(1));
  const T tau = x.i_beta * x.psi_alpha - x.i_alpha * x.psi_beta;  // I^T J Psi
  const T np_omega = m.np * x.omega;
  MotorState2<T> dx;
  dx.omega = c.mu * tau - TL / m.J;
  dx.psi_alpha = -c.alpha * x.psi_alpha - np_omega * x.psi_beta + c.alpha * m.M * x.i_alpha;
  dx.psi_beta = -c.alpha * x.psi_beta + np_omega * x.psi_alpha + c.alpha * m.M * x.i_beta;
  dx.i_alpha = c.alpha * c.beta * x.psi_alpha + c.beta * np_omega * x.psi_beta -
               c.gamma * x.i_alpha + u.u_alpha / c.sigma;
  dx.i_beta = c.alpha * c.beta * x.psi_beta - c.beta * np_omega * x.psi_alpha -
              c.gamma * x.i_beta + u.u_beta / c.sigma;
  dx.theta = x.omega;
  return dx;
}

namespace {

/// Eq. (4) with the torque factor (mu/alpha)(1-a) multiplied by `torque_factor_scale`
/// (1 for the derived model, M for the printed erratum).
template <typename T>
MotorState2<T> discrete_step_impl(const MotorParams<T>& m, const T& Ts, const MotorState2<T>& x,
                                  const Voltage2<T>& u, const T& TL,
                                  const T& torque_factor_scale) {
  const Paper2Constants<T> c = paper2_constants(m, Ts);
  const T tau = x.i_beta * x.psi_alpha - x.i_alpha * x.psi_beta;
  const T one_minus_a = T(1) - c.a;
  const T c1 = c.mu / c.alpha * one_minus_a * torque_factor_scale;
  // theta's torque coefficient: integral over [0, Ts] of (mu/alpha)(1 - e^{-alpha s}) ds.
  const T c_theta = c.mu / c.alpha * (Ts - one_minus_a / c.alpha) * torque_factor_scale;

  MotorState2<T> next;
  next.omega = x.omega + c1 * tau - Ts / m.J * TL;
  const T dtheta = Ts * x.omega + c_theta * tau - TL * Ts * Ts / (T(2) * m.J);
  next.theta = x.theta + dtheta;
  const Planar<T> relaxed{c.a * x.psi_alpha + one_minus_a * m.M * x.i_alpha,
                          c.a * x.psi_beta + one_minus_a * m.M * x.i_beta};
  const Planar<T> psi = rotate(relaxed, T(m.np * dtheta));
  next.psi_alpha = psi.x;
  next.psi_beta = psi.y;
  // Euler step of the current equation, phi_k + (Ts/sigma) u_k.
  const T np_omega = m.np * x.omega;
  next.i_alpha = x.i_alpha + Ts * (c.alpha * c.beta * x.psi_alpha + c.beta * np_omega * x.psi_beta -
                                   c.gamma * x.i_alpha) +
                 Ts / c.sigma * u.u_alpha;
  next.i_beta = x.i_beta + Ts * (c.alpha * c.beta * x.psi_beta - c.beta * np_omega * x.psi_alpha -
                                 c.gamma * x.i_beta) +
                Ts / c.sigma * u.u_beta;
  return next;
}

}  // namespace

template <typename T>
MotorState2<T> paper2_discrete_step(const MotorParams<T>& m, const T& Ts, const MotorState2<T>& x,
                                    const Voltage2<T>& u, const T& TL) {
  return discrete_step_impl(m, Ts, x, u, TL, T(1));
}

template <typename T>
MotorState2<T> paper2_discrete_step_printed_M(const MotorParams<T>& m, const T& Ts,
                                              const MotorState2<T>& x, const Voltage2<T>& u,
                                              const T& TL) {
  return discrete_step_impl(m, Ts, x, u, TL, m.M);
}

#define IMSMC_MOTOR_PAPER2_INSTANTIATE(T)                                                       \
  template MotorState2<T> paper2_continuous_rhs<T>(const MotorParams<T>&, const MotorState2<T>&, \
                                                   const Voltage2<T>&, const T&);               \
  template MotorState2<T> paper2_discrete_step<T>(const MotorParams<T>&, const T&,              \
                                                  const MotorState2<T>&, const Voltage2<T>&,    \
                                                  const T&);                                    \
  template MotorState2<T> paper2_discrete_step_printed_M<T>(                                    \
      const MotorParams<T>&, const T&, const MotorState2<T>&, const Voltage2<T>&, const T&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_MOTOR_PAPER2_INSTANTIATE)

}  // namespace imsmc::reference
