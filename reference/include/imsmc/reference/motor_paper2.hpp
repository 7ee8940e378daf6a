// Paper 2 (Loukianov, Rivera, Canedo, IFAC 2002): the induction motor in the stator-fixed
// alpha-beta frame, continuous ([P2 (1)]) and discretised (paper 2 eq. (4), corrected).
//
// State order (omega, psi_alpha, psi_beta, i_alpha, i_beta, theta): rotor speed omega [rad/s]
// (mechanical), rotor flux Psi [Wb], stator current I [A], rotor position theta [rad]
// (mechanical; the electrical angle is np * theta). Inputs: stator voltage u [V], load torque
// TL [N m]. Constants alpha, sigma (an inductance [H]), beta, gamma, mu: paper2_constants().
// Paper 2's plant has no viscous friction; MotorParams::f is ignored here (paper 1 uses it).
#ifndef IMSMC_REFERENCE_MOTOR_PAPER2_HPP
#define IMSMC_REFERENCE_MOTOR_PAPER2_HPP

#include <cstddef>

#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {

/// Paper 2 motor state (see the file comment for units and order).
template <typename T>
struct MotorState2 {
  T omega, psi_alpha, psi_beta, i_alpha, i_beta, theta;
};

/// Stator voltage in the alpha-beta frame [V].
template <typename T>
struct Voltage2 {
  T u_alpha, u_beta;
};

/// Right-hand side of the continuous model ([P2 (1)]), J = [[0,-1],[1,0]]:
///   d omega/dt = mu (psi_alpha i_beta - psi_beta i_alpha) - TL/J
///   d Psi/dt   = -alpha Psi + np omega J Psi + alpha M I
///   d I/dt     = alpha beta Psi - np beta omega J Psi - gamma I + u/sigma
///   d theta/dt = omega
/// Returns the time derivative (each component in its unit per second).
/// @pre motor validated (validate(MotorParams)).
template <typename T>
MotorState2<T> paper2_continuous_rhs(const MotorParams<T>& motor, const MotorState2<T>& x,
                                     const Voltage2<T>& u, const T& TL);

/// One step of the discrete model, paper 2 eq. (4) with the DERIVED torque factor
/// c1 = (mu/alpha)(1-a), a = exp(-alpha Ts) ([P2 (3)]): with tau = i_beta psi_alpha -
/// i_alpha psi_beta,
///   omega+ = omega + c1 tau - (Ts/J) TL
///   dtheta = Ts omega + (mu/alpha)(Ts - (1-a)/alpha) tau - TL Ts^2/(2J),  theta+ = theta + dtheta
///   Psi+   = R(np dtheta) (a Psi + (1-a) M I)
///   I+     = I + Ts (alpha beta Psi - np beta omega J Psi - gamma I) + (Ts/sigma) u   (Euler)
/// The omega, theta, Psi lines are the exact flow of the current-fed model with the rotor-frame
/// current X = R(-np theta) I held constant over the step; the current line is first order.
/// @pre motor validated, Ts > 0 [s].
template <typename T>
MotorState2<T> paper2_discrete_step(const MotorParams<T>& motor, const T& Ts,
                                    const MotorState2<T>& x, const Voltage2<T>& u, const T& TL);

/// Eq. (4) AS PRINTED in paper 2, with the spurious factor M in the torque terms of omega+ and
/// theta+ (c1 = (mu/alpha)(1-a) M). An erratum kept only to demonstrate the discrepancy
/// (tests/models); never use it as a plant.
template <typename T>
MotorState2<T> paper2_discrete_step_printed_M(const MotorParams<T>& motor, const T& Ts,
                                              const MotorState2<T>& x, const Voltage2<T>& u,
                                              const T& TL);

/// Work counters of a flow computation.
struct FlowStats {
  std::size_t steps = 0;  ///< Taylor steps taken
  int order = 0;          ///< Taylor order used
};

/// Exact flow of the continuous model over Ts [s] with u and TL held (zero-order hold),
/// integrated to working precision.
///
/// Method: Taylor series (the right-hand side is a quadratic polynomial, so the coefficients
/// follow exactly from Cauchy products). Order N = ceil(p ln2 / 2) + 3 for p significand bits;
/// step h = rho e^-2 with rho the radius of convergence estimated from the last three
/// coefficients (Jorba & Zou 2005), so the truncated tail is about e^(-2(N+1)) ||x|| < u ||x||
/// per step (u = 2^-p the unit roundoff, max-norm of the state with floor 1). At 50 digits this is
/// a per-sample relative error far below 1e-30 (tests/models compare it with an independent
/// RKF78 integration). @pre motor validated, Ts > 0.
/// @throws NumericalError if the step size underflows (states far outside any physical range).
template <typename T>
MotorState2<T> paper2_continuous_flow(const MotorParams<T>& motor, const T& Ts,
                                      const MotorState2<T>& x, const Voltage2<T>& u, const T& TL,
                                      FlowStats* stats = nullptr);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_MOTOR_PAPER2_HPP
