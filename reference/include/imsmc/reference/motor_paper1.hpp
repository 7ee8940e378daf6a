// Paper 1 (Midoun-Oussedik & Hamerlain): the induction motor in the synchronous dq frame
// ([P1 (1)] in docs/equations.md) with viscous friction, the field-orientation relations (2)-(4),
// synchronous-frame PI current loops ([P1 defaults]), the ideal current-fed option, and the
// 2nd-order position model (6) with its exact zero-order-hold discretisation ([P1 (41)]).
//
// Conventions: power-invariant Park scaling, so the torque is Te = np (Lm/Lr)(psi_dr i_qs -
// psi_qr i_ds) with no 3/2 ([P1 (1)]). sigma here is paper 1's DIMENSIONLESS leakage factor
// 1 - Lm^2/(Ls Lr), unlike paper 2's inductance. MotorParams::M is Lm. omega_m is the mechanical
// speed [rad/s], theta_m the mechanical position [rad]; omega_s is the electrical speed of the
// dq frame [rad/s]. Fluxes [Wb], currents [A], voltages [V], torques [N m].
#ifndef IMSMC_REFERENCE_MOTOR_PAPER1_HPP
#define IMSMC_REFERENCE_MOTOR_PAPER1_HPP

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/specs.hpp"
#include "imsmc/reference/transforms.hpp"

