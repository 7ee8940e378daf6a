// Every decision of the production cores, each condition shown to decide it on its own
// (MC/DC, docs/coverage.md): the gains validations and builders field by field, the status
// helpers, the theta_s wrap in both directions, the delta clamp at x = 0 and the accessors the
// other tests do not reach. Expected statuses come from each record's documented validation
// rule (gains.hpp), values from closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "imsmc/production.hpp"
#include "production_test_util.hpp"

namespace imsmc::production::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One mutation of a valid record and the status its validation must give.
template <typename G>
struct Mutation {
  std::string what;
  std::function<void(G&)> apply;
  Status expected;
};

template <typename G>
void expect_validations(const G& valid, const std::vector<Mutation<G>>& mutations) {
  ASSERT_EQ(valid.validate(), Status::kOk);
  for (const auto& m : mutations) {
    G g = valid;
    m.apply(g);
    EXPECT_EQ(g.validate(), m.expected) << m.what;
  }
}

using DiscreteG = PrSectorDiscreteGains<double, 2>;
DiscreteG valid_discrete() {
  return DiscreteG{{1, 0}, {0.5, 0.25}, 2, 0.5, {{{0, 0}, {0, 1}}}, 0.5, true};
}

TEST(DecisionCoverage, DiscreteGainsEachConditionDecides) {
  const Status inv = Status::kInvalidGains;
  expect_validations<DiscreteG>(valid_discrete(), {
      {"S_d not finite", [](DiscreteG& g) { g.S_d[1] = kNaN; }, inv},
      {"F not finite", [](DiscreteG& g) { g.F[0] = kInf; }, inv},
      {"S_d Gamma not finite", [](DiscreteG& g) { g.S_d_Gamma = kNaN; }, inv},
      {"alpha not finite", [](DiscreteG& g) { g.alpha = -kInf; }, inv},
      {"Delta_d row 0 not finite", [](DiscreteG& g) { g.Delta_d[0][0] = kNaN; }, inv},
      {"Delta_d row 1 not finite", [](DiscreteG& g) { g.Delta_d[1][1] = kInf; }, inv},
      {"S_d Gamma zero", [](DiscreteG& g) { g.S_d_Gamma = 0; }, Status::kSingularGain},
      {"K_d/|S_d Gamma| negative", [](DiscreteG& g) { g.kd_over_abs_sg = -0.5; }, inv},
      {"Delta_d not symmetric", [](DiscreteG& g) { g.Delta_d[0][1] = 0.25; }, inv},
      {"Delta_d negative diagonal", [](DiscreteG& g) { g.Delta_d[0][0] = -1; }, inv},
      {"alpha 0 with hysteresis", [](DiscreteG& g) { g.alpha = 0; }, inv},
      {"alpha 1 with hysteresis", [](DiscreteG& g) { g.alpha = 1; }, inv},
      {"alpha 1 without hysteresis (not read)", [](DiscreteG& g) {
         g.alpha = 1;
         g.hysteresis = false;
       }, Status::kOk},
  });
}

using ContinuousG = PrSectorContinuousGains<double, 2>;
TEST(DecisionCoverage, ContinuousGainsEachConditionDecides) {
  const Status inv = Status::kInvalidGains;
  expect_validations<ContinuousG>(ContinuousG{{1, 0}, {2, 1}, 1, {{{0, 0}, {0, 1}}}, 0.5}, {
      {"S not finite", [](ContinuousG& g) { g.S[0] = kNaN; }, inv},
      {"G not finite", [](ContinuousG& g) { g.G[1] = kInf; }, inv},
      {"SB not finite", [](ContinuousG& g) { g.SB = kNaN; }, inv},
      {"Delta not finite", [](ContinuousG& g) { g.Delta[1][0] = kNaN; }, inv},
      {"SB zero", [](ContinuousG& g) { g.SB = 0; }, Status::kSingularGain},
      {"SB negative", [](ContinuousG& g) { g.SB = -1; }, Status::kSingularGain},
      {"Delta not symmetric", [](ContinuousG& g) { g.Delta[1][0] = 0.5; }, inv},
      {"alpha 0", [](ContinuousG& g) { g.alpha = 0; }, inv},
      {"alpha 1", [](ContinuousG& g) { g.alpha = 1; }, inv},
  });
}

TEST(DecisionCoverage, MotorGainsEachConditionDecides) {
  using G = MotorDiscreteGains<double>;
  const auto built = G::from_motor(paper2_motor(), 0.001L);
  ASSERT_EQ(built.status, Status::kOk);
  const Status inv = Status::kInvalidGains;
  expect_validations<G>(built.gains, {
      {"T/sigma not finite", [](G& g) { g.T_over_sigma = kNaN; }, inv},
      {"T zero", [](G& g) { g.T_s = 0; }, inv},
      {"np zero", [](G& g) { g.np = 0; }, inv},
      {"a zero", [](G& g) { g.a = 0; }, inv},
      {"a one", [](G& g) { g.a = 1; }, inv},
  });
}

