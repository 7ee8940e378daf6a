// Tests of the production discrete PR-sector core ([P1 (47)]): reference vectors,
// the closed-form one-step property |s_{k+1}| = K_d delta_k, closed-loop Lyapunov decrease,
// hysteresis transitions and every bad-input path.
#include "imsmc/production/pr_sector_discrete.hpp"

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
using DiscreteCore = PrSectorDiscrete<T, 2>;

template <typename T>
typename DiscreteCore<T>::Gains discrete_paper_gains(bool hysteresis = false) {
  const DiscreteDesign d = paper1_discrete_design();
  auto r = DiscreteCore<T>::Gains::from_design(d.Phi, d.Gamma, d.S, d.Delta, d.Kd, 0.28L, hysteresis);
  EXPECT_EQ(r.status, Status::kOk);
  return r.gains;
}

/// Error bounds of the core's budget (pr_sector_discrete.hpp), evaluated in long double for
/// the exact coefficients, with `extra` additional roundings per operand (1 for the gains
/// rounded to T, 1 more when x itself was rounded to T from a decimal).
template <typename T>
struct DiscreteBounds {
  LD s, delta, u;
};
template <typename T>
DiscreteBounds<T> budget(const DiscreteDesign& d, const Vector<LD, 2>& x, int extra) {
  const LD uT = unit_roundoff<T>();
  const int n = 2;
  LD sum_s = 0, sum_f = 0;
  for (int i = 0; i < n; ++i) {
    sum_s += std::fabs(d.S[i] * x[i]);
    LD f = 0;
    for (int k = 0; k < n; ++k) f += d.S[k] * d.Phi[k][i];
    sum_f += std::fabs(f / d.SGamma * x[i]);
  }
  LD quad_abs = 0, quad = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      quad_abs += std::fabs(x[i] * d.Delta[i][k] * x[k]);
      quad += x[i] * d.Delta[i][k] * x[k];
    }
  const LD delta = std::sqrt(quad);
  const LD kappa = d.Kd / std::fabs(d.SGamma);
  DiscreteBounds<T> b{};
  b.s = gamma_n<T>(n + extra) * sum_s;
  b.delta = gamma_n<T>(n + 1 + extra) * quad_abs / (2 * delta) + (1 + extra) * uT * delta;
  b.u = gamma_n<T>(n + 1 + extra) * (sum_f + kappa * delta) + kappa * (b.delta + 2 * uT * delta);
  return b;
}

template <typename T>
void discrete_reference_vectors() {
  const DiscreteDesign d = paper1_discrete_design();
  DiscreteCore<T> core(discrete_paper_gains<T>());
  for_each_reference_vector("pr_sector_discrete.step", 5, [&](const nlohmann::json& v) {
    const Vector<LD, 2> x_exact{ld(v["request"]["x"][0]), ld(v["request"]["x"][1])};
    const typename DiscreteCore<T>::State x{static_cast<T>(x_exact[0]), static_cast<T>(x_exact[1])};
    const auto out = core.step(x);
    const auto& e = v["expected"];
    // Tolerance: the budget with two extra roundings (gains -> T, decimal x -> T).
    const DiscreteBounds<T> b = budget<T>(d, x_exact, 2);
    EXPECT_EQ(out.status, Status::kOk);
    EXPECT_EQ(out.in_sector, e["in_sector"].get<bool>());
    EXPECT_LE(std::fabs(out.u - ld(e["u"])), b.u) << "u=" << out.u;
    EXPECT_LE(std::fabs(out.s - ld(e["s"])), b.s) << "s=" << out.s;
    EXPECT_LE(std::fabs(out.delta - ld(e["delta"])), b.delta) << "delta=" << out.delta;
  });
}

TEST(PrSectorDiscrete, ReferenceVectorsDouble) { discrete_reference_vectors<double>(); }
TEST(PrSectorDiscrete, ReferenceVectorsFloat) { discrete_reference_vectors<float>(); }

