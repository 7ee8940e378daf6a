// Paper 1 dq model, field orientation, current loops and position model (motor_paper1.hpp).
#include "imsmc/reference/motor_paper1.hpp"

#include <cmath>

#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference {

template <typename T>
Paper1Constants<T> paper1_constants(const MotorParams<T>& m) {
  Paper1Constants<T> c;
  c.sigma = T(1) - m.M * m.M / (m.Ls * m.Lr);
  c.Tr = m.Lr / m.Rr;
  c.Ts_stator = m.Ls / m.Rs;
  c.gamma_prime = T(1) / (c.sigma * c.Ts_stator) + (T(1) - c.sigma) / (c.sigma * c.Tr);
  return c;
}

template <typename T>
MotorState1<T> paper1_dq_rhs(const MotorParams<T>& m, const MotorState1<T>& x,
                             const VoltageDq<T>& v, const T& omega_s, const T& TL) {
  const Paper1Constants<T> c = paper1_constants(m);
  const T np_omega = m.np * x.omega_m;
  const T slip_speed = omega_s - np_omega;
  const T k_flux = (T(1) - c.sigma) / (c.sigma * m.M);  // = Lm/(sigma Ls Lr)
  MotorState1<T> dx;
  dx.psi_dr = m.M / c.Tr * x.i_ds - x.psi_dr / c.Tr + slip_speed * x.psi_qr;
  dx.psi_qr = m.M / c.Tr * x.i_qs - x.psi_qr / c.Tr - slip_speed * x.psi_dr;
  dx.i_ds = -c.gamma_prime * x.i_ds + omega_s * x.i_qs + k_flux / c.Tr * x.psi_dr +
            k_flux * np_omega * x.psi_qr + v.v_ds / (c.sigma * m.Ls);
  dx.i_qs = -omega_s * x.i_ds - c.gamma_prime * x.i_qs - k_flux * np_omega * x.psi_dr +
            k_flux / c.Tr * x.psi_qr + v.v_qs / (c.sigma * m.Ls);
  dx.omega_m = paper1_torque(m, x) / m.J - m.f / m.J * x.omega_m - TL / m.J;
  dx.theta_m = x.omega_m;
  return dx;
}

template <typename T>
T paper1_torque(const MotorParams<T>& m, const MotorState1<T>& x) {
  return m.np * m.M / m.Lr * (x.psi_dr * x.i_qs - x.psi_qr * x.i_ds);
}

template <typename T>
FocReferences<T> foc_references_from_current(const MotorParams<T>& m, const T& psi_r_ref,
                                             const T& i_qs_ref) {
  const T Tr = m.Lr / m.Rr;
  return {psi_r_ref / m.M, i_qs_ref, m.M / Tr * i_qs_ref / psi_r_ref};
}

template <typename T>
FocReferences<T> foc_references_from_torque(const MotorParams<T>& m, const T& psi_r_ref,
                                            const T& torque_ref) {
  return foc_references_from_current(m, psi_r_ref, T(m.Lr * torque_ref / (m.np * m.M * psi_r_ref)));
}

template <typename T>
T foc_frame_speed(const MotorParams<T>& m, const T& omega_m, const T& slip) {
  return m.np * omega_m + slip;
}

template <typename T>
T paper1_torque_constant(const MotorParams<T>& m, const T& psi_r_ref) {
  return m.np * m.M * psi_r_ref / m.Lr;
}

template <typename T>
PositionModel<T> paper1_position_model(const MotorParams<T>& m, const T& psi_r_ref) {
  PositionModel<T> pm;
  pm.A = Mat<T>::Zero(2, 2);
  pm.A(0, 1) = T(1);
  pm.A(1, 1) = -m.f / m.J;
  pm.B = Mat<T>::Zero(2, 1);
  pm.B(1, 0) = paper1_torque_constant(m, psi_r_ref) / m.J;
  pm.D = Mat<T>::Zero(2, 1);
  pm.D(1, 0) = T(-1) / m.J;
  return pm;
}

namespace {

/// h1(z) = (1 - e^{-z})/z and h2(z) = (z - 1 + e^{-z})/z^2, without cancellation: by their
/// alternating Taylor series (h1 = sum (-z)^k/(k+1)!, h2 = sum (-z)^k/(k+2)!) for |z| < 1/2,
/// where the terms fall by at least 2x per order and the series stops at roundoff, and directly
/// otherwise (there the subtraction loses at most ~4 bits).
template <typename T>
void h1_h2(const T& z, T& h1, T& h2) {
  using std::abs;
  using std::exp;
  if (abs(z) < T(0.5)) {
    const T eps = unit_roundoff<T>();
    h1 = T(0);
    h2 = T(0);
    T term1(1), term2 = T(1) / T(2);  // (-z)^k/(k+1)!, (-z)^k/(k+2)!
    for (int k = 0; k < 4000; ++k) {
      h1 += term1;
      h2 += term2;
      if (abs(term1) <= eps * abs(h1) && abs(term2) <= eps * abs(h2)) break;
      term1 *= -z / T(k + 2);
      term2 *= -z / T(k + 3);
    }
    return;
  }
  const T e = exp(-z);
  h1 = (T(1) - e) / z;
  h2 = (z - T(1) + e) / (z * z);
}

}  // namespace

