// The comparison model of the oracle: every production output is compared
// with the reference value at the production's exact inputs, by a stated metric, against a
// tolerance derived from the core's error budget and a condition estimate computed by the
// reference at the same input.
//
// Metric: the absolute error |y^ - y| (y^ the production value, y the reference value at
// Float128 or higher, itself accurate to far below one production ulp), reported also in ulps of
// the production scalar at y and as a zero-aware relative error. Tolerance: an absolute bound
//   tol = c * u_F * scale
// where u_F is the unit roundoff of the production scalar, `scale` the condition estimate
// (e.g. sum_i |F_i x_i| for a dot product: the size of the terms that are rounded, not of the
// result, which can cancel), and c the constant of the core's error budget (documented next to
// the core's arithmetic in production/). The tolerance is never tuned to make a campaign pass.
#ifndef IMSMC_ORACLE_COMPARE_HPP
#define IMSMC_ORACLE_COMPARE_HPP

#include <cmath>
#include <limits>
#include <string>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {

enum class Verdict { kMatch, kBoundary, kMismatch };
constexpr const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kMatch: return "match";
    case Verdict::kBoundary: return "boundary";
    case Verdict::kMismatch: return "mismatch";
  }
  return "?";
}

/// The rule of every comparison (campaigns and trace checks): an output outside its tolerance
/// is a mismatch; otherwise a decision whose margin is within its rounding sensitivity makes
/// the sample a boundary sample (either branch accepted, the output judged against the branch
/// the production took); otherwise the production must have taken the reference's branch.
constexpr Verdict classify(bool outputs_within_tolerance, bool decision_near_boundary, bool same_branch) {
  if (!outputs_within_tolerance) return Verdict::kMismatch;
  if (decision_near_boundary) return Verdict::kBoundary;
  return same_branch ? Verdict::kMatch : Verdict::kMismatch;
}

using Ref = reference::Float128;  ///< the oracle's working scalar for campaigns

/// One ulp of F at the (exact) value y: 2^(max(e, emin) - p + 1) with 2^e <= |y| < 2^(e+1).
template <typename F>
Ref ulp_of(const Ref& y) {
  constexpr int p = std::numeric_limits<F>::digits;
  constexpr int emin = std::numeric_limits<F>::min_exponent - 1;
  int e = emin;
  if (y != 0) {
    int ey = 0;
    (void)frexp(y, &ey);  // |y| = f 2^ey, f in [0.5, 1): e = ey - 1
    e = std::max(ey - 1, emin);
  }
  return ldexp(Ref(1), e - p + 1);
}

/// x moved by k ulps of F (k < 0 moves down; 0 leaves it): the deliberately wrong productions of
/// the campaign tests and the boundary probes.
template <typename F>
F nudge_ulps(F x, int k) {
  for (int i = 0; i < k; ++i) x = std::nextafter(x, std::numeric_limits<F>::infinity());
  for (int i = 0; i > k; --i) x = std::nextafter(x, -std::numeric_limits<F>::infinity());
  return x;
}

/// Unit roundoff of F (2^-p).
template <typename F>
constexpr double unit_roundoff_of() {
  return std::ldexp(1.0, -std::numeric_limits<F>::digits);
}

/// gamma_n = n u / (1 - n u), the classical bound for n roundings (Higham, Accuracy and
/// Stability of Numerical Algorithms, 2nd ed., Lemma 3.1).
template <typename F>
double gamma_n(int n) {
  const double nu = n * unit_roundoff_of<F>();
  return nu / (1 - nu);
}

/// One output's comparison, with everything a reviewer needs to redo it. Rendering (to_json) is
/// deferred: exact hex/decimal output is slow and only the reported samples need it.
struct OutputCheck {
  std::string name;
  double error_ulps = 0;      ///< |y^ - y| / ulp_F(y)
  double tolerance_ulps = 0;  ///< tol / ulp_F(y)
  bool ok = true;
  double production = 0;  ///< the production value (float and double convert to double exactly)
  Ref reference = 0, abs_error = 0, tolerance_abs = 0;
  const char* basis = "";  ///< how the tolerance was derived (a static string)
  Json to_json() const {
    return Json{{"production", reference::to_hex(production)},
                {"reference", reference::to_decimal(reference, 25)},
                {"abs_error", reference::to_decimal(abs_error, 4)},
                {"error_ulps", error_ulps},
                {"tolerance_abs", reference::to_decimal(tolerance_abs, 4)},
                {"tolerance_ulps", tolerance_ulps},
                {"tolerance_basis", basis},
                {"ok", ok}};
  }
};

/// Compares production value `y_hat` with reference `y` under the absolute tolerance
/// `tol_abs` (>= 0), whose derivation `basis` is stated in words ("gamma_3 sum|F_i x_i| + ...").
template <typename F>
OutputCheck check_output(const char* name, F y_hat, const Ref& y, const Ref& tol_abs, const char* basis) {
  OutputCheck c;
  c.name = name;
  c.reference = y;
  c.tolerance_abs = tol_abs;
  c.basis = basis;
  c.production = static_cast<double>(y_hat);
  const bool finite = std::isfinite(static_cast<double>(y_hat));
  c.abs_error = finite ? Ref(abs(Ref(y_hat) - y)) : Ref(0);
  const Ref ulp = ulp_of<F>(y);
  c.error_ulps = finite ? static_cast<double>(c.abs_error / ulp) : std::numeric_limits<double>::infinity();
  c.tolerance_ulps = static_cast<double>(tol_abs / ulp);
  c.ok = finite && c.abs_error <= tol_abs;
  return c;
}

/// A discrete decision's margin and its rounding sensitivity: if |margin| <= sensitivity the
/// production scalar may legitimately take either branch (the sample is a `boundary` sample).
struct DecisionMargin {
  std::string name;  ///< e.g. "in_sector: |s| - delta"
  Ref margin;        ///< signed, exact enough (reference arithmetic)
  Ref sensitivity;   ///< bound on the production's rounding error in computing the margin
  bool near_boundary() const { return abs(margin) <= sensitivity; }
  Json to_json() const {
    return Json{{"decision", name},
                {"margin", reference::to_decimal(margin, 6)},
                {"sensitivity", reference::to_decimal(sensitivity, 4)},
                {"near_boundary", near_boundary()}};
  }
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_COMPARE_HPP