TEST(DecisionCoverage, BlockControlGainsEachConditionDecides) {
  using G = BlockControlGains<double>;
  const auto built = G::from_motor(paper2_motor(), 0.001L, 0.9L, 0.9L, 330.0L, 1.9L, BlockControlMode::kFullState);
  ASSERT_EQ(built.status, Status::kOk);
  const Status inv = Status::kInvalidGains;
  expect_validations<G>(built.gains, {
      {"plant coefficient not finite", [](G& g) { g.phi_wpsi = kNaN; }, inv},
      {"design parameter not finite", [](G& g) { g.psi2_min = kInf; }, inv},
      {"1/c1 zero", [](G& g) { g.inv_c1 = 0; }, Status::kSingularGain},
      {"1/c2 negative", [](G& g) { g.inv_c2 = -1; }, Status::kSingularGain},
      {"T zero", [](G& g) { g.T_s = 0; }, inv},
      {"a zero", [](G& g) { g.a = 0; }, inv},
      {"a one", [](G& g) { g.a = 1; }, inv},
      {"k1 zero", [](G& g) { g.k1 = 0; }, inv},
      {"k1 one", [](G& g) { g.k1 = 1; }, inv},
      {"k2 zero", [](G& g) { g.k2 = 0; }, inv},
      {"k2 one", [](G& g) { g.k2 = 1; }, inv},
      {"u0 zero", [](G& g) { g.u0 = 0; }, inv},
      {"u0^2 zero", [](G& g) { g.u0_sq = 0; }, inv},
      {"g zero", [](G& g) { g.g = 0; }, inv},
      {"g two", [](G& g) { g.g = 2; }, inv},
      {"psi2_min zero", [](G& g) { g.psi2_min = 0; }, inv},
      {"sigma/T zero", [](G& g) { g.sigma_over_T = 0; }, inv},
  });
}

TEST(DecisionCoverage, ObserverAndFieldOrientationGainsEachConditionDecides) {
  using O = FluxLoadObserverGains<double>;
  const auto built = O::from_motor(paper2_motor(), 0.001L, 0.5L, -0.5L);
  ASSERT_EQ(built.status, Status::kOk);
  expect_validations<O>(built.gains, {
      {"l2 not finite", [](O& g) { g.l2 = kNaN; }, Status::kInvalidGains},
      {"a zero", [](O& g) { g.a = 0; }, Status::kInvalidGains},
      {"a one", [](O& g) { g.a = 1; }, Status::kInvalidGains},
  });
  using F = FieldOrientationGains<double>;
  expect_validations<F>(F{1, 2, 3, 2, 0.001}, {
      {"slip not finite", [](F& g) { g.slip_per_iqs = kInf; }, Status::kInvalidGains},
      {"np zero", [](F& g) { g.np = 0; }, Status::kInvalidGains},
      {"T zero", [](F& g) { g.T_s = 0; }, Status::kInvalidGains},
  });
}

// [P1 (2)-(4)]: ids* = psi/Lm, iqs*/Te* = Lr/(np Lm psi), slip/iqs* = Lm Rr/(Lr psi).
TEST(DecisionCoverage, FieldOrientationBuilderClosedFormAndEachBadParameter) {
  using F = FieldOrientationGains<double>;
  const auto ok = F::from_motor(0.5, 0.25, 2.0, 2.0, 0.5, 0.001);
  ASSERT_EQ(ok.status, Status::kOk);
  EXPECT_EQ(ok.gains.ids_ref, 1.0);
  EXPECT_EQ(ok.gains.iqs_per_torque, 0.5);
  EXPECT_EQ(ok.gains.slip_per_iqs, 8.0);
  const double Lm = 0.5, Lr = 0.25, Rr = 2, np = 2, psi = 0.5, T = 0.001;
  EXPECT_EQ(F::from_motor(kNaN, Lr, Rr, np, psi, T).status, Status::kInvalidGains);
  EXPECT_EQ(F::from_motor(0.0, Lr, Rr, np, psi, T).status, Status::kInvalidGains);
  EXPECT_EQ(F::from_motor(Lm, 0.0, Rr, np, psi, T).status, Status::kInvalidGains);
  EXPECT_EQ(F::from_motor(Lm, Lr, 0.0, np, psi, T).status, Status::kInvalidGains);
  EXPECT_EQ(F::from_motor(Lm, Lr, Rr, 0.0, psi, T).status, Status::kInvalidGains);
  EXPECT_EQ(F::from_motor(Lm, Lr, Rr, np, 0.0, T).status, Status::kInvalidGains);
  EXPECT_EQ(F::from_motor(Lm, Lr, Rr, np, psi, 0.0).status, Status::kInvalidGains);
}

