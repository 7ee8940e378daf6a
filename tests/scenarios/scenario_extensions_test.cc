// Scenario extensions: the paper-1 scenarios on the 5th-order dq plant with the PI
// current loops ([P1 defaults]), load noise for paper 2 ([P2 scenario]), and the reference
// laws at Float128 / MpDyn. Expected values come from closed forms (the current loop's
// first-order response, a Gronwall bound on the rotor-flux error), from the papers' claims, from
// the statistics of N(0, s^2), or from another precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/reference/errors.hpp"
#include "scenario_constants.hpp"
#include "support/compare.hpp"

namespace imsmc::oracle {
namespace {

// Paper 1's step and period, and the Table 1 machine: the independent source of the constants
// the bounds below need.
using namespace test::scenario_constants;  // kStep, kTs, kLm, kLr, kTr, kOmegaC

class DqScenario : public ::testing::TestWithParam<const char*> {};

// Paper 1's claims on the dq plant: |x1| < 1 % of the 3.14 rad step within 3 s, and the control is
// inactive (u = 0) on some intervals.
TEST_P(DqScenario, SettlesWithin1PercentIn3sWithIdleIntervals) {
  const ScenarioResult r = run_scenario(builtin_scenario(GetParam()), Impl::kReference, 34);
  EXPECT_EQ(r.summary.at("plant_model"), "dq_pi");
  EXPECT_EQ(r.summary.at("plant_details").at("scalar"), "double");
  const auto t = r.trace.values("t [s]");
  const auto x1 = r.trace.values("x1 [rad]");
  const auto u = r.trace.values("u [A]");
  ASSERT_EQ(t.size(), 300u);  // 3 s at Ts = 0.01 s
  double within_for_good = -1.0;
  for (std::size_t k = x1.size(); k-- > 0;) {
    if (!(std::abs(x1[k]) < 0.01 * kStep)) {
      within_for_good = k + 1 < t.size() ? t[k + 1] : -1.0;
      break;
    }
    if (k == 0) within_for_good = 0.0;
  }
  EXPECT_GE(within_for_good, 0.0) << "|x1| not below 1 % of the step by t = 3 s";
  EXPECT_LT(within_for_good, 3.0);
  EXPECT_GT(std::count(u.begin(), u.end(), 0.0), 0) << "the control is never inactive";
}

// The q current loop. With the cross-coupling and EMF feed-forward and Kp = sigma Ls wc,
// Ki = sigma Ls gamma' wc, the q equations reduce to di/dt = -gamma' i + wc e + gamma' wc xi,
// dxi/dt = e (e = i* - i). Then w = i - wc xi obeys dw/dt = -gamma' w and starts at 0 (i = xi = 0),
// so w = 0 for ever and de/dt = -wc e between reference steps: after the steps Delta_j of the
// held u at t_j, e(t_k) = sum_j Delta_j e^{-wc (t_k - t_j)} (closed form).
// Allowances: RK4 is linear, so it keeps w = 0 and multiplies e by R(-wc h) = e^{-wc h}(1 + O((wc h)^5/120))
// per step (wc h = 0.0314: relative 3e-10 per step, 1000 steps: 3e-7 of a term that is already
// e^{-31.4} = 2.3e-14 of the step); rounding adds about 4 u |i| <= 2.1e-15 A per step, damped by
// e^{-wc h} = 0.969 per step, so at most 2.1e-15/0.031 = 7e-14 A: allowance 1e-13 A.
TEST_P(DqScenario, QCurrentFollowsTheFirstOrderClosedForm) {
  const ScenarioResult r = run_scenario(builtin_scenario(GetParam()), Impl::kReference, 34);
  const auto u = r.trace.values("u [A]");
  const auto iq = r.trace.values("i_qs [A]");
  const auto id = r.trace.values("i_ds [A]");
  const auto id_ref = r.trace.values("i_ds_ref [A]");
  EXPECT_NEAR(id_ref[0], 1.0 / kLm, 1e-15 * 3.0);  // i_ds* = psi_r*/Lm (eq. (2)); 1 rounding of 2.65
  for (std::size_t k = 0; k < u.size(); ++k) {
    double e = 0.0;  // closed-form e(t_k) = i*_{k-1} - i(t_k)
    for (std::size_t j = 0; j < k; ++j) {
      const double delta = u[j] - (j == 0 ? 0.0 : u[j - 1]);
      e += delta * std::exp(-kOmegaC * kTs * static_cast<double>(k - j));
    }
    const double i_ref_prev = k == 0 ? 0.0 : u[k - 1];
    EXPECT_NEAR(iq[k], i_ref_prev - e, 1e-13) << "sample " << k;
    // The d loop starts at its steady state (pre-magnetised) and its reference is constant.
    EXPECT_NEAR(id[k], id_ref[k], 1e-13) << "sample " << k;
  }
}

// Rotor flux held at psi_r* = 1 Wb (paper 1 Fig. 2 g-h). With eps = (psi_dr - psi_r*) + j psi_qr
// and i_ds = i_ds* exactly (previous test), model (1) in the frame of the indirect FOC gives
// d eps/dt = -(1/Tr + j w_slip) eps - j (Lm/Tr) e_q, so d|eps|/dt <= -|eps|/Tr + (Lm/Tr)|e_q| and,
// with |e_q(t)| <= sum_j |Delta_j| e^{-wc (t - t_j)} and eps(0) = 0 (Gronwall):
//   |eps(t_k)| <= Lm/(Tr (wc - 1/Tr)) sum_{j<k} |Delta_j| e^{-(t_k - t_j)/Tr}.
// Allowance 1e-9 Wb: RK4 truncation on the slow flux modes (h/Tr = 2.4e-4: (h/Tr)^5/120 per step)
// and the propagated current error above are < 1e-11 Wb; rounding of |psi| ~ 1 is < 2^-53 per
// step, 3e5 steps: < 3.4e-11 Wb.
TEST_P(DqScenario, FluxErrorWithinTheGronwallBoundOfTheCurrentLoopLag) {
  const ScenarioResult r = run_scenario(builtin_scenario(GetParam()), Impl::kReference, 34);
  const auto u = r.trace.values("u [A]");
  const auto psi_d = r.trace.values("psi_dr [Wb]");
  const auto psi_q = r.trace.values("psi_qr [Wb]");
  const auto psi_n = r.trace.values("psi_norm [Wb]");
  const double gain = kLm / (kTr * (kOmegaC - 1.0 / kTr));  // [Wb/A]
  double max_bound = 0.0, max_dev = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    double bound = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      const double delta = u[j] - (j == 0 ? 0.0 : u[j - 1]);
      bound += std::abs(delta) * std::exp(-kTs * static_cast<double>(k - j) / kTr);
    }
    bound *= gain;
    const double dev = std::hypot(psi_d[k] - 1.0, psi_q[k]);
    EXPECT_LE(dev, bound + 1e-9) << "sample " << k;
    EXPECT_LE(std::abs(psi_n[k] - 1.0), bound + 1e-9) << "sample " << k;  // ||psi| - 1| <= |eps|
    max_bound = std::max(max_bound, bound);
    max_dev = std::max(max_dev, dev);
  }
  // Paper 1: "the rotor fluxes are maintained to their reference values". The derived bound keeps
  // the flux within 1 % of psi_r* for these steps (max |Delta u| < 2.4 A: 2.96e-3 Wb/A x 2.4 A).
  EXPECT_LT(max_bound, 0.01);
  // The summary's every-RK4-node maximum sees at least what the samples see.
  EXPECT_GE(r.summary.at("metrics").at("max_flux_deviation_Wb").get<double>(), max_dev);
  EXPECT_LT(r.summary.at("metrics").at("max_flux_deviation_Wb").get<double>(), 0.01);
}

