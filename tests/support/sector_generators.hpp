// RapidCheck generators of paper 1 sector designs at Mp50 for the property tests of the laws
// and of the proofs: specs with n in {2, 3} drawn over the whole size range, and the states
// the laws are evaluated at (uniform, and on the sector and band edges of the design). Values are
// doubles, exact in Mp50, except the edge states (roots at Mp50).
#ifndef IMSMC_TESTS_SUPPORT_SECTOR_GENERATORS_HPP
#define IMSMC_TESTS_SUPPORT_SECTOR_GENERATORS_HPP

#include <rapidcheck.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/generators.hpp"

namespace imsmc::test {

inline reference::Mat<reference::Mp50> to_mp(const Eigen::MatrixXd& M) { return M.cast<reference::Mp50>(); }
inline reference::Mp50 quad(const reference::Mat<reference::Mp50>& M, const reference::Vec<reference::Mp50>& x) {
  return x.dot(M * x);
}
inline reference::Mp50 max_abs(const reference::Mat<reference::Mp50>& M) { return M.cwiseAbs().maxCoeff(); }

/// A state with entries in [-5, 5].
inline reference::Vec<reference::Mp50> gen_sector_state(Eigen::Index n) {
  const Eigen::MatrixXd x = *full_range(gen_matrix(static_cast<int>(n), 1, -5.0, 5.0));
  return reference::Vec<reference::Mp50>(x.cast<reference::Mp50>());
}

/// The band edges of a design: the outer sector boundary |s| = delta (c = 1) and, for a design
/// with hysteresis, the inner sector boundary |s| = alpha delta (c = alpha) ([P1 (38)]).
template <typename Design>
std::vector<reference::Mp50> sector_edge_factors(const Design& d) {
  std::vector<reference::Mp50> c{reference::Mp50(1)};
  if constexpr (requires { d.spec.alpha.value(); }) {
    if (d.spec.alpha) c.push_back(*d.spec.alpha);
  } else {
    c.push_back(d.spec.alpha);
  }
  return c;
}

/// A state for the laws of design `d`: half the cases uniform in [-5, 5]^n (gen_sector_state),
/// the other half on a band edge (sector_edge_factors): x = v + lambda w with v, w uniform and
/// lambda a root of (S x)^2 = c^2 x^T Delta x, exact up to Mp50 rounding, so the region is
/// decided by the last digits and both sides of each edge occur. A line without a root (its
/// quadratic has no real zero) keeps x = v.
template <typename Design>
reference::Vec<reference::Mp50> gen_sector_state(const Design& d) {
  using reference::Mp50;
  using std::sqrt;
  const Eigen::Index n = d.spec.A.rows();
  const reference::Vec<Mp50> v = gen_sector_state(n);
  const auto edges = sector_edge_factors(d);
  const std::size_t pick = *full_range(rc::gen::inRange<std::size_t>(0, 2 * edges.size()));
  if (pick >= edges.size()) return v;
  const reference::Vec<Mp50> w = gen_sector_state(n);
  const Mp50 c2 = edges[pick] * edges[pick];
  const Mp50 sv = d.S.dot(v.transpose()), sw = d.S.dot(w.transpose());
  const Mp50 qa = sw * sw - c2 * quad(d.Delta, w);
  const Mp50 qb = Mp50(2) * (sv * sw - c2 * v.dot(d.Delta * w));
  const Mp50 qc = sv * sv - c2 * quad(d.Delta, v);
  const Mp50 disc = qb * qb - Mp50(4) * qa * qc;
  if (qa == Mp50(0) || disc < Mp50(0)) return v;
  const Mp50 root = *full_range(rc::gen::arbitrary<bool>()) ? Mp50(1) : Mp50(-1);
  const Mp50 lambda = (-qb + root * sqrt(disc)) / (Mp50(2) * qa);
  return v + lambda * w;
}

/// A sector spec's plant and weight, generated in this order: n in {2, 3}, A in [-3, 3],
/// B in [-2, 2], Q >= 0.2 I; the law's parameters are the caller's.
template <typename Spec>
Spec gen_sector_plant() {
  const int n = *full_range(rc::gen::inRange(2, 4));
  Spec spec;
  spec.A = to_mp(*full_range(gen_matrix(n, n, -3.0, 3.0)));
  spec.B = to_mp(*full_range(gen_matrix(n, 1, -2.0, 2.0)));
  spec.Q = to_mp(*full_range(gen_spd(n, 0.2)));
  return spec;
}

/// A law parameter drawn from [lo, hi] over the whole range (full_range), as a Mp50.
inline reference::Mp50 gen_mp50(double lo, double hi) { return reference::Mp50(*full_range(gen_real(lo, hi))); }

/// A continuous spec: A, B, Q of gen_sector_plant, r in [0.1, 0.95], alpha in [0.1, 0.9],
/// K = 1 (callers set the K they study).
inline reference::ContinuousSectorSpec<reference::Mp50> gen_continuous_sector_spec() {
  auto spec = gen_sector_plant<reference::ContinuousSectorSpec<reference::Mp50>>();
  spec.r = gen_mp50(0.1, 0.95);
  spec.alpha = gen_mp50(0.1, 0.9);
  spec.K = reference::Mp50(1);
  return spec;
}

/// A discrete spec: A, B, Q as above, Ts in [0.005, 0.3] s, r in [0.1, 0.95], Kd in [0, 1].
inline reference::DiscreteSectorSpec<reference::Mp50> gen_discrete_sector_spec() {
  auto spec = gen_sector_plant<reference::DiscreteSectorSpec<reference::Mp50>>();
  spec.Ts = gen_mp50(0.005, 0.3);
  spec.r = gen_mp50(0.1, 0.95);
  spec.Kd = gen_mp50(0.0, 1.0);
  return spec;
}

/// The design `design()` returns; a spec the design rejects (uncontrollable, no stabilising
/// solution) is discarded, not a failure.
template <typename Design>
auto design_or_discard(Design&& design) -> decltype(design()) {
  try {
    return design();
  } catch (const InputError& e) {
    RC_DISCARD(e.what());
  } catch (const NumericalError& e) {
    RC_DISCARD(e.what());
  }
  throw std::logic_error("unreachable");
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_SECTOR_GENERATORS_HPP
