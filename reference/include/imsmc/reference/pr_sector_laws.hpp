// PR-sector control laws of paper 1 ([P1 (39)], [P1 (40)], [P1 (47)] in docs/equations.md): the
// continuous law (39) with the hysteresis dead zone sigma ([P1 (38)]) and the discrete law of
// sec. 5 as printed, with an optional inner-sector hysteresis ([P1 (47)]). One evaluation per
// controller sample; state x is the design model's state (paper 1 eq. 6:
// x = [theta_m - theta_m*, omega_m], n = 2, but any n works).
//
// Conventions shared by both laws (the decisions the differential oracle re-checks):
//   s = S x (switching function), delta = sqrt(x^T Delta x) >= 0 (sector half-width),
//   sector S = {|s| <= delta}, inner sector S_i = {|s| <= alpha delta}, outer band
//   S_o = {alpha delta < |s| <= delta}. Boundaries belong to the inner set (<=), as in [P1 (38)].
#ifndef IMSMC_REFERENCE_PR_SECTOR_LAWS_HPP
#define IMSMC_REFERENCE_PR_SECTOR_LAWS_HPP

#include <optional>

#include "imsmc/reference/design_records.hpp"
#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference {

/// Where a state lies relative to the sector ([P1 (38)]).
enum class SectorRegion {
  kInner,    ///< |s| <= alpha delta (x in S_i)
  kOuter,    ///< alpha delta < |s| <= delta (x in S_o)
  kOutside,  ///< |s| > delta (x not in S)
};

/// "inner", "outer" or "outside" (the eval op's `region` strings).
const char* sector_region_name(SectorRegion region);

/// Classifies |s| against the sector: inner if abs_s <= alpha delta, outer if <= delta, else
/// outside. @pre abs_s >= 0, delta >= 0, 0 < alpha < 1.
template <typename T>
SectorRegion classify_sector(const T& abs_s, const T& delta, const T& alpha);

/// Hysteresis dead zone sigma ([P1 (38)]): 0 in S_i, sigma_prev in S_o, 1 outside S.
/// @throws InputError("out_of_range", "sigma_prev", ...) unless sigma_prev is 0 or 1.
int hysteresis_sigma(SectorRegion region, int sigma_prev);

/// One sample of the continuous PR-sector law (39), sigma per [P1 (38)].
template <typename T>
struct ContinuousSectorStep {
  T u;                  ///< control input [design-model input units; iqs* in A for paper 1]
  int sigma = 0;        ///< sigma(t) in {0, 1}
  T s;                  ///< S x
  T delta;              ///< sqrt(x^T Delta x)
  SectorRegion region;  ///< region of x
  /// Decision margins for the oracle: |s| - delta (> 0: outside S) and |s| - alpha delta
  /// (> 0: not in S_i). A sample whose margin is within rounding of 0 sits on a switching boundary.
  T margin_sector;
  T margin_inner;
};

/// u = -sigma (SB)^{-1} (S A x + K s) (eq. 39; ds/dt = -K s while sigma = 1).
/// @param design  continuous design (uses spec.A, spec.alpha, spec.K, S, SB, Delta)
/// @param x       state, n entries (n = design.spec.A.rows())
/// @param sigma_prev sigma of the previous sample (0 or 1); it matters only in the outer band.
///        Initial-value convention ([P1 (38)]): sigma(0^-) = 0, i.e. pass 0 at the first sample.
/// @throws InputError("wrong_dimension", "x", ...) if x has the wrong size,
///         InputError("out_of_range", "sigma_prev", ...) unless sigma_prev is 0 or 1.
template <typename T>
ContinuousSectorStep<T> pr_sector_continuous_step(const ContinuousSectorDesign<T>& design,
                                                  const Vec<T>& x, int sigma_prev);

/// One sample of the discrete PR-sector law of paper 1 sec. 5 ([P1 (47)]).
template <typename T>
struct DiscreteSectorStep {
  T u;             ///< u_k
  T s;             ///< s_k = S_d x_k
  T delta;         ///< delta_k = sqrt(x_k^T Delta_d x_k)
  bool in_sector = false;  ///< |s_k| <= delta_k (x_k in S_d), whatever the hysteresis says
  int sigma = 0;   ///< 1 when the switching law is applied (u_k != 0 branch), else 0
  /// Decision margins: |s_k| - delta_k, and |s_k| - alpha delta_k when spec.alpha is set.
  T margin_sector;
  std::optional<T> margin_inner;
};

/// u_k = 0 if |s_k| <= delta_k, else u_k = -(S_d Gamma)^{-1} (S_d Phi x_k + K_d sign(S_d Gamma s_k) delta_k)
/// (as printed; then s_{k+1} = S_d(Phi x_k + Gamma u_k) = -K_d sign(S_d Gamma) sign(s_k) delta_k).
///
/// Without spec.alpha (the printed law) sigma_prev is ignored and the law is active exactly when
/// x_k is outside S_d. With spec.alpha (optional inner-sector hysteresis, [P1 (47)]) the active
/// flag follows hysteresis_sigma: off in S_i = {|s| <= alpha delta}, on outside S_d, unchanged in
/// the band, so the step needs the previous sample's sigma (initial convention: 0).
/// @throws InputError("wrong_dimension", "x", ...); InputError("out_of_range", "sigma_prev", ...)
///         when alpha is set and sigma_prev is not 0/1; InputError("degenerate_design", "spec", ...)
///         when the law is active and S_d Gamma == 0 (the law is undefined).
template <typename T>
DiscreteSectorStep<T> pr_sector_discrete_step(const DiscreteSectorDesign<T>& design, const Vec<T>& x,
                                              int sigma_prev = 0);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_PR_SECTOR_LAWS_HPP