// The mechanics of the dq plant against the design model (6) driven by the SAME held u_k (closed
// form ZOH of [P1 (41)] with a_f = f/J, b = Kt/J of the machine). With e_q, eps as
// above, T_e - Kt i_qs* = np (Lm/Lr) [(psi_dr - psi_r*) i_qs + psi_r* (i_qs - i_qs*) - psi_qr i_ds],
// so |T_e - Kt i_qs*| <= np (Lm/Lr) [psi_r* |e_q| + |eps| (U + i_ds*)] with U = max |u| (a
// first-order lag of a piecewise-constant reference stays within the references' hull). Friction
// only damps the speed difference, so
//   |dx2(t_k)| <= (1/J) int_0^{t_k} |T_e - Kt u| dt
//              <= np Lm/(Lr J) sum_{j<k} |Delta_j| [psi_r*/wc + G Tr (U + i_ds*)],
// using int |e_q| <= sum |Delta_j|/wc and int |eps| <= G Tr sum |Delta_j| (G the Gronwall gain), and
// |dx1(t_k)| <= t_k max_{i<=k} |dx2(t_i)|-bound (the bound is non-decreasing in k). Allowance 1e-9
// for the RK4 and rounding errors of the mechanical states (see the flux test).
TEST_P(DqScenario, MechanicsMatchTheDesignModelWithinTheTorqueErrorBound) {
  const ScenarioResult r = run_scenario(builtin_scenario(GetParam()), Impl::kReference, 34);
  const auto u = r.trace.values("u [A]");
  const auto x1 = r.trace.values("x1 [rad]");
  const auto x2 = r.trace.values("x2 [rad/s]");
  constexpr double kNp = 2.0, kJ = 0.01, kF = 1e-3, kPsiRef = 1.0;
  const double Kt = kNp * kLm * kPsiRef / kLr, b = Kt / kJ, af = kF / kJ;
  const double e1 = std::exp(-af * kTs);
  const double phi12 = (1.0 - e1) / af, g1 = b * (kTs - phi12) / af, g2 = b * phi12;
  const double U = std::abs(*std::max_element(u.begin(), u.end(), [](double a, double c) { return std::abs(a) < std::abs(c); }));
  const double G = kLm / (kTr * (kOmegaC - 1.0 / kTr));
  const double per_amp = kNp * kLm / (kLr * kJ) * (kPsiRef / kOmegaC + G * kTr * (U + kPsiRef / kLm));
  double m1 = x1[0], m2 = x2[0], tv = 0.0;
  for (std::size_t k = 1; k < u.size(); ++k) {
    const double n1 = m1 + phi12 * m2 + g1 * u[k - 1], n2 = e1 * m2 + g2 * u[k - 1];
    m1 = n1;
    m2 = n2;
    tv += std::abs(u[k - 1] - (k == 1 ? 0.0 : u[k - 2]));
    const double bound2 = per_amp * tv, bound1 = kTs * static_cast<double>(k) * bound2;
    EXPECT_LE(std::abs(x2[k] - m2), bound2 + 1e-9) << "sample " << k;
    EXPECT_LE(std::abs(x1[k] - m1), bound1 + 1e-9) << "sample " << k;
  }
}

