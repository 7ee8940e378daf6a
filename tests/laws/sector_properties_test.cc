// Properties of the PR-sector laws ([P1 (38)], [P1 (39)], [P1 (40)], [P1 (47)]):
//  - Lyapunov decrease inside the sectors with u = 0 (continuous and discrete),
//  - with the control active and K > K_min, dL/dt < 0 on the active region (certified design),
//  - hysteresis logic of sigma (pointwise and as a stateful RapidCheck test),
//  - discrete law: |s_{k+1}| = K_d delta_k after every active step.
// Designs: the paper-default designs of the independent reference vectors (45-digit P, S, SB,
// Phi, Gamma, SGamma; Delta = r Q, R = (1 - r) Q). Arithmetic at Mp50 (u = 2^-167 ~ 5e-51), so
// the tolerances below are set by the 45-digit design data, not by the working precision.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <rapidcheck/state.h>

#include <cmath>
#include <vector>

#include "imsmc/reference/pr_sector_laws.hpp"
#include "law_vectors.hpp"
#include "support/generators.hpp"
#include "support/sector_generators.hpp"

namespace imsmc::test::laws {
namespace {

using reference::Mat;
using reference::Mp50;
using reference::SectorRegion;
using reference::Vec;

const reference::ContinuousSectorDesign<Mp50>& paper_continuous() {  // Q = 100 I, K = 45
  static const auto d = continuous_design_from<Mp50>(design_vector("pr_sector_continuous", "100"));
  return d;
}
const reference::ContinuousSectorDesign<Mp50>& certified_continuous() {  // Q = diag(1, 0.1), K = 45
  static const auto d = continuous_design_from<Mp50>(design_vector("pr_sector_continuous", "0.1"));
  return d;
}
const reference::DiscreteSectorDesign<Mp50>& paper_discrete() {  // T = 0.01, Q_d = 100 I, Kd = 0.012
  static const auto d = discrete_design_from<Mp50>(design_vector("pr_sector_discrete", "100"));
  return d;
}

/// A 2-state on a polar grid: angle in [0, 2 pi), radius spanning 1e-3 .. 1e2 (the paper's
/// step is 3.14 rad; speeds reach ~10 rad/s).
rc::Gen<Vec<Mp50>> gen_state2() {
  return rc::gen::apply(
      [](double angle, double log_radius) {
        Vec<Mp50> x(2);
        const double rho = std::pow(10.0, log_radius);
        x << Mp50(rho * std::cos(angle)), Mp50(rho * std::sin(angle));
        return x;
      },
      full_range(gen_real(0.0, 6.283185307179586)), full_range(gen_real(-3.0, 2.0)));
}


/// Relative error bound of the 45-digit design data after the few products below: each entry
/// is within 5e-46 relative; the residuals they induce (CARE/DARE) are a few times that, times
/// the norms of the terms. 1e-40 leaves ~10^5 of slack and is still ~10^35 below any O(1)
/// violation (a wrong u changes dL/dt by 2 s u ~ |x|^2).
const Mp50 kDataTol("1e-40");

// ---------------------------------------------------------------------------------------------
// Lyapunov decrease inside the sector, continuous ([P1 (30)]): for u = 0,
// dL/dt = x^T (A^T P + P A) x = s^2 - delta^2 - x^T R x <= -x^T R x on S = {|s| <= delta}.
void check_continuous_inside(const reference::ContinuousSectorDesign<Mp50>& d, const Vec<Mp50>& x) {
  const auto step = reference::pr_sector_continuous_step(d, x, /*sigma_prev=*/0);
  RC_PRE(step.region != SectorRegion::kOutside);
  RC_TAG(reference::sector_region_name(step.region));
  RC_ASSERT(step.sigma == 0);
  RC_ASSERT(step.u == Mp50(0));
  const Mat<Mp50>& A = d.spec.A;
  const Mat<Mp50>& B = d.spec.B;
  const Mat<Mp50> lyap = A.transpose() * d.P + d.P * A;
  // dL/dt along x' = A x + B u, computed from the law's u (not assumed 0).
  const Mp50 Ldot = quad(lyap, x) + Mp50(2) * (x.transpose() * d.P * B).value() * step.u;
  const Mp50 scale = (lyap.cwiseAbs().maxCoeff() + (d.P * B * B.transpose() * d.P).cwiseAbs().maxCoeff() +
                      d.spec.Q.cwiseAbs().maxCoeff()) * x.squaredNorm();
  RC_ASSERT(Ldot <= -quad(d.R, x) + kDataTol * scale);
  // The identity itself (verified numerically, [P1 (30)]).
  using std::abs;
  RC_ASSERT(abs(Ldot - (step.s * step.s - step.delta * step.delta - quad(d.R, x))) <= kDataTol * scale);
}

RC_GTEST_PROP(PrSectorContinuousProperties, LyapunovDecreasesInsideSectorPaperDesign, ()) {
  check_continuous_inside(paper_continuous(), *gen_state2());
}
RC_GTEST_PROP(PrSectorContinuousProperties, LyapunovDecreasesInsideSectorCertifiedDesign, ()) {
  check_continuous_inside(certified_continuous(), *gen_state2());
}

// Discrete ([P1 (47)]): for u = 0, Delta L = x^T (Phi^T P_d Phi - P_d) x = s^2 - delta^2 - x^T R_d x.
RC_GTEST_PROP(PrSectorDiscreteProperties, LyapunovDecreasesInsideSector, ()) {
  const auto& d = paper_discrete();
  const Vec<Mp50> x = *gen_state2();
  const auto step = reference::pr_sector_discrete_step(d, x);
  RC_PRE(step.in_sector);
  RC_ASSERT(step.u == Mp50(0));
  const Vec<Mp50> x_next = d.Phi * x + d.Gamma * step.u;
  const Mp50 dL = quad(d.P, x_next) - quad(d.P, x);
  const Mp50 scale = d.P.cwiseAbs().maxCoeff() * (Mp50(1) + d.Phi.cwiseAbs().maxCoeff() * d.Phi.cwiseAbs().maxCoeff() * 4) *
                     x.squaredNorm();
  RC_ASSERT(dL <= -quad(d.R, x) + kDataTol * scale);
  using std::abs;
  RC_ASSERT(abs(dL - (step.s * step.s - step.delta * step.delta - quad(d.R, x))) <= kDataTol * scale);
}

// ---------------------------------------------------------------------------------------------
// Active control, K > K_min (certified design Q = diag(1, 0.1), K = 45 > 30.37). Outside S_i with
// sigma = 1 ([P1 (40)] derivation, 2K >= SB, K >= K0, (40) at K0 = K0_min positive semidefinite):
//   dL/dt <= -(1 - alpha^2 r + 2 alpha^2 r (K - K0)/SB) x^T Q x < 0.
RC_GTEST_PROP(PrSectorContinuousProperties, ActiveControlDecreasesLyapunovWhenCertified, ()) {
  const auto& d = certified_continuous();
  RC_ASSERT(d.K_ok);
  const Vec<Mp50> x = *gen_state2();
  const auto step = reference::pr_sector_continuous_step(d, x, /*sigma_prev=*/1);
  RC_PRE(step.region != SectorRegion::kInner);
  RC_TAG(reference::sector_region_name(step.region));
  RC_ASSERT(step.sigma == 1);
  const Mat<Mp50>& A = d.spec.A;
  const Mat<Mp50>& B = d.spec.B;
  const Mp50 Ldot = quad(Mat<Mp50>(A.transpose() * d.P + d.P * A), x) +
                    Mp50(2) * (x.transpose() * d.P * B).value() * step.u;
  const Mp50 a2r = d.spec.alpha * d.spec.alpha * d.spec.r;
  const Mp50 rate = Mp50(1) - a2r + Mp50(2) * a2r * (d.spec.K - d.K0) / d.SB;
  const Mp50 xQx = quad(d.spec.Q, x);
  // Slack: the bound's PSD term (40) at K0 = K0_min is singular, and K0 has 45 digits; the
  // other terms carry the data error of kDataTol. All scale with |x|^2 * (|P||A| + K|S|^2/SB).
  const Mp50 scale = (d.P.cwiseAbs().maxCoeff() * 4 + d.spec.K * d.S.squaredNorm() / d.SB) * x.squaredNorm();
  RC_ASSERT(Ldot < Mp50(0));
  RC_ASSERT(Ldot <= -rate * xQx + kDataTol * scale);
}

// While sigma = 1 the law (39) imposes ds/dt = S (A x + B u) = -K s ([P1 (39)]), on both designs.
RC_GTEST_PROP(PrSectorContinuousProperties, ActiveLawImposesSDotEqualsMinusKs, ()) {
  const bool certified = *rc::gen::arbitrary<bool>();
  const auto& d = certified ? certified_continuous() : paper_continuous();
  const Vec<Mp50> x = *gen_state2();
  const auto step = reference::pr_sector_continuous_step(d, x, 1);
  RC_PRE(step.sigma == 1);
  const Mp50 sdot = (d.S * (d.spec.A * x + d.spec.B * step.u)).value();
  using std::abs;
  // S B = SB up to the 45-digit data (S is given, not recomputed): kDataTol of the terms.
  const Mp50 tol = kDataTol * (abs((d.S * d.spec.A * x).value()) + d.spec.K * abs(step.s));
  RC_ASSERT(abs(sdot + d.spec.K * step.s) <= tol);
}

// The same property fails for the paper's own design (Q = 100 I, K = 45 < SB/2 = 913.7): the
// sufficient condition is genuinely needed ([P1 (40)]). A scan of directions finds dL/dt > 0.
TEST(PrSectorContinuousProperties, PaperDesignViolatesActiveDecreaseSomewhere) {
  const auto& d = paper_continuous();
  EXPECT_FALSE(d.K_ok);
  const Mat<Mp50> lyap = d.spec.A.transpose() * d.P + d.P * d.spec.A;
  Mp50 worst = -1;
  int active = 0;
  for (int k = 0; k < 2000; ++k) {
    const double angle = 3.141592653589793 * k / 2000.0;
    Vec<Mp50> x(2);
    x << Mp50(std::cos(angle)), Mp50(std::sin(angle));
    const auto step = reference::pr_sector_continuous_step(d, x, 1);
    if (step.region == SectorRegion::kInner) continue;
    ++active;
    const Mp50 Ldot = quad(lyap, x) + Mp50(2) * (x.transpose() * d.P * d.spec.B).value() * step.u;
    if (Ldot > worst) worst = Ldot;
  }
  EXPECT_GT(active, 100);
  EXPECT_GT(worst, Mp50(1)) << "max dL/dt on the active unit circle = " << reference::to_decimal(worst, 6);
}

// ---------------------------------------------------------------------------------------------
// Hysteresis ([P1 (38)]): sigma = 0 in S_i, 1 outside S, sigma_prev in S_o. Regions are recomputed
// here from s = S x and delta^2 = r x^T Q x (not the record's Delta); states within 1e-40 of a
// boundary are discarded, where the two roundings could legitimately disagree.
SectorRegion expected_region(const reference::ContinuousSectorDesign<Mp50>& d, const Vec<Mp50>& x) {
  using std::abs;
  using std::sqrt;
  const Mp50 s = abs(d.S(0) * x(0) + d.S(1) * x(1));
  const Mp50 delta = sqrt(d.spec.r * quad(d.spec.Q, x));
  const Mp50 guard = kDataTol * (s + delta);
  RC_PRE(abs(s - delta) > guard && abs(s - d.spec.alpha * delta) > guard);
  if (s < d.spec.alpha * delta) return SectorRegion::kInner;
  if (s < delta) return SectorRegion::kOuter;
  return SectorRegion::kOutside;
}

int expected_sigma(SectorRegion region, int sigma_prev) {
  return region == SectorRegion::kInner ? 0 : region == SectorRegion::kOutside ? 1 : sigma_prev;
}

/// States in the box |x1| <= 5, |x2| <= 15 hit all three regions of the certified design.
rc::Gen<Vec<Mp50>> gen_box_state() {
  return rc::gen::apply(
      [](double a, double b) {
        Vec<Mp50> x(2);
        x << Mp50(a), Mp50(b);
        return x;
      },
      full_range(gen_real(-5.0, 5.0)), full_range(gen_real(-15.0, 15.0)));
}

RC_GTEST_PROP(PrSectorHysteresis, SigmaFollowsTheRegion, ()) {
  const auto& d = certified_continuous();
  const Vec<Mp50> x = *gen_box_state();
  const int sigma_prev = *rc::gen::inRange(0, 2);
  const SectorRegion region = expected_region(d, x);
  RC_TAG(reference::sector_region_name(region));
  const auto step = reference::pr_sector_continuous_step(d, x, sigma_prev);
  RC_ASSERT(step.region == region);
  RC_ASSERT(step.sigma == expected_sigma(region, sigma_prev));
  RC_ASSERT((step.u == Mp50(0)) == (step.sigma == 0));
}

// Stateful: the model is the two-state machine sigma; the system under test is the law fed its
// own previous sigma (exactly how a controller loop uses it).
struct HysteresisModel {
  int sigma = 0;  // sigma(0^-) = 0 ([P1 (38)] initial-value convention)
};
struct HysteresisSut {
  int sigma_prev = 0;
};
struct SampleCommand : rc::state::Command<HysteresisModel, HysteresisSut> {
  Vec<Mp50> x = *gen_box_state();
  void checkPreconditions(const HysteresisModel&) const override { (void)expected_region(certified_continuous(), x); }
  void apply(HysteresisModel& model) const override {
    model.sigma = expected_sigma(expected_region(certified_continuous(), x), model.sigma);
  }
  void run(const HysteresisModel& model, HysteresisSut& sut) const override {
    const auto step = reference::pr_sector_continuous_step(certified_continuous(), x, sut.sigma_prev);
    RC_ASSERT(step.sigma == expected_sigma(expected_region(certified_continuous(), x), model.sigma));
    sut.sigma_prev = step.sigma;
  }
  void show(std::ostream& os) const override {
    os << "Sample(" << reference::to_decimal(x(0), 8) << ", " << reference::to_decimal(x(1), 8) << ")";
  }
};

RC_GTEST_PROP(PrSectorHysteresis, StatefulSequenceMatchesTheTwoStateModel, ()) {
  HysteresisModel model;
  HysteresisSut sut;
  rc::state::check(model, sut, rc::state::gen::execOneOfWithArgs<SampleCommand>());
}

// ---------------------------------------------------------------------------------------------
// Discrete law ([P1 (47)]): after an active step, s_{k+1} = S_d (Phi x + Gamma u) =
// -K_d sign(S_d Gamma) sign(s_k) delta_k, so |s_{k+1}| = K_d delta_k. Tolerance: u cancels
// S_d Phi x_k to leave K_d delta_k; the residual is (S_d Gamma - SGamma)/SGamma * |S_d Phi x_k|
// (45-digit data, <= ~2e-45 relative) plus Mp50 rounding: 1e-40 * (|S_d Phi x_k| + K_d delta_k).
void check_discrete_deadbeat(const reference::DiscreteSectorDesign<Mp50>& d, const Vec<Mp50>& x, int sigma_prev) {
  using std::abs;
  const auto step = reference::pr_sector_discrete_step(d, x, sigma_prev);
  RC_PRE(step.sigma == 1);
  RC_TAG(step.in_sector ? "active in band (hysteresis)" : "active outside S_d");
  const Vec<Mp50> x_next = d.Phi * x + d.Gamma * step.u;
  const Mp50 s_next = d.S.dot(x_next.transpose());
  const Mp50 target = -d.spec.Kd * (d.SGamma > 0 ? 1 : -1) * (step.s > 0 ? 1 : -1) * step.delta;
  const Mp50 tol = kDataTol * (abs(d.S.dot((d.Phi * x).transpose())) + d.spec.Kd * step.delta);
  RC_ASSERT(abs(s_next - target) <= tol);
  RC_ASSERT(abs(abs(s_next) - d.spec.Kd * step.delta) <= tol);
}

RC_GTEST_PROP(PrSectorDiscreteProperties, ActiveStepLandsAtKdDelta, ()) {
  check_discrete_deadbeat(paper_discrete(), *gen_state2(), 0);
}

RC_GTEST_PROP(PrSectorDiscreteProperties, ActiveStepLandsAtKdDeltaWithHysteresis, ()) {
  auto d = paper_discrete();
  d.spec.alpha = Mp50("0.28");
  const Vec<Mp50> x = *gen_state2();
  const int sigma_prev = *rc::gen::inRange(0, 2);
  const auto step = reference::pr_sector_discrete_step(d, x, sigma_prev);
  // Hysteresis of [P1 (38)] transposed to samples: off in S_i, on outside S_d, held in the band.
  using std::abs;
  const Mp50 abs_s = abs(step.s);
  const int expected = abs_s <= *d.spec.alpha * step.delta ? 0 : abs_s > step.delta ? 1 : sigma_prev;
  RC_ASSERT(step.sigma == expected);
  RC_ASSERT(step.in_sector == (abs_s <= step.delta));
  check_discrete_deadbeat(d, x, sigma_prev);
}

// The paper's pi-step with the printed discrete law on the exact ZOH model. Expected figures:
// [P1 (47)] ("2 % settling about 1.74 s, max |iqs*| = 1.72 A"), and the number of
// active samples from an independent double-precision Python transcription of [P1 (47)] run on the
// same ZOH model (helper "laws", 2026-12-12): 3 active samples, at k = 0, 101, 242, max |u| =
// 1.71558. (The "5 active samples" of the preliminary simulation quoted in [P1 (47)] correspond to a
// horizon of about 5.4 s, not to 3 s.) 300 samples = 3 s.
TEST(PrSectorDiscreteProperties, PaperStepResponseOnTheZohModel) {
  const auto& d = paper_discrete();
  Vec<Mp50> x(2);
  x << Mp50("-3.14"), Mp50(0);
  int active = 0;
  std::vector<int> active_steps;
  Mp50 max_u = 0;
  int last_outside_2pct = -1;
  for (int k = 0; k < 300; ++k) {
    using std::abs;
    const auto step = reference::pr_sector_discrete_step(d, x);
    if (step.sigma == 1) {
      ++active;
      active_steps.push_back(k);
      const Vec<Mp50> x_next = d.Phi * x + d.Gamma * step.u;
      EXPECT_LE(abs(abs(d.S.dot(x_next.transpose())) - d.spec.Kd * step.delta), kDataTol * (1 + step.delta));
      // Delta L < 0 at every active step (observed in the simulation of [P1 (47)]).
      EXPECT_LT(quad(d.P, x_next) - quad(d.P, x), Mp50(0)) << "k = " << k;
    }
    max_u = std::max(max_u, Mp50(abs(step.u)));
    if (abs(x(0)) > Mp50("0.0628")) last_outside_2pct = k;  // 2 % of the 3.14 step
    x = d.Phi * x + d.Gamma * step.u;
  }
  EXPECT_EQ(active, 3);
  EXPECT_EQ(active_steps, (std::vector<int>{0, 101, 242}));
  EXPECT_NEAR(static_cast<double>(max_u), 1.71558, 1e-5);  // Python value printed to 6 digits
  EXPECT_NEAR(static_cast<double>(max_u), 1.72, 0.005);    // "1.72 A" (3 digits)
  EXPECT_NEAR((last_outside_2pct + 1) * 0.01, 1.74, 0.015);                 // "about 1.74 s"
}

// ---------------------------------------------------------------------------------------------
// Sampled continuous law ([P1 (38)]: sigma evaluated at each controller sample Ts = 0.01 s, u held)
// on the exact ZOH of the position model: the discrete design vector's Phi, Gamma are the ZOH of
// the same (A, B) over Ts = 0.01, so x_{k+1} = Phi x_k + Gamma u_k is the plant exactly.
// pi-step from x0 = (-3.14, 0), 300 samples = 3 s. Expected values: an independent double-precision
// Python transcription of [P1 (38)], [P1 (39)] on the same sampled model (helper "laws", 2026-12-12):
//   Q = 100 I:        sigma switches at k = 0, 2, 153, 161, 232, 240; max |u| = 0.773209
//   Q = diag(1, 0.1): 19 switches (0, 2, 48, 55, ...), max |u| = 2.326278
// and [P1 defaults] ("max |iqs*| = 0.77 A" and "2.33 A"). The scenario claims are
// checked on this model too: |x1| < 1 % of the step within 3 s, u = 0 on some intervals,
// x^T P x non-increasing, switches isolated (never on consecutive samples: no chattering).
struct SampledLoop {
  std::vector<int> switches;
  Mp50 max_u = 0;
  int last_outside_1pct = -1;
  int lyapunov_increases = 0;
  int zero_u_samples = 0;
};

SampledLoop run_sampled_loop(const reference::ContinuousSectorDesign<Mp50>& d) {
  const auto& zoh = paper_discrete();
  SampledLoop out;
  Vec<Mp50> x(2);
  x << Mp50("-3.14"), Mp50(0);
  int sigma = 0;  // sigma(0^-) = 0
  Mp50 L_prev = quad(d.P, x);
  for (int k = 0; k < 300; ++k) {
    using std::abs;
    const auto step = reference::pr_sector_continuous_step(d, x, sigma);
    if (step.sigma != sigma) out.switches.push_back(k);
    sigma = step.sigma;
    out.max_u = std::max(out.max_u, Mp50(abs(step.u)));
    out.zero_u_samples += step.u == Mp50(0) ? 1 : 0;
    if (abs(x(0)) > Mp50("0.0314")) out.last_outside_1pct = k;
    x = zoh.Phi * x + zoh.Gamma * step.u;
    const Mp50 L = quad(d.P, x);
    if (L > L_prev) ++out.lyapunov_increases;
    L_prev = L;
  }
  return out;
}

void expect_isolated_switches(const std::vector<int>& switches) {
  for (std::size_t j = 1; j < switches.size(); ++j) {
    EXPECT_GE(switches[j] - switches[j - 1], 2) << "chattering at k = " << switches[j];
  }
}

TEST(PrSectorContinuousSampled, PaperDesignStepResponse) {
  const SampledLoop loop = run_sampled_loop(paper_continuous());
  EXPECT_EQ(loop.switches, (std::vector<int>{0, 2, 153, 161, 232, 240}));
  EXPECT_NEAR(static_cast<double>(loop.max_u), 0.773209, 1e-6);  // Python, 6 digits
  EXPECT_NEAR(static_cast<double>(loop.max_u), 0.77, 0.005);      // [P1 defaults]
  EXPECT_LT(loop.last_outside_1pct, 299);                         // |x1| < 1 % before 3 s
  EXPECT_GT(loop.zero_u_samples, 100);
  EXPECT_EQ(loop.lyapunov_increases, 0);
  expect_isolated_switches(loop.switches);
}

TEST(PrSectorContinuousSampled, CertifiedDesignStepResponse) {
  const SampledLoop loop = run_sampled_loop(certified_continuous());
  ASSERT_EQ(loop.switches.size(), 19u);
  EXPECT_EQ(std::vector<int>(loop.switches.begin(), loop.switches.begin() + 4), (std::vector<int>{0, 2, 48, 55}));
  EXPECT_NEAR(static_cast<double>(loop.max_u), 2.326278, 1e-6);  // Python, 7 digits
  EXPECT_NEAR(static_cast<double>(loop.max_u), 2.33, 0.005);      // [P1 defaults]
  EXPECT_LT(loop.last_outside_1pct, 299);
  EXPECT_GT(loop.zero_u_samples, 100);
  EXPECT_EQ(loop.lyapunov_increases, 0);
  expect_isolated_switches(loop.switches);
}

}  // namespace
}  // namespace imsmc::test::laws
