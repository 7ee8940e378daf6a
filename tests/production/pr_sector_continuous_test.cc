// Tests of the production sampled continuous PR-sector core ([P1 (39)], [P1 (38)]):
// reference vectors, the closed form ds/dt = -K s when sigma = 1, the [P1 (38)] hysteresis and
// its initial-value convention, a sampled closed loop, and every bad-input path.
#include "imsmc/production/pr_sector_continuous.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "production_test_util.hpp"
#include "support/generators.hpp"

namespace imsmc::production::test {
namespace {

template <typename T>
using ContinuousCore = PrSectorContinuous<T, 2>;

/// Paper-1 continuous design with the certified Q = diag(1, 0.1) ([P1 (40)], [P1 defaults]),
/// S, SB, P from the 45-digit reference "design" record.
struct ContinuousDesign {
  Matrix<LD, 2> A{{{0.0L, 1.0L}, {0.0L, -0.1L}}};
  Vector<LD, 2> B{0.0L, 182.655L};
  Matrix<LD, 2> Delta{{{0.91L, 0.0L}, {0.0L, 0.091L}}};  // r Q with r = 0.91
  Vector<LD, 2> S;
  LD SB;
  LD K = 45.0L, alpha = 0.28L;
};

ContinuousDesign design() {
  for (const auto& v : reference_vectors("design")) {
    const auto& spec = v["request"]["spec"];
    if (spec["law"] != "pr_sector_continuous" || spec["Q"][1][1] != "0.1") continue;
    ContinuousDesign d{};
    d.S = {ld(v["expected"]["S"][0]), ld(v["expected"]["S"][1])};
    d.SB = ld(v["expected"]["SB"]);
    return d;
  }
  std::abort();
}

template <typename T>
typename ContinuousCore<T>::Gains continuous_paper_gains() {
  const ContinuousDesign d = design();
  auto r = ContinuousCore<T>::Gains::from_design(d.A, d.B, d.S, d.Delta, d.K, d.alpha);
  EXPECT_EQ(r.status, Status::kOk);
  return r.gains;
}

/// Budget of pr_sector_continuous.hpp with `extra` additional roundings per operand.
struct ContinuousBounds {
  LD s, delta, u, gx_exact, s_exact, delta_exact;
};
template <typename T>
ContinuousBounds budget(const ContinuousDesign& d, const Vector<LD, 2>& x, int extra) {
  const LD uT = unit_roundoff<T>();
  LD sum_s = 0, sum_g = 0, s = 0, gx = 0;
  for (int j = 0; j < 2; ++j) {
    LD sa = 0;
    for (int i = 0; i < 2; ++i) sa += d.S[i] * d.A[i][j];
    const LD G = (sa + d.K * d.S[j]) / d.SB;
    sum_s += std::fabs(d.S[j] * x[j]);
    sum_g += std::fabs(G * x[j]);
    s += d.S[j] * x[j];
    gx += G * x[j];
  }
  LD quad_abs = 0, quad = 0;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      quad_abs += std::fabs(x[i] * d.Delta[i][k] * x[k]);
      quad += x[i] * d.Delta[i][k] * x[k];
    }
  ContinuousBounds b{};
  b.delta_exact = std::sqrt(quad);
  b.s = gamma_n<T>(2 + extra) * sum_s;
  b.delta = gamma_n<T>(3 + extra) * quad_abs / (2 * b.delta_exact) + (1 + extra) * uT * b.delta_exact;
  b.u = gamma_n<T>(2 + extra) * sum_g;
  b.gx_exact = gx;
  b.s_exact = s;
  return b;
}

template <typename T>
void continuous_reference_vectors() {
  const ContinuousDesign d = design();
  ContinuousCore<T> core(continuous_paper_gains<T>());
  for_each_reference_vector("pr_sector_continuous.step", 5, [&](const nlohmann::json& v) {
    const Vector<LD, 2> xe{ld(v["request"]["x"][0]), ld(v["request"]["x"][1])};
    core.set_sigma(v["request"]["sigma_prev"].get<int>() != 0);
    const auto out = core.step({static_cast<T>(xe[0]), static_cast<T>(xe[1])});
    const auto& e = v["expected"];
    // Tolerance: budget with two extra roundings (gains -> T, decimal x -> T).
    const ContinuousBounds b = budget<T>(d, xe, 2);
    EXPECT_EQ(out.status, Status::kOk);
    EXPECT_EQ(out.sigma, e["sigma"].get<int>() != 0);
    const std::string region = e["region"];
    const SectorRegion expected_region = region == "inner"   ? SectorRegion::kInner
                                         : region == "outer" ? SectorRegion::kOuter
                                                             : SectorRegion::kOutside;
    EXPECT_EQ(out.region, expected_region);
    EXPECT_LE(std::fabs(out.u - ld(e["u"])), b.u) << "u=" << out.u;
    EXPECT_LE(std::fabs(out.s - ld(e["s"])), b.s) << "s=" << out.s;
    EXPECT_LE(std::fabs(out.delta - ld(e["delta"])), b.delta) << "delta=" << out.delta;
  });
}
TEST(PrSectorContinuous, ReferenceVectorsDouble) { continuous_reference_vectors<double>(); }
TEST(PrSectorContinuous, ReferenceVectorsFloat) { continuous_reference_vectors<float>(); }

/// Closed form ([P1 (39)]): with sigma = 1, ds/dt = S(A x + B u) = -K s.
template <typename T>
void sliding_rate_property() {
  const ContinuousDesign d = design();
  ContinuousCore<T> core(continuous_paper_gains<T>());
  core.set_sigma(true);
  const T x0 = static_cast<T>(*imsmc::test::gen_real(-5.0, 5.0));
  const T x1 = static_cast<T>(*imsmc::test::gen_real(-20.0, 20.0));
  const auto out = core.step({x0, x1});
  RC_ASSERT(out.status == Status::kOk);
  RC_CLASSIFY(out.region == SectorRegion::kInner, "inner");
  if (!out.sigma) {
    RC_ASSERT(out.region == SectorRegion::kInner);
    RC_ASSERT(out.u == T(0));
    return;
  }
  const Vector<LD, 2> x{x0, x1};
  LD sdot = 0;
  for (int i = 0; i < 2; ++i) sdot += d.S[i] * (d.A[i][0] * x[0] + d.A[i][1] * x[1] + d.B[i] * LD(out.u));
  const ContinuousBounds b = budget<T>(d, x, 1);
  // Tolerance: S(Ax + Bu^) + K s = SB (u^ - u), so SB times the u bound, plus the long-double
  // evaluation (~1e-17 relative of the terms, bounded by 1e-15 (|S A x| + K|s|)).
  const LD tol = d.SB * b.u + 1e-15L * (std::fabs(d.SB * b.gx_exact) + d.K * std::fabs(b.s_exact));
  RC_ASSERT(std::fabs(sdot + d.K * b.s_exact) <= tol);
}
RC_GTEST_PROP(PrSectorContinuousProp, SlidingRateIsMinusKsDouble, ()) { sliding_rate_property<double>(); }
RC_GTEST_PROP(PrSectorContinuousProp, SlidingRateIsMinusKsFloat, ()) { sliding_rate_property<float>(); }

template <typename T>
PrSectorContinuousGains<T, 2> region_gains() {
  // s = x0, delta = |x1|, alpha = 1/4, G = [1, 3].
  PrSectorContinuousGains<T, 2> g{};
  g.S = {T(1), T(0)};
  g.G = {T(1), T(3)};
  g.SB = T(2);
  g.Delta = {{{T(0), T(0)}, {T(0), T(1)}}};
  g.alpha = T(0.25);
  return g;
}

TEST(PrSectorContinuous, HysteresisAndInitialValueConvention) {
  ContinuousCore<double> core(region_gains<double>());
  auto o = core.step({0.5, 1.0});  // outer band at start: sigma(0-) = 0 -> off
  EXPECT_EQ(o.region, SectorRegion::kOuter);
  EXPECT_FALSE(o.sigma);
  EXPECT_EQ(o.u, 0.0);
  o = core.step({2.0, 1.0});
  EXPECT_EQ(o.region, SectorRegion::kOutside);
  EXPECT_TRUE(o.sigma);
  EXPECT_EQ(o.u, -(2.0 + 3.0));
  o = core.step({-0.5, 1.0});
  EXPECT_EQ(o.region, SectorRegion::kOuter);
  EXPECT_TRUE(o.sigma);  // kept
  EXPECT_EQ(o.u, -(-0.5 + 3.0));
  o = core.step({0.25, 1.0});  // |s| = alpha delta exactly: inner (<=)
  EXPECT_EQ(o.region, SectorRegion::kInner);
  EXPECT_FALSE(o.sigma);
  o = core.step({1.0, 1.0});  // |s| = delta exactly: outer (<=)
  EXPECT_EQ(o.region, SectorRegion::kOuter);
  EXPECT_FALSE(o.sigma);
  core.step({3.0, 1.0});
  EXPECT_TRUE(core.sigma());
  core.reset();
  EXPECT_FALSE(core.sigma());
}

/// Stateful check of the [P1 (38)] hysteresis against an independent model of the rule, over
/// random sample sequences. With S = [1, 0], Delta = diag(0, 1), alpha = 1/4 the core computes
/// s = x0 and delta = sqrt(fl(x1^2)) = |x1| exactly (IEEE: sqrt of a correctly rounded square
/// returns |x1| without under/overflow) and alpha delta exactly, so the model can decide the
/// regions on exact values: the core must agree bit for bit, including at the boundaries.
RC_GTEST_PROP(PrSectorContinuousProp, HysteresisMatchesItem3Model, ()) {
  ContinuousCore<double> core(region_gains<double>());
  const auto n = *rc::gen::inRange(1, 60);
  bool model_sigma = false;  // sigma(0-) = 0
  for (int k = 0; k < n; ++k) {
    // Ratios |x0|/|x1| spread over all three regions, exact boundary hits included.
    const double x1 = *rc::gen::element(1.0, -2.0, 0.5, 3.0);
    const double ratio = *rc::gen::element(0.0, 0.1, 0.25, 0.3, 0.9, 1.0, 1.1, 5.0);
    const double x0 = (*rc::gen::arbitrary<bool>() ? 1.0 : -1.0) * ratio * std::fabs(x1);
    if (*rc::gen::inRange(0, 20) == 0) {
      core.reset();
      model_sigma = false;
    }
    const auto o = core.step({x0, x1});
    const double as = std::fabs(x0), d = std::fabs(x1);
    const SectorRegion region = as > d ? SectorRegion::kOutside : (as <= 0.25 * d ? SectorRegion::kInner : SectorRegion::kOuter);
    if (region == SectorRegion::kOutside) model_sigma = true;
    if (region == SectorRegion::kInner) model_sigma = false;
    RC_ASSERT(o.region == region);
    RC_ASSERT(o.sigma == model_sigma);
    RC_ASSERT(o.u == (model_sigma ? -(x0 + 3 * x1) : 0.0));
  }
}

/// Paper-1 step scenario, sampled at Ts = 0.01 with ZOH on the exact discretisation of (A, B)
/// (Phi, Gamma from the reference "design" record of the discrete law: same A, B, Ts).
template <typename T>
void sampled_closed_loop() {
  const DiscreteDesign zoh = paper1_discrete_design();
  ContinuousCore<T> core(continuous_paper_gains<T>());
  Vector<LD, 2> x{-3.14L, 0.0L};
  int switches = 0;
  bool prev = false;
  for (int k = 0; k < 150; ++k) {
    const auto o = core.step({static_cast<T>(x[0]), static_cast<T>(x[1])});
    ASSERT_EQ(o.status, Status::kOk);
    if (k == 0) {
      EXPECT_TRUE(o.sigma);  // s0 = -3.14, delta0 = 2.995 ([P1 (38)]): starts outside
    }
    switches += (o.sigma != prev) ? 1 : 0;
    prev = o.sigma;
    const Vector<LD, 2> xn{zoh.Phi[0][0] * x[0] + zoh.Phi[0][1] * x[1] + zoh.Gamma[0] * LD(o.u),
                           zoh.Phi[1][1] * x[1] + zoh.Gamma[1] * LD(o.u)};
    x = xn;
  }
  // 1.5 s: [P1 defaults] reports 2 % settling in 0.51-0.54 s for this configuration.
  EXPECT_LT(std::fabs(x[0]), 0.02L * 3.14L);
  EXPECT_GT(switches, 0);
}
TEST(PrSectorContinuous, SampledClosedLoopSettlesDouble) { sampled_closed_loop<double>(); }
TEST(PrSectorContinuous, SampledClosedLoopSettlesFloat) { sampled_closed_loop<float>(); }

template <typename T>
void continuous_bad_inputs() {
  ContinuousCore<T> core(region_gains<T>());
  core.set_sigma(true);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const typename ContinuousCore<T>::State& x :
       {typename ContinuousCore<T>::State{nan, T(0)}, {T(0), -inf}, {inf, inf}}) {
    const auto o = core.step(x);
    EXPECT_EQ(o.status, Status::kNonFiniteInput);
    EXPECT_EQ(o.u, T(0));
    EXPECT_FALSE(o.sigma);
    EXPECT_TRUE(core.sigma());
  }
  const T huge = std::numeric_limits<T>::max() / T(2);
  const auto o = core.step({huge, huge});  // G x = 4 huge overflows
  EXPECT_EQ(o.status, Status::kOverflow);
  EXPECT_EQ(o.u, T(0));
  EXPECT_TRUE(core.sigma());
}
TEST(PrSectorContinuous, BadInputsDouble) { continuous_bad_inputs<double>(); }
TEST(PrSectorContinuous, BadInputsFloat) { continuous_bad_inputs<float>(); }