// The plant integrator converges at RK4's order 4: the differences of the sampled speed between
// runs with h, h/2 and h/4 (h = 1e-4 s, short horizon of 5 samples, the same controller decisions)
// shrink by 2^4 = 16. At wc h = 0.31 the next error term is up to ~wc h relative, so the ratio lies
// within 16 / 1.5 .. 16 x 1.5; a wrong RK4 weight would give order <= 3 (ratio <= 8). The speed
// differences are >= 1e-12 rad/s here, far above rounding (~1e-15). The Richardson estimate of the
// error at the default dt = 1e-5 s is d(h, h/2) (16/15) (1e-5/h)^4: below 1e-12 rad/s.
TEST_P(DqScenario, PlantIntegratorConvergesAtOrderFour) {
  std::vector<std::vector<double>> x2;
  for (double h : {1e-4, 5e-5, 2.5e-5}) {
    ScenarioConfig c = builtin_scenario(GetParam());
    c.duration = 0.05;
    c.plant_dt = h;
    x2.push_back(run_scenario(c, Impl::kReference, 34).trace.values("x2 [rad/s]"));
  }
  double d01 = 0.0, d12 = 0.0;
  for (std::size_t k = 0; k < x2[0].size(); ++k) {
    d01 = std::max(d01, std::abs(x2[0][k] - x2[1][k]));
    d12 = std::max(d12, std::abs(x2[1][k] - x2[2][k]));
  }
  ASSERT_GT(d12, 1e-13);
  EXPECT_GT(d01 / d12, 16.0 / 1.5);
  EXPECT_LT(d01 / d12, 16.0 * 1.5);
  EXPECT_LT(d01 * 16.0 / 15.0 * std::pow(1e-5 / 1e-4, 4), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, DqScenario,
                         ::testing::Values("paper1-continuous-dq", "paper1-continuous-certified-dq",
                                           "paper1-discrete-dq"));

TEST(DqScenarioConfig, ScenarioFileSelectsThePlantAndRejectsBadFields) {
  const ScenarioConfig c =
      read_scenario(Json::parse(R"({"base": "paper1-discrete", "plant": "dq_pi", "plant_dt": "2e-5"})"));
  EXPECT_EQ(c.plant, "dq_pi");
  EXPECT_EQ(c.plant_dt, 2e-5);
  try {
    (void)read_scenario(Json::parse(R"({"base": "paper1-discrete", "plant": "dq"})"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scenario.plant");
  }
  try {
    (void)read_scenario(Json::parse(R"({"base": "paper2-full-state", "plant": "dq_pi"})"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scenario.plant");
  }
  try {
    (void)read_scenario(Json::parse(R"({"base": "paper1-continuous-dq", "evaluation": "event_located"})"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scenario.evaluation");
  }
  try {
    (void)read_scenario(Json::parse(R"({"base": "paper1-discrete-dq", "motor": {"Rs": "14"}})"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("scenario.motor", 0), 0u) << e.field();
  }
}

// ---------------------------------------------------------------------------------------------
// Paper 2 load noise ([P2 scenario])
// ---------------------------------------------------------------------------------------------

ScenarioConfig noisy_full_state(double duration, unsigned long long seed) {
  ScenarioConfig c = builtin_scenario("paper2-full-state");
  c.duration = duration;
  c.load_noise_std = 0.05;
  c.seed = seed;
  return c;
}

TEST(LoadNoise, SameSeedSameTraceBytesDifferentSeedDifferentTrace) {
  const std::string a = trace_csv(run_scenario(noisy_full_state(0.2, 7), Impl::kReference, 34).trace);
  const std::string b = trace_csv(run_scenario(noisy_full_state(0.2, 7), Impl::kReference, 34).trace);
  const std::string c = trace_csv(run_scenario(noisy_full_state(0.2, 8), Impl::kReference, 34).trace);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Noise off (the default) is the plain square wave, whatever the seed.
  ScenarioConfig off = noisy_full_state(0.2, 7);
  off.load_noise_std = 0.0;
  ScenarioConfig off2 = off;
  off2.seed = 8;
  EXPECT_EQ(trace_csv(run_scenario(off, Impl::kReference, 34).trace),
            trace_csv(run_scenario(off2, Impl::kReference, 34).trace));
}

// The added noise is N(0, 0.05^2): over n = 1000 independent samples the sample mean has standard
// error 0.05/sqrt(n) = 1.6e-3 N m and the sample standard deviation a relative standard error of
// 1/sqrt(2 n) = 2.2 %; 5-sigma bounds: |mean| < 7.9e-3, |std/0.05 - 1| < 0.112. A fraction of
// |z| > 1.96 sigma of 5 % has standard error sqrt(0.05 0.95/n) = 0.69 %: 5-sigma bound [1.6 %, 8.4 %].
// The square wave is the closed form -1.1 for (t mod 2) < 1, +1.1 otherwise.
TEST(LoadNoise, AddedLoadNoiseHasTheStatedDistributionAndSeedIsInTheSummary) {
  const ScenarioResult r = run_scenario(noisy_full_state(1.0, 12345), Impl::kReference, 34);
  EXPECT_EQ(r.summary.at("load").at("seed").get<unsigned long long>(), 12345u);
  EXPECT_EQ(r.summary.at("load").at("noise_std_Nm").get<double>(), 0.05);
  const auto t = r.trace.values("t [s]");
  const auto TL = r.trace.values("TL [N m]");
  ASSERT_EQ(t.size(), 1000u);
  double sum = 0.0, sum2 = 0.0;
  std::size_t tails = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double square = std::fmod(t[k], 2.0) < 1.0 ? -1.1 : 1.1;
    const double noise = TL[k] - square;
    sum += noise;
    sum2 += noise * noise;
    tails += std::abs(noise) > 1.96 * 0.05;
  }
  const double n = static_cast<double>(t.size());
  const double mean = sum / n, sd = std::sqrt((sum2 - n * mean * mean) / (n - 1.0));
  EXPECT_LT(std::abs(mean), 7.9e-3);
  EXPECT_LT(std::abs(sd / 0.05 - 1.0), 0.112);
  EXPECT_GT(static_cast<double>(tails) / n, 0.016);
  EXPECT_LT(static_cast<double>(tails) / n, 0.084);
}

TEST(LoadNoise, ScenarioFileFields) {
  const ScenarioConfig c = read_scenario(
      Json::parse(R"({"base": "paper2-observer", "load_noise_std": "0.05", "seed": "18446744073709551615"})"));
  EXPECT_EQ(c.load_noise_std, 0.05);
  EXPECT_EQ(c.seed, 18446744073709551615ull);
  EXPECT_EQ(read_scenario(Json::parse(R"({"base": "paper2-observer", "seed": 42})")).seed, 42u);
  for (const char* bad : {R"({"base": "paper2-observer", "load_noise_std": "-0.1"})",
                          R"({"base": "paper2-observer", "seed": -1})", R"({"base": "paper2-observer", "seed": "1.5"})",
                          R"({"base": "paper2-observer", "seed": "18446744073709551616"})"}) {
    try {
      (void)read_scenario(Json::parse(bad));
      ADD_FAILURE() << "no error for " << bad;
    } catch (const InputError& e) {
      EXPECT_TRUE(e.field() == "scenario.load_noise_std" || e.field() == "scenario.seed") << e.field();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Reference laws at Float128 and at MpDyn
// ---------------------------------------------------------------------------------------------

TEST(ReferencePrecision, ImplNamesRoundTrip) {
  for (Impl impl : {Impl::kReference, Impl::kDouble, Impl::kFloat, Impl::kReferenceFloat128, Impl::kReferenceMpDyn}) {
    EXPECT_EQ(parse_impl(impl_name(impl)), impl);
  }
  EXPECT_THROW(parse_impl("float128"), InputError);
}

// Float128 against MpDyn (50 digits) on a short horizon. Both evaluate the same reference laws on
// designs computed at their own precision from the same exact spec, from the same double plant
// state: the two u's are within ~2^-110 relative of the exact u(x), so once rounded to double they
// are equal or adjacent (1 ulp apart, only when the exact value lies within 2^-110 of a rounding
// boundary) - unless a sector test |s| <= delta is decided within 2^-110 of equality, which the
// test would report as a large difference. The double plant is deterministic, so the sampled
// states stay bit-equal as long as every earlier u was equal; the comparison runs until the
// first (1-ulp) difference, if any. Every trace column (s, delta, u, ...) is compared, each
// with the 1-ulp tolerance (each is one rounding to double of a value known to ~2^-110).
void expect_precisions_agree(const ScenarioConfig& c, const std::vector<std::string>& state_columns) {
  const ScenarioResult q = run_scenario(c, Impl::kReferenceFloat128, 50);
  const ScenarioResult m = run_scenario(c, Impl::kReferenceMpDyn, 50);
  EXPECT_EQ(q.summary.at("impl"), "reference_float128");
  EXPECT_EQ(m.summary.at("impl"), "reference_mpdyn");
  ASSERT_EQ(q.trace.columns, m.trace.columns);
  ASSERT_EQ(q.trace.rows.size(), m.trace.rows.size());
  std::size_t compared = 0;
  for (std::size_t k = 0; k < q.trace.rows.size(); ++k) {
    bool states_equal = true;
    for (const auto& col : state_columns) {
      states_equal = states_equal && test::bit_equal(q.trace.rows[k][q.trace.column(col)], m.trace.rows[k][m.trace.column(col)]);
    }
    if (!states_equal) break;
    bool all_equal = true;
    for (std::size_t i = 0; i < q.trace.columns.size(); ++i) {
      const double a = q.trace.rows[k][i], b = m.trace.rows[k][i];
      EXPECT_LE(test::ulp_distance(a, b), 1u) << c.name << " sample " << k << " column " << q.trace.columns[i];
      all_equal = all_equal && test::bit_equal(a, b);
    }
    ++compared;
    if (!all_equal) break;
  }
  EXPECT_GE(compared, 1u);
  ::testing::Test::RecordProperty(c.name + "_samples_bit_equal", static_cast<int>(compared));
  // The Float128 run must really be more accurate than the double reference laws: those round
  // every operation of s, delta and u to double (errors of a few ulps, not correctly rounded), so
  // over the compared samples some value of the double run differs from the Float128 one.
  const ScenarioResult d = run_scenario(c, Impl::kReference, 50);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < compared; ++k) {
    for (std::size_t i = 0; i < q.trace.columns.size(); ++i) differing += !test::bit_equal(q.trace.rows[k][i], d.trace.rows[k][i]);
  }
  ::testing::Test::RecordProperty(c.name + "_values_double_differs", static_cast<int>(differing));
  EXPECT_GT(differing, 0u) << c.name << ": the double reference equals the Float128 run bit for bit";
}

TEST(ReferencePrecision, Float128AndMpDynAgreeOnAShortHorizon) {
  for (const char* name : {"paper1-discrete", "paper1-continuous-certified", "paper1-continuous"}) {
    ScenarioConfig c = builtin_scenario(name);
    c.duration = 0.5;
    expect_precisions_agree(c, {"x1 [rad]", "x2 [rad/s]"});
  }
  for (const char* name : {"paper2-full-state", "paper2-observer"}) {
    ScenarioConfig c = builtin_scenario(name);
    c.duration = 0.05;
    expect_precisions_agree(c, {"omega [rad/s]", "psi_alpha [Wb]", "psi_beta [Wb]", "i_alpha [A]", "i_beta [A]"});
  }
}

}  // namespace
}  // namespace imsmc::oracle
