// Reduced-order flux/load observer of paper 2 (eq. 15, [P2 (15)]); instantiated for
// every reference scalar.
#include "imsmc/reference/observers.hpp"

#include <cmath>

#include "rotation.hpp"

namespace imsmc::reference {

template <typename T>
Eigen::Matrix<T, 2, 2> observer_rotation(const BlockControlSpec<T>& spec, const T& omega) {
  const T angle = spec.motor.np * spec.T_s * omega;
  return detail::rotation(angle);
}

template <typename T>
FluxLoadEstimate<T> flux_load_observer_step(const BlockControlSpec<T>& spec, const Paper2Constants<T>& c,
                                            const T& omega, const AlphaBetaVec<T>& i,
                                            const FluxLoadEstimate<T>& est) {
  const T e_omega = omega - est.omega_hat;  // output injection w_k - w_hat_k
  // i_k^T J psi_hat_k = i_beta psi_hat_alpha - i_alpha psi_hat_beta (J = [[0,-1],[1,0]]).
  const T tau_hat = i(1) * est.psi_hat(0) - i(0) * est.psi_hat(1);
  const Eigen::Matrix<T, 2, 2> G = observer_rotation(spec, omega);
  FluxLoadEstimate<T> next;
  next.omega_hat = omega + c.c1 * tau_hat - spec.T_s / spec.motor.J * est.TL_hat + spec.l1 * e_omega;
  next.TL_hat = est.TL_hat + spec.l2 * e_omega;
  next.psi_hat = c.a * (G * est.psi_hat) + (T(1) - c.a) * spec.motor.M * (G * i);
  return next;
}

#define IMSMC_OBSERVERS_INSTANTIATE(T)                                                               \
  template Eigen::Matrix<T, 2, 2> observer_rotation<T>(const BlockControlSpec<T>&, const T&);         \
  template FluxLoadEstimate<T> flux_load_observer_step<T>(const BlockControlSpec<T>&,                 \
                                                          const Paper2Constants<T>&, const T&,        \
                                                          const AlphaBetaVec<T>&,                     \
                                                          const FluxLoadEstimate<T>&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_OBSERVERS_INSTANTIATE)

}  // namespace imsmc::reference