TEST(PrSectorDiscrete, BuilderFromRiccatiReproducesSd) {
  // S_d = Gamma^T P_d Phi / sqrt(1 + Gamma^T P_d Gamma) from the 45-digit P_d must agree with
  // the 45-digit S_d: both are rounded once to double from long double values whose own
  // error is ~ cond * 2^-64 (cond ~ |P||Gamma||Phi|/|S| ~ 1e3), far below 1 ulp -> <= 1 ulp.
  const DiscreteDesign d = paper1_discrete_design();
  auto r = PrSectorDiscreteGains<double, 2>::from_riccati(d.Phi, d.Gamma, d.P, d.Delta, d.Kd);
  ASSERT_EQ(r.status, Status::kOk);
  for (int i = 0; i < 2; ++i) {
    const double expected = static_cast<double>(d.S[i]);
    EXPECT_LE(std::fabs(r.gains.S_d[i] - expected), std::nextafter(std::fabs(expected), 1e300) - std::fabs(expected));
  }
  // S_d Gamma from [P1 (47)]: 18.5123654459997525766 (rounded once from long double).
  EXPECT_NEAR(r.gains.S_d_Gamma, 18.5123654459997525766, 4e-15);
}

/// Closed form ([P1 (47)]): after an active step on the linear plant
/// x+ = Phi x + Gamma u, s_{k+1} = -K_d sign(S_d Gamma) sign(s_k) delta_k.
template <typename T>
void one_step_property() {
  const DiscreteDesign d = paper1_discrete_design();
  DiscreteCore<T> core(discrete_paper_gains<T>());
  const auto x0 = *imsmc::test::gen_real(-20.0, 20.0);
  const auto x1 = *imsmc::test::gen_real(-200.0, 200.0);
  const typename DiscreteCore<T>::State x{static_cast<T>(x0), static_cast<T>(x1)};
  const auto out = core.step(x);
  RC_ASSERT(out.status == Status::kOk);
  RC_CLASSIFY(out.active, "active");
  if (!out.active) {
    RC_ASSERT(out.u == T(0));
    return;
  }
  const Vector<LD, 2> xl{x[0], x[1]};
  const LD u = out.u;
  LD s_next = 0;
  for (int i = 0; i < 2; ++i) {
    LD xi_next = d.Gamma[i] * u;
    for (int k = 0; k < 2; ++k) xi_next += d.Phi[i][k] * xl[k];
    s_next += d.S[i] * xi_next;
  }
  const DiscreteBounds<T> b = budget<T>(d, xl, 1);
  const LD delta = std::sqrt(xl[0] * xl[0] * 91 + xl[1] * xl[1] * 91);
  const LD expected = -d.Kd * (out.s > 0 ? 1 : -1) * delta;
  // Tolerance: s_{k+1} = S_d Gamma (u - u_exact) + expected, so |S_d Gamma| times the u bound;
  // the long-double plant adds ~1e-16 relative (2^-64 times cond ~ 1e3), covered by 1e-15 |s|.
  const LD tol = std::fabs(d.SGamma) * b.u + 1e-15L * (std::fabs(out.s) + delta);
  RC_ASSERT(std::fabs(s_next - expected) <= tol);
}

RC_GTEST_PROP(PrSectorDiscreteProp, ActiveStepLandsAtKdDeltaDouble, ()) { one_step_property<double>(); }
RC_GTEST_PROP(PrSectorDiscreteProp, ActiveStepLandsAtKdDeltaFloat, ()) { one_step_property<float>(); }

