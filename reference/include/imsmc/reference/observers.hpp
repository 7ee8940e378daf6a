// Observers of paper 2: the scalar current-magnitude observer ([P2 Im observer], [P2 step 2]) and
// the reduced-order flux/load observer ([P2 (15)]), with the error dynamics (16)/(18),
// the characteristic polynomial (19) and its Jury region.
// Fixed alpha-beta frame; units: rad/s, Wb, A, N m, s. J = [[0,-1],[1,0]].
#ifndef IMSMC_REFERENCE_OBSERVERS_HPP
#define IMSMC_REFERENCE_OBSERVERS_HPP

#include <Eigen/Core>

#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {

/// Im_hat_{k+1} = Im_hat_k + g (Im_k - Im_hat_k), Im_k = |i_k| measured ([P2 Im observer]; error obeys
/// e_{k+1} = (1 - g) e_k, stable for 0 < g < 2).
template <typename T>
T current_magnitude_observer_step(const T& Im_hat, const T& Im, const T& g) {
  return Im_hat + g * (Im - Im_hat);
}

/// Estimates of the reduced-order observer (15).
template <typename T>
struct FluxLoadEstimate {
  T omega_hat;              ///< w_hat [rad/s]
  T TL_hat;                 ///< T_L_hat [N m]
  AlphaBetaVec<T> psi_hat;  ///< Psi_hat [Wb]
};

/// G_k = R(n_p T w_k) = [[cos, -sin], [sin, cos]] of the angle n_p T w_k ([P2 (15)]).
template <typename T>
Eigen::Matrix<T, 2, 2> observer_rotation(const BlockControlSpec<T>& spec, const T& omega);

/// One step of observer (15) ([P2 (15)]), from the measured w_k, i_k and the estimates at k:
///   w_hat_{k+1}   = w_k + c1 i_k^T J psi_hat_k - (T/J) TL_hat_k + l1 (w_k - w_hat_k)
///   TL_hat_{k+1}  = TL_hat_k + l2 (w_k - w_hat_k)
///   psi_hat_{k+1} = a G_k psi_hat_k + (1-a) M G_k i_k,   G_k = R(n_p T w_k)
/// with c1 = (mu/alpha)(1-a) and a = exp(-alpha T) from `constants` (= paper2_constants(spec.motor,
/// spec.T_s)). The applied voltage does not enter (15).
template <typename T>
FluxLoadEstimate<T> flux_load_observer_step(const BlockControlSpec<T>& spec, const Paper2Constants<T>& constants,
                                            const T& omega, const AlphaBetaVec<T>& i,
                                            const FluxLoadEstimate<T>& estimate);

/// Error matrix of (18): [e_w; e_L]_{k+1} = [[-l1, -T/J], [-l2, 1]] [e_w; e_L]_k (zero flux error).
template <typename T>
Eigen::Matrix<T, 2, 2> observer_error_matrix(const T& l1, const T& l2, const T& T_over_J) {
  Eigen::Matrix<T, 2, 2> M;
  M << -l1, -T_over_J, -l2, T(1);
  return M;
}

/// Coefficients of (19): z^2 + a1 z + a2 with a1 = l1 - 1, a2 = -l1 - (T/J) l2.
template <typename T>
struct ObserverPolynomial {
  T a1, a2;
};
template <typename T>
ObserverPolynomial<T> observer_polynomial(const T& l1, const T& l2, const T& T_over_J) {
  return {l1 - T(1), -l1 - T_over_J * l2};
}

/// Jury conditions for z^2 + a1 z + a2 (both roots strictly inside the unit circle):
/// |a2| < 1, 1 + a1 + a2 > 0, 1 - a1 + a2 > 0.
template <typename T>
bool jury_stable(const ObserverPolynomial<T>& p) {
  using std::abs;
  return abs(p.a2) < T(1) && T(1) + p.a1 + p.a2 > T(0) && T(1) - p.a1 + p.a2 > T(0);
}

/// The admissible gain region of [P2 (16)-(19)], in closed form:
/// -1 < l1 < 3 and -(1 + l1) J/T < l2 < min(0, 2(1 - l1)) J/T (equivalent to jury_stable).
template <typename T>
bool observer_gains_admissible(const T& l1, const T& l2, const T& T_over_J) {
  using std::min;
  const T scaled = T_over_J * l2;
  return l1 > T(-1) && l1 < T(3) && scaled > -(T(1) + l1) && scaled < min(T(0), T(2) * (T(1) - l1));
}

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_OBSERVERS_HPP
