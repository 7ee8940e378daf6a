// Field weakening of paper 1 sec. 3 ([P1 field weakening] in docs/equations.md): the rotor-flux
// reference is held at its rated value up to rated speed and decreases above it,
//   psi_ref(omega) = psi_rated                          for |omega| <= omega_rated,
//   psi_ref(omega) = psi_rated * omega_rated / |omega|  for |omega| >  omega_rated.
// omega and omega_rated are in the same unit (mechanical or electrical rad/s); psi in Wb.
#ifndef IMSMC_REFERENCE_FIELD_WEAKENING_HPP
#define IMSMC_REFERENCE_FIELD_WEAKENING_HPP

#include <cmath>
#include <string>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::reference {

/// The rotor-flux reference [Wb] at speed omega: continuous (both branches give psi_rated at
/// |omega| = omega_rated), non-increasing in |omega|, even in omega, in (0, psi_rated].
/// @throws InputError("not_finite", field, ...) for a non-finite argument and
///         InputError("out_of_range", field, ...) unless psi_rated > 0 and omega_rated > 0
///         (fields "psi_rated", "omega_rated", "omega").
template <typename T>
T field_weakening_flux_reference(const T& psi_rated, const T& omega_rated, const T& omega) {
  using std::abs;
  using std::isfinite;
  const auto check = [](const T& v, const char* field, bool positive) {
    if (!isfinite(v)) throw InputError("not_finite", field, "value must be finite");
    if (positive && !(v > 0)) {
      throw InputError("out_of_range", field, "must be > 0, got " + to_decimal(v, 17));
    }
  };
  check(psi_rated, "psi_rated", true);
  check(omega_rated, "omega_rated", true);
  check(omega, "omega", false);
  const T speed = abs(omega);
  if (speed <= omega_rated) return psi_rated;
  return psi_rated * omega_rated / speed;
}

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_FIELD_WEAKENING_HPP