// The paper-2 builders share one parameter check: every parameter > 0, finite, Ls Lr > M^2.
TEST(DecisionCoverage, Paper2BuildersRejectEachBadParameter) {
  std::vector<std::pair<std::string, MotorParameters<LD>>> bad;
  const auto with = [&](const std::string& what, auto change) {
    MotorParameters<LD> m = paper2_motor();
    change(m);
    bad.emplace_back(what, m);
  };
  with("Rs not finite", [](auto& m) { m.Rs = std::numeric_limits<LD>::quiet_NaN(); });
  with("Rs zero", [](auto& m) { m.Rs = 0; });
  with("Ls zero", [](auto& m) { m.Ls = 0; });
  with("M zero", [](auto& m) { m.M = 0; });
  with("Rr zero", [](auto& m) { m.Rr = 0; });
  with("Lr zero", [](auto& m) { m.Lr = 0; });
  with("np zero", [](auto& m) { m.np = 0; });
  with("J zero", [](auto& m) { m.J = 0; });
  with("Ls Lr <= M^2", [](auto& m) { m.M = 0.5L; });
  for (const auto& [what, m] : bad) {
    EXPECT_EQ(MotorDiscreteGains<double>::from_motor(m, 0.001L).status, Status::kInvalidGains) << what;
    EXPECT_EQ(FluxLoadObserverGains<double>::from_motor(m, 0.001L, 0.5L, -0.5L).status, Status::kInvalidGains) << what;
    EXPECT_EQ((BlockControlGains<double>::from_motor(m, 0.001L, 0.9L, 0.9L, 330.0L, 1.9L, BlockControlMode::kObserver)
                   .status),
              Status::kInvalidGains)
        << what;
  }
  EXPECT_EQ(MotorDiscreteGains<double>::from_motor(paper2_motor(), 0.0L).status, Status::kInvalidGains);
}

// alpha T >= 1/2 takes the direct form (h + expm1(-h))/alpha of T - (1 - a)/alpha; at h = 2.4
// there is no cancellation, so the textbook (mu/alpha)(T - (1 - e^{-alpha T})/alpha) is exact
// to a few long-double ulps (two roundings to double: within 1 ulp of each other).
TEST(DecisionCoverage, LongStepTakesTheDirectThetaFactor) {
  const MotorParameters<LD> m = paper2_motor();
  const LD T = 0.1L;
  const auto built = MotorDiscreteGains<double>::from_motor(m, T);
  ASSERT_EQ(built.status, Status::kOk);
  const LD alpha = m.Rr / m.Lr, mu = 1.5L * m.np * m.M / (m.J * m.Lr);
  ASSERT_GE(alpha * T, 0.5L);
  const LD expected = mu / alpha * (T - (1.0L - std::exp(-alpha * T)) / alpha);
  EXPECT_NEAR(built.gains.c_theta, static_cast<double>(expected), 3e-16 * std::fabs(static_cast<double>(expected)));
}

TEST(DecisionCoverage, StatusHelpers) {
  const Status all[] = {Status::kOk, Status::kSaturated, Status::kNonFiniteInput, Status::kFluxTooSmall,
                        Status::kSingularGain, Status::kInvalidGains, Status::kOverflow};
  const bool fault[] = {false, false, true, true, true, true, true};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(is_fault(all[i]), fault[i]) << to_string(all[i]);
  volatile std::uint8_t out_of_range = 7;  // not a named value: the fallback name
  EXPECT_STREQ(to_string(static_cast<Status>(out_of_range)), "unknown");
}

// theta_s += T w_s, wrapped to [-pi, pi): w_s = np w_m with the torque paths zero.
TEST(DecisionCoverage, FieldOrientationWrapsBothWays) {
  const double pi = std::acos(-1.0);
  FieldOrientation<double> fo(FieldOrientationGains<double>{1, 0, 0, 1, 1});
  ASSERT_EQ(fo.gains_status(), Status::kOk);
  EXPECT_EQ(fo.step(0, -4).theta_s, 0.0);
  EXPECT_NEAR(fo.theta(), 2 * pi - 4, 1e-15);  // below -pi: + 2 pi
  fo.set_theta(3);
  EXPECT_EQ(fo.step(0, 1).theta_s, 3.0);
  EXPECT_NEAR(fo.theta(), 4 - 2 * pi, 1e-15);  // at or above pi: - 2 pi
  fo.reset();
  EXPECT_EQ(fo.theta(), 0.0);
  // inverse_park at an angle equals the one through its Rotation: R(pi/2) (1, 0) = (0, 1).
  const auto ab = inverse_park<double>({1, 0}, pi / 2);
  EXPECT_NEAR(ab[0], 0.0, 1e-16);
  EXPECT_EQ(ab[1], 1.0);
}