namespace imsmc::reference {

/// Constants of model (1): sigma = 1 - Lm^2/(Ls Lr) (dimensionless), Tr = Lr/Rr [s],
/// Ts = Ls/Rs [s] (stator time constant, not a sampling period),
/// gamma' = 1/(sigma Ts) + (1-sigma)/(sigma Tr) [1/s].
template <typename T>
struct Paper1Constants {
  T sigma, Tr, Ts_stator, gamma_prime;
};

template <typename T>
Paper1Constants<T> paper1_constants(const MotorParams<T>& motor);

/// State of the 5th-order model (1), x = [psi_dr, psi_qr, i_ds, i_qs, omega_m], extended by the
/// mechanical position theta_m (d theta_m/dt = omega_m) that the position loop needs.
template <typename T>
struct MotorState1 {
  T psi_dr, psi_qr, i_ds, i_qs, omega_m, theta_m;
};

/// Stator voltage in the dq frame [V] (the seed's "U = [vds vds]" is [vds vqs]).
template <typename T>
struct VoltageDq {
  T v_ds, v_qs;
};

/// Right-hand side of model (1) with friction f ([P1 (1)]), frame speed omega_s:
///   dpsi_dr = (Lm/Tr) i_ds - psi_dr/Tr + (omega_s - np omega_m) psi_qr
///   dpsi_qr = (Lm/Tr) i_qs - psi_qr/Tr - (omega_s - np omega_m) psi_dr
///   di_ds   = -gamma' i_ds + omega_s i_qs + (1-sigma)/(sigma Lm Tr) psi_dr
///             + (1-sigma)/(sigma Lm) np omega_m psi_qr + v_ds/(sigma Ls)
///   di_qs   = -omega_s i_ds - gamma' i_qs - (1-sigma)/(sigma Lm) np omega_m psi_dr
///             + (1-sigma)/(sigma Lm Tr) psi_qr + v_qs/(sigma Ls)
///   domega_m = (np Lm/(J Lr))(psi_dr i_qs - psi_qr i_ds) - (f/J) omega_m - TL/J
///   dtheta_m = omega_m
template <typename T>
MotorState1<T> paper1_dq_rhs(const MotorParams<T>& motor, const MotorState1<T>& x,
                             const VoltageDq<T>& v, const T& omega_s, const T& TL);

/// Electromagnetic torque np (Lm/Lr)(psi_dr i_qs - psi_qr i_ds) [N m] (no 3/2).
template <typename T>
T paper1_torque(const MotorParams<T>& motor, const MotorState1<T>& x);

/// Field-orientation references, paper 1 eqs. (2)-(4) with psi_dr = psi_r*, psi_qr = 0:
/// i_ds* = psi_r*/Lm, i_qs* = Lr Te*/(np Lm psi_r*), slip omega_sg = (Lm/Tr) i_qs*/psi_r*.
template <typename T>
struct FocReferences {
  T i_ds, i_qs, slip;
};

/// @pre psi_r_ref > 0 [Wb].
template <typename T>
FocReferences<T> foc_references_from_torque(const MotorParams<T>& motor, const T& psi_r_ref,
                                            const T& torque_ref);
/// The same relations driven by a q-current reference (the position controller's output U).
template <typename T>
FocReferences<T> foc_references_from_current(const MotorParams<T>& motor, const T& psi_r_ref,
                                             const T& i_qs_ref);
/// Frame speed omega_s = np omega_m + omega_sg [rad/s] (frame angle theta_s = integral of it).
template <typename T>
T foc_frame_speed(const MotorParams<T>& motor, const T& omega_m, const T& slip);

/// Torque constant Kt = np Lm psi_r*/Lr [N m/A] of the corrected eq. (5).
template <typename T>
T paper1_torque_constant(const MotorParams<T>& motor, const T& psi_r_ref);

/// Position model (6): x = [theta_m - theta_m*, omega_m], U = i_qs,
/// A = [[0, 1], [0, -f/J]], B = [0; Kt/J], D = [0; -1/J] (load input).
template <typename T>
struct PositionModel {
  Mat<T> A, B, D;
};
template <typename T>
PositionModel<T> paper1_position_model(const MotorParams<T>& motor, const T& psi_r_ref);

/// Closed-form ZOH of model (6) over Ts ([P1 (41)]), a_f = f/J, b = Kt/J:
/// Phi = [[1, (1 - e^{-a_f Ts})/a_f], [0, e^{-a_f Ts}]],
/// Gamma = b [(Ts - (1 - e^{-a_f Ts})/a_f)/a_f; (1 - e^{-a_f Ts})/a_f],
/// evaluated without cancellation (series in a_f Ts when it is small; f = 0 allowed).
/// Returned as {Phi (2x2), Gamma (2x1)}. @pre Ts > 0.
template <typename T>
struct PositionZoh {
  Mat<T> Phi, Gamma;
};
template <typename T>
PositionZoh<T> paper1_position_zoh_closed_form(const MotorParams<T>& motor, const T& psi_r_ref,
                                               const T& Ts);

/// Ideal current-fed option ([P1 defaults]): the currents are imposed, i_ds = psi_r*/Lm,
/// i_qs = i_qs*; with the flux at psi_r* the mechanics are exactly model (6):
/// returns d/dt [theta_m, omega_m] = [omega_m, (Kt/J) i_qs - (f/J) omega_m - TL/J].
template <typename T>
Planar<T> paper1_current_fed_rhs(const MotorParams<T>& motor, const T& psi_r_ref,
                                 const T& theta_m, const T& omega_m, const T& i_qs_ref, const T& TL);

/// Synchronous-frame PI current loops with pole-zero cancellation ([P1 defaults]):
/// Kp = sigma Ls omega_c, Ki = sigma Ls gamma' omega_c; with the cross-coupling and EMF
/// feed-forward below each current loop is omega_c/(s + omega_c).
template <typename T>
struct CurrentLoopGains {
  T Kp, Ki, omega_c;
};
/// Default omega_c = 2 pi 500 rad/s ([P1 defaults]).
template <typename T>
CurrentLoopGains<T> paper1_current_loop_gains(const MotorParams<T>& motor, const T& omega_c);

/// Drive state: the motor plus the two PI integrator states xi_d, xi_q (integrals of the
/// current errors [A s]).
template <typename T>
struct DriveState1 {
  MotorState1<T> motor;
  T xi_d, xi_q;
};

/// Stator voltages of the PI current loops at the drive state, for the current references of
/// the FOC (frame speed from foc_frame_speed with the references' slip):
///   v_ds = Kp e_d + Ki xi_d - sigma Ls omega_s i_qs - sigma Ls [(1-sigma)/(sigma Lm Tr) psi_dr
///          + (1-sigma)/(sigma Lm) np omega_m psi_qr]
///   v_qs = Kp e_q + Ki xi_q + sigma Ls omega_s i_ds - sigma Ls [-(1-sigma)/(sigma Lm) np omega_m
///          psi_dr + (1-sigma)/(sigma Lm Tr) psi_qr],   e = i* - i.
template <typename T>
VoltageDq<T> paper1_current_loop_voltage(const MotorParams<T>& motor, const CurrentLoopGains<T>& gains,
                                         const DriveState1<T>& x, const FocReferences<T>& refs);

/// Right-hand side of the drive: model (1) fed by paper1_current_loop_voltage, frame speed
/// np omega_m + slip, d xi/dt = i* - i.
template <typename T>
DriveState1<T> paper1_drive_rhs(const MotorParams<T>& motor, const CurrentLoopGains<T>& gains,
                                const DriveState1<T>& x, const FocReferences<T>& refs, const T& TL);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_MOTOR_PAPER1_HPP
