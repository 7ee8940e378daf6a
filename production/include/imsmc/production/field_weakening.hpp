// Field weakening of paper 1 sec. 3 ([P1 field weakening] in docs/equations.md): the rotor-flux
// reference psi_rated up to rated speed, psi_rated * omega_rated / |omega| above it.
#ifndef IMSMC_PRODUCTION_FIELD_WEAKENING_HPP
#define IMSMC_PRODUCTION_FIELD_WEAKENING_HPP

#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// A flux reference and how it was obtained.
template <typename T>
struct FluxReference {
  T psi_ref;      ///< rotor-flux reference [Wb]; 0 on a fault
  Status status;  ///< kOk, or the fault below
};

/// psi_ref = psi_rated for |omega| <= omega_rated, else psi_rated * (omega_rated / |omega|).
/// omega and omega_rated share their unit (rad/s, mechanical or electrical); psi_rated in Wb.
///
/// Faults (psi_ref = 0, the documented safe output of the cores): kInvalidGains unless
/// psi_rated and omega_rated are finite and > 0; kNonFiniteInput for a NaN or infinite omega.
///
/// Error: below rated speed psi_rated is returned exactly; above it two correctly rounded
/// operations give |psi_ref - exact| <= gamma_2 |exact|, gamma_2 = 2u/(1 - 2u), while the result
/// is normal. The quotient omega_rated/|omega| is < 1 there, so nothing overflows; a monotone
/// rounding keeps the result non-increasing in |omega| and never above psi_rated, and |omega|
/// is exact, so the result is exactly even in omega.
template <typename T>
FluxReference<T> field_weakening_flux_reference(T psi_rated, T omega_rated, T omega) noexcept {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");
  if (!(internal::all_finite(psi_rated, omega_rated) && psi_rated > T(0) && omega_rated > T(0))) {
    return {T(0), Status::kInvalidGains};
  }
  if (!internal::all_finite(omega)) return {T(0), Status::kNonFiniteInput};
  const T speed = omega < T(0) ? -omega : omega;
  if (speed <= omega_rated) return {psi_rated, Status::kOk};
  return {psi_rated * (omega_rated / speed), Status::kOk};
}

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_FIELD_WEAKENING_HPP
