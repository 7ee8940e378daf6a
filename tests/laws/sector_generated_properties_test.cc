// PR-sector properties on GENERATED designs: random controllable (A, B), Q > 0, r, alpha,
// K, Ts run through the design core (sector_design.hpp) at Mp50, then through the laws:
//  - Lyapunov decrease inside the sectors with u = 0 (continuous and discrete),
//  - with K > K_min, dL/dt <= -(1 - alpha^2 r + 2 alpha^2 r (K - K0)/SB) x^T Q x on the active region,
//  - discrete deadbeat |s_{k+1}| = K_d delta_k after every active step.
// Tolerances use the residual matrix E of the computed P, formed here (not the design's scalar):
// dL/dt + x^T R x - (s^2 - delta^2) = x^T E x, |x^T E x| <= ||E||_F |x|^2; plus Mp50 rounding of the
// quadratic forms, 1e-44 (~2e6 u) times the size of their terms.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <stdexcept>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/generators.hpp"
#include "support/sector_generators.hpp"

namespace imsmc::test::laws {
namespace {

using reference::Mat;
using reference::Mp50;
using reference::Vec;

const Mp50 kRoundPerTerm("1e-44");

/// A continuous design with n in {2, 3}; designs the core rejects (uncontrollable) are discarded.
reference::ContinuousSectorDesign<Mp50> gen_continuous_design() {
  return design_or_discard([] { return reference::design_continuous_sector(gen_continuous_sector_spec()); });
}

/// Uniform states and states on the design's sector and band edges (sector_generators.hpp).
template <typename Design>
Vec<Mp50> gen_design_state(const Design& d) {
  return gen_sector_state(d);
}

/// ||A^T P + P A - P B B^T P + Q||_F, formed at Mp50.
Mp50 care_residual_norm(const reference::ContinuousSectorDesign<Mp50>& d) {
  const auto& A = d.spec.A;
  const auto& B = d.spec.B;
  return (A.transpose() * d.P + d.P * A - d.P * B * B.transpose() * d.P + d.spec.Q).norm();
}

RC_GTEST_PROP(PrSectorGeneratedDesigns, ContinuousLyapunovDecreasesInsideSector, ()) {
  const auto d = gen_continuous_design();
  const Vec<Mp50> x = gen_design_state(d);
  const auto step = reference::pr_sector_continuous_step(d, x, 0);
  RC_PRE(step.region != reference::SectorRegion::kOutside);
  RC_TAG(d.spec.A.rows());
  RC_ASSERT(step.u == Mp50(0));
  const Mat<Mp50> lyap = d.spec.A.transpose() * d.P + d.P * d.spec.A;
  const Mp50 Ldot = quad(lyap, x) + Mp50(2) * (x.transpose() * d.P * d.spec.B).value() * step.u;
  const Mp50 terms = (max_abs(lyap) + max_abs(d.P * d.spec.B * d.spec.B.transpose() * d.P) + max_abs(d.spec.Q)) *
                     Mp50(d.spec.A.rows());
  const Mp50 tol = (care_residual_norm(d) + kRoundPerTerm * terms) * x.squaredNorm();
  RC_ASSERT(Ldot <= -quad(d.R, x) + tol);
}

RC_GTEST_PROP(PrSectorGeneratedDesigns, ActiveControlDecreasesLyapunovAboveKmin, ()) {
  auto d = gen_continuous_design();
  // K above K_min = max(SB/2, K0) by a generated factor; the record is re-derived for this K.
  d.spec.K = d.K_min * Mp50(*full_range(gen_real(1.01, 4.0)));
  d.K_ok = true;
  const Vec<Mp50> x = gen_design_state(d);
  const auto step = reference::pr_sector_continuous_step(d, x, 1);
  RC_PRE(step.region != reference::SectorRegion::kInner);
  RC_ASSERT(step.sigma == 1);
  const Mat<Mp50> lyap = d.spec.A.transpose() * d.P + d.P * d.spec.A;
  const Mp50 Ldot = quad(lyap, x) + Mp50(2) * (x.transpose() * d.P * d.spec.B).value() * step.u;
  const Mp50 a2r = d.spec.alpha * d.spec.alpha * d.spec.r;
  const Mp50 rate = Mp50(1) - a2r + Mp50(2) * a2r * (d.spec.K - d.K0) / d.SB;
  // Slack: E of the CARE, and the (40) term 2 K0 alpha^2 r Q + N, PSD at the exact K0_min but
  // singular, so its computed K0 may sit a rounding below: |N|, K0 |Q| times kRoundPerTerm.
  const Mat<Mp50> SA = d.S * d.spec.A;
  const Mat<Mp50> N = d.S.transpose() * SA + SA.transpose() * d.S;
  const Mp50 n = Mp50(d.spec.A.rows());
  const Mp50 tol = (care_residual_norm(d) +
                    kRoundPerTerm * n * (max_abs(lyap) + max_abs(N) / d.SB + d.K0 * max_abs(d.spec.Q) +
                                  d.spec.K * d.S.squaredNorm() / d.SB)) *
                   x.squaredNorm();
  RC_ASSERT(Ldot <= -rate * quad(d.spec.Q, x) + tol);
}

reference::DiscreteSectorDesign<Mp50> gen_discrete_design() {
  return design_or_discard([] { return reference::design_discrete_sector(gen_discrete_sector_spec()); });
}

RC_GTEST_PROP(PrSectorGeneratedDesigns, DiscreteLyapunovDecreasesInsideSector, ()) {
  const auto d = gen_discrete_design();
  const Vec<Mp50> x = gen_design_state(d);
  const auto step = reference::pr_sector_discrete_step(d, x);
  RC_PRE(step.in_sector);
  RC_ASSERT(step.u == Mp50(0));
  const Vec<Mp50> x_next = d.Phi * x + d.Gamma * step.u;
  const Mp50 dL = quad(d.P, x_next) - quad(d.P, x);
  // DARE residual matrix: Phi^T P Phi - P - Phi^T P G (1 + G^T P G)^{-1} G^T P Phi + Q.
  const Mp50 g = (d.Gamma.transpose() * d.P * d.Gamma).value();
  const Mat<Mp50> PhiPG = d.Phi.transpose() * d.P * d.Gamma;
  const Mat<Mp50> E = d.Phi.transpose() * d.P * d.Phi - d.P - PhiPG * PhiPG.transpose() / (Mp50(1) + g) + d.spec.Q;
  const Mp50 terms = (max_abs(d.P) * (Mp50(1) + max_abs(d.Phi) * max_abs(d.Phi)) + max_abs(d.spec.Q)) *
                     Mp50(d.spec.A.rows() * d.spec.A.rows());
  const Mp50 tol = (E.norm() + kRoundPerTerm * terms) * x.squaredNorm();
  RC_ASSERT(dL <= -quad(d.R, x) + tol);
}

RC_GTEST_PROP(PrSectorGeneratedDesigns, DiscreteActiveStepLandsAtKdDelta, ()) {
  const auto d = gen_discrete_design();
  const Vec<Mp50> x = gen_design_state(d);
  const auto step = reference::pr_sector_discrete_step(d, x);
  RC_PRE(step.sigma == 1);
  using std::abs;
  const Vec<Mp50> x_next = d.Phi * x + d.Gamma * step.u;
  const Mp50 s_next = d.S.dot(x_next.transpose());
  // SGamma = S Gamma at working precision, so the cancellation leaves rounding only:
  // kRoundPerTerm * (|S||Phi x| + |S||Gamma||u| + K_d delta).
  const Mp50 tol = kRoundPerTerm * (d.S.norm() * ((d.Phi * x).norm() + d.Gamma.norm() * abs(step.u)) + d.spec.Kd * step.delta);
  RC_ASSERT(abs(abs(s_next) - d.spec.Kd * step.delta) <= tol);
  // and on the side opposite to s_k when S_d Gamma > 0 ([P1 (47)]: -K_d sign(S_d Gamma) sign(s_k) delta_k).
  const Mp50 target = -d.spec.Kd * (d.SGamma > 0 ? 1 : -1) * (step.s > 0 ? 1 : -1) * step.delta;
  RC_ASSERT(abs(s_next - target) <= tol);
}

}  // namespace
}  // namespace imsmc::test::laws