/// Paper-1 discrete pi-step ([P1 (47)]): x0 = (-pi, 0); the Lyapunov function L = x^T P_d x
/// decreases at every step (inactive steps: Delta L = s^2 - delta^2 - x^T R_d x < 0; active
/// steps: checked numerically in [P1 (47)]), and the state converges. Plant in long double.
template <typename T>
void closed_loop_converges() {
  const DiscreteDesign d = paper1_discrete_design();
  DiscreteCore<T> core(discrete_paper_gains<T>());
  Vector<LD, 2> x{-3.14159265358979323846L, 0.0L};
  auto lyap = [&](const Vector<LD, 2>& z) {
    return z[0] * (d.P[0][0] * z[0] + 2 * d.P[0][1] * z[1]) + d.P[1][1] * z[1] * z[1];
  };
  LD L = lyap(x);
  int active_steps = 0;
  for (int k = 0; k < 300; ++k) {
    const auto out = core.step({static_cast<T>(x[0]), static_cast<T>(x[1])});
    ASSERT_EQ(out.status, Status::kOk);
    active_steps += out.active ? 1 : 0;
    Vector<LD, 2> xn{};
    for (int i = 0; i < 2; ++i) xn[i] = d.Phi[i][0] * x[0] + d.Phi[i][1] * x[1] + d.Gamma[i] * out.u;
    const LD Ln = lyap(xn);
    // Strict decrease up to the rounding of x to T (relative 2 u_T on L) once L is tiny.
    EXPECT_LT(Ln, L * (1 + 4 * unit_roundoff<T>()) + 1e-30L) << "k=" << k;
    x = xn;
    L = Ln;
  }
  // 300 samples = 3 s; [P1 (47)] reports 2 % settling at ~1.74 s.
  EXPECT_LT(std::fabs(x[0]), 0.02L * 3.14159L);
  EXPECT_GT(active_steps, 0);
}

TEST(PrSectorDiscrete, ClosedLoopLyapunovDecreasesDouble) { closed_loop_converges<double>(); }
TEST(PrSectorDiscrete, ClosedLoopLyapunovDecreasesFloat) { closed_loop_converges<float>(); }

/// Gains with s = x0 and delta = |x1| (S = [1, 0], Delta = diag(0, 1)), so the tests can put
/// the state in any region: inner |x0| <= alpha |x1|, outer alpha|x1| < |x0| <= |x1|, outside.
template <typename T>
PrSectorDiscreteGains<T, 2> region_gains(bool hysteresis) {
  PrSectorDiscreteGains<T, 2> g{};
  g.S_d = {T(1), T(0)};
  g.F = {T(2), T(0)};
  g.S_d_Gamma = T(1);
  g.kd_over_abs_sg = T(0.5);
  g.Delta_d = {{{T(0), T(0)}, {T(0), T(1)}}};
  g.alpha = T(0.25);
  g.hysteresis = hysteresis;
  return g;
}

TEST(PrSectorDiscrete, HysteresisFollowsItem3Rule) {
  DiscreteCore<double> core(region_gains<double>(true));
  const DiscreteCore<double>::State outer{0.5, 1.0}, inner{0.2, 1.0}, outside{2.0, 1.0};
  EXPECT_FALSE(core.step(outer).active);  // lazy start: sigma(0-) = 0
  auto o = core.step(outside);
  EXPECT_TRUE(o.active);
  // u = -(F x + kappa sign(s) delta) = -(2*2 + 0.5*1) = -4.5 (exact in binary).
  EXPECT_EQ(o.u, -4.5);
  o = core.step(outer);
  EXPECT_TRUE(o.active);  // kept in the outer band
  EXPECT_EQ(o.u, -(2 * 0.5 + 0.5));
  EXPECT_TRUE(o.in_sector);
  EXPECT_FALSE(core.step(inner).active);  // inner sector switches off
  EXPECT_FALSE(core.step(outer).active);  // and stays off in the band
  EXPECT_TRUE(core.step(outside).active);
  core.reset();
  EXPECT_FALSE(core.active());
  EXPECT_FALSE(core.step(outer).active);
  core.set_active(true);
  EXPECT_TRUE(core.step(outer).active);
}

