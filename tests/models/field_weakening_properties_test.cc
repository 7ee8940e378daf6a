// Properties of field weakening ([P1 field weakening]) over generated psi_rated, omega_rated and
// speeds: the reference (Mp50) and the production function (float, double) are non-increasing in
// |omega|, even in omega and within (0, psi_rated]; the reference is Lipschitz with constant
// psi_rated/omega_rated (hence continuous at rated speed); production matches the reference
// within gamma_2 = 2u/(1 - 2u) relative (two correctly rounded operations above rated speed, the
// exact input below it; inputs are values of the production scalar, so the reference sees the
// same numbers, and the ranges keep every result normal), plus 1e-45 relative for the
// reference's own rounding.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "imsmc/production/field_weakening.hpp"
#include "imsmc/reference/field_weakening.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/generators.hpp"

namespace imsmc::test::models {
namespace {

using reference::Mp50;

/// psi_rated in [0.05, 2] Wb, omega_rated in [1, 1000] rad/s, speeds up to 4 times rated.
struct Case {
  double psi, wr, w1, w2;
};

Case gen_case() {
  const double psi = *full_range(gen_real(0.05, 2.0));
  const double wr = *full_range(gen_real(1.0, 1000.0));
  return {psi, wr, wr * *full_range(gen_real(-4.0, 4.0)), wr * *full_range(gen_real(-4.0, 4.0))};
}

Mp50 ref(double psi, double wr, double w) {
  return reference::field_weakening_flux_reference(Mp50(psi), Mp50(wr), Mp50(w));
}

RC_GTEST_PROP(FieldWeakeningProp, ReferenceShape, ()) {
  const Case c = gen_case();
  const Mp50 f1 = ref(c.psi, c.wr, c.w1), f2 = ref(c.psi, c.wr, c.w2);
  RC_ASSERT(f1 > 0);
  RC_ASSERT(f1 <= Mp50(c.psi));
  RC_ASSERT(ref(c.psi, c.wr, -c.w1) == f1);  // even
  using std::abs;
  if (abs(c.w1) <= abs(c.w2)) RC_ASSERT(f1 >= f2);  // non-increasing in |omega|
  // Lipschitz: |f1 - f2| <= (psi/w_r) ||w1| - |w2|| (+ the reference's rounding)
  const Mp50 lipschitz = Mp50(c.psi) / Mp50(c.wr) * abs(Mp50(abs(c.w1)) - Mp50(abs(c.w2)));
  RC_ASSERT(abs(f1 - f2) <= lipschitz + Mp50("1e-45") * Mp50(c.psi));
  RC_TAG(abs(c.w1) > c.wr ? "weakened" : "rated flux");
}

template <typename T>
void check_production(const Case& c) {
  const T psi = static_cast<T>(c.psi), wr = static_cast<T>(c.wr);
  const T w1 = static_cast<T>(c.w1), w2 = static_cast<T>(c.w2);
  const auto p1 = production::field_weakening_flux_reference<T>(psi, wr, w1);
  const auto p2 = production::field_weakening_flux_reference<T>(psi, wr, w2);
  RC_ASSERT(p1.status == production::Status::kOk);
  RC_ASSERT(p2.status == production::Status::kOk);
  RC_ASSERT(production::field_weakening_flux_reference<T>(psi, wr, -w1).psi_ref == p1.psi_ref);  // even, exactly
  if (std::fabs(w1) <= std::fabs(w2)) RC_ASSERT(p1.psi_ref >= p2.psi_ref);  // monotone, exactly
  RC_ASSERT(p1.psi_ref <= psi);
  RC_ASSERT(p1.psi_ref > T(0));
  const Mp50 exact = reference::field_weakening_flux_reference(Mp50(psi), Mp50(wr), Mp50(w1));
  const Mp50 u = Mp50(std::numeric_limits<T>::epsilon()) / 2;
  const Mp50 gamma2 = 2 * u / (1 - 2 * u);
  using std::abs;
  RC_ASSERT(abs(Mp50(p1.psi_ref) - exact) <= (gamma2 + Mp50("1e-45")) * exact);
  RC_TAG(std::fabs(w1) > wr ? "weakened" : "rated flux");
}

RC_GTEST_PROP(FieldWeakeningProp, ProductionFloatMatchesReferenceWithinGamma2, ()) { check_production<float>(gen_case()); }
RC_GTEST_PROP(FieldWeakeningProp, ProductionDoubleMatchesReferenceWithinGamma2, ()) { check_production<double>(gen_case()); }

}  // namespace
}  // namespace imsmc::test::models
