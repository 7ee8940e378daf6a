// PR-sector laws of paper 1 ([P1 (38)], [P1 (39)], [P1 (47)]), instantiated for every reference scalar.
#include "imsmc/reference/pr_sector_laws.hpp"

#include <cmath>
#include <string>

#include "imsmc/reference/errors.hpp"

namespace imsmc::reference {
namespace {

template <typename T>
void check_state_size(const Vec<T>& x, Eigen::Index n) {
  if (x.size() != n) {
    throw InputError("wrong_dimension", "x",
                     "expected " + std::to_string(n) + " entries (the state dimension of spec.A), got " +
                         std::to_string(x.size()));
  }
}

void check_flag(int flag) {
  if (flag != 0 && flag != 1) {
    throw InputError("out_of_range", "sigma_prev", "expected 0 or 1, got " + std::to_string(flag));
  }
}

/// sqrt(x^T M x). M = r Q is positive definite, so the exact value is >= 0; the clamp only keeps
/// a rounding-negative quadratic form (possible only for x near 0 relative to cond(M)) from
/// becoming NaN.
template <typename T>
T sector_width(const Mat<T>& M, const Vec<T>& x) {
  using std::sqrt;
  const T q = x.dot(M * x);
  return q > T(0) ? T(sqrt(q)) : T(0);
}

}  // namespace

const char* sector_region_name(SectorRegion region) {
  switch (region) {
    case SectorRegion::kInner: return "inner";
    case SectorRegion::kOuter: return "outer";
    case SectorRegion::kOutside: return "outside";
  }
  return "?";
}

template <typename T>
SectorRegion classify_sector(const T& abs_s, const T& delta, const T& alpha) {
  if (abs_s <= alpha * delta) return SectorRegion::kInner;
  if (abs_s <= delta) return SectorRegion::kOuter;
  return SectorRegion::kOutside;
}

int hysteresis_sigma(SectorRegion region, int sigma_prev) {
  check_flag(sigma_prev);
  switch (region) {
    case SectorRegion::kInner: return 0;
    case SectorRegion::kOuter: return sigma_prev;
    case SectorRegion::kOutside: return 1;
  }
  return 1;
}

template <typename T>
ContinuousSectorStep<T> pr_sector_continuous_step(const ContinuousSectorDesign<T>& design,
                                                  const Vec<T>& x, int sigma_prev) {
  using std::abs;
  const auto& spec = design.spec;
  check_state_size(x, spec.A.rows());
  check_flag(sigma_prev);
  ContinuousSectorStep<T> out;
  out.s = design.S.dot(x.transpose());
  out.delta = sector_width(design.Delta, x);
  const T abs_s = abs(out.s);
  out.region = classify_sector(abs_s, out.delta, spec.alpha);
  out.sigma = hysteresis_sigma(out.region, sigma_prev);
  out.margin_sector = abs_s - out.delta;
  out.margin_inner = abs_s - spec.alpha * out.delta;
  if (out.sigma == 0) {
    out.u = T(0);
  } else {
    // (39): u = -(SB)^{-1} (S A x + K s); SB = B^T P B > 0 for a stabilising CARE solution.
    const T SAx = (design.S * spec.A * x).value();
    out.u = -(SAx + spec.K * out.s) / design.SB;
  }
  return out;
}

template <typename T>
DiscreteSectorStep<T> pr_sector_discrete_step(const DiscreteSectorDesign<T>& design, const Vec<T>& x,
                                              int sigma_prev) {
  using std::abs;
  const auto& spec = design.spec;
  check_state_size(x, spec.A.rows());
  DiscreteSectorStep<T> out;
  out.s = design.S.dot(x.transpose());
  out.delta = sector_width(design.Delta, x);
  const T abs_s = abs(out.s);
  out.in_sector = abs_s <= out.delta;
  out.margin_sector = abs_s - out.delta;
  if (spec.alpha) {
    check_flag(sigma_prev);
    out.margin_inner = abs_s - *spec.alpha * out.delta;
    out.sigma = hysteresis_sigma(classify_sector(abs_s, out.delta, *spec.alpha), sigma_prev);
  } else {
    out.sigma = out.in_sector ? 0 : 1;
  }
  if (out.sigma == 0) {
    out.u = T(0);
    return out;
  }
  if (design.SGamma == T(0)) {
    throw InputError("degenerate_design", "spec",
                     "S_d Gamma = 0: the discrete sector law divides by it and is undefined");
  }
  // sign(S_d Gamma * s_k): s_k != 0 whenever the law is active (outside S_d |s_k| > delta_k >= 0;
  // in the hysteresis band |s_k| > alpha delta_k >= 0), so sgn is +-1; the 0 branch is defensive.
  const T prod = design.SGamma * out.s;
  const T sgn = prod > T(0) ? T(1) : (prod < T(0) ? T(-1) : T(0));
  const T SPhix = (design.S * design.Phi * x).value();
  out.u = -(SPhix + spec.Kd * sgn * out.delta) / design.SGamma;
  return out;
}

#define IMSMC_PR_SECTOR_LAWS_INSTANTIATE(T)                                                        \
  template SectorRegion classify_sector<T>(const T&, const T&, const T&);                          \
  template ContinuousSectorStep<T> pr_sector_continuous_step<T>(const ContinuousSectorDesign<T>&,  \
                                                                const Vec<T>&, int);               \
  template DiscreteSectorStep<T> pr_sector_discrete_step<T>(const DiscreteSectorDesign<T>&,        \
                                                            const Vec<T>&, int);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_PR_SECTOR_LAWS_INSTANTIATE)

}  // namespace imsmc::reference