/// Stateful check of the optional inner-sector hysteresis against an independent model
/// ([P1 (38)] rule; regions decided exactly as explained in the continuous test: s = x0,
/// delta = |x1|, alpha delta = |x1|/4 are exact), over random sequences with resets.
RC_GTEST_PROP(PrSectorDiscreteProp, HysteresisMatchesItem3Model, ()) {
  DiscreteCore<double> core(region_gains<double>(true));
  const auto n = *rc::gen::inRange(1, 60);
  bool model = false;
  for (int k = 0; k < n; ++k) {
    const double x1 = *rc::gen::element(1.0, -2.0, 0.5);
    const double ratio = *rc::gen::element(0.0, 0.2, 0.25, 0.5, 1.0, 1.5);
    const double x0 = (*rc::gen::arbitrary<bool>() ? 1.0 : -1.0) * ratio * std::fabs(x1);
    if (*rc::gen::inRange(0, 20) == 0) {
      core.reset();
      model = false;
    }
    const auto o = core.step({x0, x1});
    const double as = std::fabs(x0), d = std::fabs(x1);
    if (as > d) model = true;
    if (as <= 0.25 * d) model = false;
    RC_ASSERT(o.in_sector == (as <= d));
    RC_ASSERT(o.active == model);
    // u = -(F x + kappa sign(s) delta) with F = [2, 0], kappa = 1/2 (exact in binary).
    RC_ASSERT(o.u == (model ? -(2 * x0 + (x0 > 0 ? 0.5 : -0.5) * d) : 0.0));
  }
}

TEST(PrSectorDiscrete, WithoutHysteresisSectorDecidesAlone) {
  DiscreteCore<float> core(region_gains<float>(false));
  EXPECT_TRUE(core.step({2.0f, 1.0f}).active);
  EXPECT_FALSE(core.step({0.5f, 1.0f}).active);  // outer band: inside S, law off
  EXPECT_EQ(core.step({0.5f, 1.0f}).u, 0.0f);
  // Negative s: u = -(F x - kappa delta) = -(2*(-2) - 0.5) = 4.5.
  EXPECT_EQ(core.step({-2.0f, 1.0f}).u, 4.5f);
  // Boundary |s| = delta counts as inside (u = 0 if |s_k| <= delta_k).
  EXPECT_FALSE(core.step({1.0f, 1.0f}).active);
}

template <typename T>
void discrete_bad_inputs() {
  DiscreteCore<T> core(region_gains<T>(true));
  core.set_active(true);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  for (const typename DiscreteCore<T>::State& x :
       {typename DiscreteCore<T>::State{nan, T(1)}, {T(1), inf}, {-inf, T(0)}, {nan, nan}}) {
    const auto o = core.step(x);
    EXPECT_EQ(o.status, Status::kNonFiniteInput);
    EXPECT_EQ(o.u, T(0));
    EXPECT_EQ(o.s, T(0));
    EXPECT_EQ(o.delta, T(0));
    EXPECT_FALSE(o.active);
    EXPECT_TRUE(core.active()) << "state must be unchanged by a faulty sample";
  }
  // Finite but huge: delta^2 overflows -> kOverflow, safe output, state unchanged.
  const T huge = std::numeric_limits<T>::max() / T(4);
  const auto o = core.step({T(1), huge});
  EXPECT_EQ(o.status, Status::kOverflow);
  EXPECT_EQ(o.u, T(0));
  EXPECT_TRUE(core.active());
}
TEST(PrSectorDiscrete, BadInputsDouble) { discrete_bad_inputs<double>(); }
TEST(PrSectorDiscrete, BadInputsFloat) { discrete_bad_inputs<float>(); }