template <typename T>
PositionZoh<T> paper1_position_zoh_closed_form(const MotorParams<T>& m, const T& psi_r_ref,
                                               const T& Ts) {
  using std::exp;
  const T af = m.f / m.J;
  const T b = paper1_torque_constant(m, psi_r_ref) / m.J;
  const T z = af * Ts;
  T h1, h2;
  h1_h2(z, h1, h2);
  PositionZoh<T> d;
  d.Phi = Mat<T>::Zero(2, 2);
  d.Phi(0, 0) = T(1);
  d.Phi(0, 1) = Ts * h1;  // (1 - e^{-af Ts})/af
  d.Phi(1, 1) = exp(-z);
  d.Gamma = Mat<T>::Zero(2, 1);
  d.Gamma(0, 0) = b * Ts * Ts * h2;  // b (Ts - (1 - e^{-af Ts})/af)/af
  d.Gamma(1, 0) = b * Ts * h1;
  return d;
}

template <typename T>
Planar<T> paper1_current_fed_rhs(const MotorParams<T>& m, const T& psi_r_ref, const T& theta_m,
                                 const T& omega_m, const T& i_qs_ref, const T& TL) {
  (void)theta_m;  // the mechanics do not depend on the position
  const T Kt = paper1_torque_constant(m, psi_r_ref);
  return {omega_m, Kt / m.J * i_qs_ref - m.f / m.J * omega_m - TL / m.J};
}

template <typename T>
CurrentLoopGains<T> paper1_current_loop_gains(const MotorParams<T>& m, const T& omega_c) {
  const Paper1Constants<T> c = paper1_constants(m);
  const T sigma_Ls = c.sigma * m.Ls;
  return {sigma_Ls * omega_c, sigma_Ls * c.gamma_prime * omega_c, omega_c};
}

template <typename T>
VoltageDq<T> paper1_current_loop_voltage(const MotorParams<T>& m, const CurrentLoopGains<T>& g,
                                         const DriveState1<T>& x, const FocReferences<T>& refs) {
  const Paper1Constants<T> c = paper1_constants(m);
  const MotorState1<T>& s = x.motor;
  const T sigma_Ls = c.sigma * m.Ls;
  const T omega_s = foc_frame_speed(m, s.omega_m, refs.slip);
  const T np_omega = m.np * s.omega_m;
  const T k_flux = (T(1) - c.sigma) / (c.sigma * m.M);
  const T e_d = refs.i_ds - s.i_ds;
  const T e_q = refs.i_qs - s.i_qs;
  VoltageDq<T> v;
  v.v_ds = g.Kp * e_d + g.Ki * x.xi_d - sigma_Ls * omega_s * s.i_qs -
           sigma_Ls * (k_flux / c.Tr * s.psi_dr + k_flux * np_omega * s.psi_qr);
  v.v_qs = g.Kp * e_q + g.Ki * x.xi_q + sigma_Ls * omega_s * s.i_ds -
           sigma_Ls * (-k_flux * np_omega * s.psi_dr + k_flux / c.Tr * s.psi_qr);
  return v;
}

template <typename T>
DriveState1<T> paper1_drive_rhs(const MotorParams<T>& m, const CurrentLoopGains<T>& g,
                                const DriveState1<T>& x, const FocReferences<T>& refs, const T& TL) {
  const VoltageDq<T> v = paper1_current_loop_voltage(m, g, x, refs);
  const T omega_s = foc_frame_speed(m, x.motor.omega_m, refs.slip);
  DriveState1<T> dx;
  dx.motor = paper1_dq_rhs(m, x.motor, v, omega_s, TL);
  dx.xi_d = refs.i_ds - x.motor.i_ds;
  dx.xi_q = refs.i_qs - x.motor.i_qs;
  return dx;
}

#define IMSMC_MOTOR_PAPER1_INSTANTIATE(T)                                                        \
  template Paper1Constants<T> paper1_constants<T>(const MotorParams<T>&);                        \
  template MotorState1<T> paper1_dq_rhs<T>(const MotorParams<T>&, const MotorState1<T>&,         \
                                           const VoltageDq<T>&, const T&, const T&);             \
  template T paper1_torque<T>(const MotorParams<T>&, const MotorState1<T>&);                     \
  template FocReferences<T> foc_references_from_torque<T>(const MotorParams<T>&, const T&,       \
                                                          const T&);                             \
  template FocReferences<T> foc_references_from_current<T>(const MotorParams<T>&, const T&,      \
                                                           const T&);                            \
  template T foc_frame_speed<T>(const MotorParams<T>&, const T&, const T&);                      \
  template T paper1_torque_constant<T>(const MotorParams<T>&, const T&);                         \
  template PositionModel<T> paper1_position_model<T>(const MotorParams<T>&, const T&);           \
  template PositionZoh<T> paper1_position_zoh_closed_form<T>(const MotorParams<T>&, const T&,    \
                                                             const T&);                          \
  template Planar<T> paper1_current_fed_rhs<T>(const MotorParams<T>&, const T&, const T&,        \
                                               const T&, const T&, const T&);                    \
  template CurrentLoopGains<T> paper1_current_loop_gains<T>(const MotorParams<T>&, const T&);    \
  template VoltageDq<T> paper1_current_loop_voltage<T>(const MotorParams<T>&,                    \
                                                       const CurrentLoopGains<T>&,               \
                                                       const DriveState1<T>&,                    \
                                                       const FocReferences<T>&);                 \
  template DriveState1<T> paper1_drive_rhs<T>(const MotorParams<T>&, const CurrentLoopGains<T>&, \
                                              const DriveState1<T>&, const FocReferences<T>&,    \
                                              const T&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_MOTOR_PAPER1_INSTANTIATE)

}  // namespace imsmc::reference