TEST(PrSectorContinuous, InvalidGains) {
  auto check = [](PrSectorContinuousGains<float, 2> g, Status st) {
    EXPECT_EQ(g.validate(), st);
    ContinuousCore<float> core(g);
    const auto o = core.step({5.0f, 1.0f});
    EXPECT_EQ(o.status, st);
    EXPECT_EQ(o.u, 0.0f);
  };
  const auto g = region_gains<float>();
  EXPECT_EQ(g.validate(), Status::kOk);
  auto b = g;
  b.SB = 0.0f;
  check(b, Status::kSingularGain);
  b.SB = -1.0f;
  check(b, Status::kSingularGain);
  b = g;
  b.alpha = 0.0f;
  check(b, Status::kInvalidGains);
  b = g;
  b.G[0] = std::numeric_limits<float>::infinity();
  check(b, Status::kInvalidGains);
  b = g;
  b.Delta[1][0] = 0.5f;
  check(b, Status::kInvalidGains);
  // Builder: B orthogonal to S -> SB = 0 -> singular.
  const Matrix<double, 2> A{{{0, 1}, {0, 0}}}, D{{{1, 0}, {0, 1}}};
  EXPECT_EQ((PrSectorContinuousGains<double, 2>::from_design(A, {1.0, 0.0}, {0.0, 1.0}, D, 1.0, 0.5).status),
            Status::kSingularGain);
  // from_riccati: S = B^T P with P = I, B = (0, 2) -> S = (0, 2), SB = 4, G = (S A + K S)/SB.
  auto r = PrSectorContinuousGains<double, 2>::from_riccati(A, {0.0, 2.0}, D, D, 3.0, 0.5);
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.gains.SB, 4.0);
  EXPECT_EQ(r.gains.G[0], 0.0);
  EXPECT_EQ(r.gains.G[1], (0.0 + 3.0 * 2.0) / 4.0);  // S A = (0, 0)
}

}  // namespace
}  // namespace imsmc::production::test