TEST(PrSectorDiscrete, InvalidGainsGiveSafeOutput) {
  auto expect_status = [](PrSectorDiscreteGains<double, 2> g, Status st) {
    EXPECT_EQ(g.validate(), st);
    DiscreteCore<double> core(g);
    EXPECT_EQ(core.gains_status(), st);
    const auto o = core.step({5.0, 1.0});
    EXPECT_EQ(o.status, st);
    EXPECT_EQ(o.u, 0.0);
  };
  auto g = region_gains<double>(true);
  EXPECT_EQ(g.validate(), Status::kOk);
  auto bad = g;
  bad.F[1] = std::numeric_limits<double>::quiet_NaN();
  expect_status(bad, Status::kInvalidGains);
  bad = g;
  bad.S_d_Gamma = 0.0;
  expect_status(bad, Status::kSingularGain);
  bad = g;
  bad.kd_over_abs_sg = -0.1;
  expect_status(bad, Status::kInvalidGains);
  bad = g;
  bad.Delta_d[0][1] = 1e-3;  // not symmetric
  expect_status(bad, Status::kInvalidGains);
  bad = g;
  bad.Delta_d[0][0] = -1.0;
  expect_status(bad, Status::kInvalidGains);
  bad = g;
  bad.alpha = 1.0;  // hysteresis needs 0 < alpha < 1
  expect_status(bad, Status::kInvalidGains);
  bad.hysteresis = false;  // alpha unused without hysteresis
  EXPECT_EQ(bad.validate(), Status::kOk);
}

TEST(PrSectorDiscrete, BuilderDetectsSingularSdGamma) {
  // Gamma orthogonal to S_d: S_d Gamma = 0 exactly, and near-orthogonal at rounding level.
  const Matrix<double, 2> Phi{{{1.0, 0.0}, {0.0, 1.0}}}, Delta{{{1.0, 0.0}, {0.0, 1.0}}};
  auto r = PrSectorDiscreteGains<double, 2>::from_design(Phi, {1.0, -1.0}, {1.0, 1.0}, Delta, 0.1);
  EXPECT_EQ(r.status, Status::kSingularGain);
  auto r2 = PrSectorDiscreteGains<float, 2>::from_design(Phi, {1.0, -1.0 + 1e-9}, {1.0, 1.0}, Delta, 0.1);
  EXPECT_EQ(r2.status, Status::kSingularGain);  // 1e-9 << 64 eps_float * 2 * 1
  auto r3 = PrSectorDiscreteGains<double, 2>::from_design(Phi, {1.0, -1.0 + 1e-9}, {1.0, 1.0}, Delta, 0.1);
  EXPECT_EQ(r3.status, Status::kOk);  // 1e-9 >> 64 eps_double * 2
}

TEST(PrSectorDiscrete, HigherDimensionMatchesDirectFormula) {
  // N = 3 with hand-computable integers: S = [1, 2, -1], F = [1, 0, 1], kappa = 1/4,
  // Delta = diag(1, 4, 0) + off-diagonal 1 at (0,1): delta^2 = x0^2 + 2 x0 x1 + 4 x1^2.
  PrSectorDiscreteGains<double, 3> g{};
  g.S_d = {1, 2, -1};
  g.F = {1, 0, 1};
  g.S_d_Gamma = -4;
  g.kd_over_abs_sg = 0.25;
  g.Delta_d = {{{1, 1, 0}, {1, 4, 0}, {0, 0, 0}}};
  PrSectorDiscrete<double, 3> core(g);
  // x = (3, 1, 0): s = 5, delta^2 = 9 + 6 + 4 = 19, outside; u = -(3 + 0.25 sqrt(19)).
  const auto o = core.step({3, 1, 0});
  EXPECT_EQ(o.s, 5.0);
  EXPECT_EQ(o.delta, std::sqrt(19.0));
  EXPECT_EQ(o.u, -(3.0 + 0.25 * std::sqrt(19.0)));  // same three roundings
  // x = (1, 1, 2): s = 1, delta^2 = 7 -> inside, u = 0.
  EXPECT_EQ(core.step({1, 1, 2}).u, 0.0);
}

}  // namespace
}  // namespace imsmc::production::test