// At x = 0 the quadratic form is exactly 0: the clamp's "not positive" side; s = delta = u = 0.
TEST(DecisionCoverage, SectorLawsAtTheOrigin) {
  PrSectorDiscrete<double, 2> d(valid_discrete());
  const auto od = d.step({0, 0});
  EXPECT_EQ(od.status, Status::kOk);
  EXPECT_EQ(od.delta, 0.0);
  EXPECT_TRUE(od.in_sector);
  EXPECT_EQ(od.u, 0.0);
  EXPECT_EQ(d.gains().S_d_Gamma, 2.0);
  PrSectorContinuous<double, 2> c(ContinuousG{{1, 0}, {2, 1}, 1, {{{0, 0}, {0, 1}}}, 0.5});
  EXPECT_EQ(c.gains_status(), Status::kOk);
  const auto oc = c.step({0, 0});
  EXPECT_EQ(oc.delta, 0.0);
  EXPECT_EQ(oc.region, SectorRegion::kInner);
  EXPECT_EQ(oc.u, 0.0);
  EXPECT_EQ(c.gains().SB, 1.0);
}

// Both sides of each decision of BlockControl::step in one instantiation each: invalid gains in
// float (the double case is in block_control_test.cc), and |u_eq| beyond sqrt(DBL_MAX) in double
// (n2 = +Inf: the hypot fallback, still ||u|| = u0 to a few roundings; float: the same file).
TEST(DecisionCoverage, BlockControlGainsFaultFloatAndHypotDouble) {
  auto gf = BlockControlGains<float>::from_motor(paper2_motor(), 0.001L, 0.9L, 0.9L, 330.0L, 1.9L,
                                                 BlockControlMode::kFullState).gains;
  gf.u0 = 0;
  BlockControl<float> bad(gf);
  const auto of = bad.step({1, 1, 1, 0.5f, 0.5f, 0, {1, 1, 1}, {0.2f, 0.2f, 0.2f}});
  EXPECT_EQ(of.status, Status::kInvalidGains);
  EXPECT_EQ(of.u[0], 0.0f);
  BlockControl<double> core(BlockControlGains<double>::from_motor(paper2_motor(), 0.001L, 0.9L, 0.9L, 330.0L, 1.9L,
                                                                  BlockControlMode::kFullState).gains);
  const auto o = core.step({0, 0, 0, 1e-4, 0, 0, {0, 0, 0}, {0, 0, 1e150}});
  ASSERT_EQ(o.status, Status::kSaturated);
  EXPECT_TRUE(std::isinf(o.u_eq[0] * o.u_eq[0] + o.u_eq[1] * o.u_eq[1]));
  const double n = std::hypot(o.u[0], o.u[1]);
  EXPECT_NEAR(n, 330.0, 330.0 * 4 * 1.2e-16);
}

// The accessors of the paper-2 cores: reset returns to the construction values.
TEST(DecisionCoverage, Paper2CoreAccessors) {
  const auto bg = BlockControlGains<double>::from_motor(paper2_motor(), 0.001L, 0.9L, 0.9L, 330.0L, 1.9L,
                                                        BlockControlMode::kFullState);
  BlockControl<double> bc(bg.gains, 0.25);
  EXPECT_EQ(bc.gains_status(), Status::kOk);
  bc.set_im_hat(3);
  bc.reset();
  EXPECT_EQ(bc.im_hat(), 0.25);
  const auto og = FluxLoadObserverGains<double>::from_motor(paper2_motor(), 0.001L, 0.5L, -0.5L);
  FluxLoadObserver<double> ob(og.gains);
  ob.set_estimate({1, 2, 3, 4});
  EXPECT_EQ(ob.estimate().psi_hat_beta, 4.0);
  ob.reset();
  EXPECT_EQ(ob.estimate().psi_hat_beta, 0.001);
  const auto mg = MotorDiscreteGains<double>::from_motor(paper2_motor(), 0.001L);
  MotorDiscrete<double> md(mg.gains);
  EXPECT_EQ(md.gains_status(), Status::kOk);
  EXPECT_EQ(md.gains().np, 2.0);
  md.set_state({1, 2, 3, 4, 5, 6});
  md.reset();
  EXPECT_EQ(md.state().theta, 0.0);
}

}  // namespace
}  // namespace imsmc::production::test
