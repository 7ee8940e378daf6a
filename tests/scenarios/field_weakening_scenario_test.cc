// The field-weakening scenario paper1-field-weakening-dq (paper 1 sec. 3, [P1 field weakening]):
// the continuous PR-sector law on the dq plant with the PI current loops, the speed reference
// ramped to twice the rated speed, the rotor-flux reference weakened above rated speed. Expected
// values come from the closed form of the field-weakening law written out here, paper 1's (3),
// a Gronwall bound on the rotor-flux error derived from the machine (Tr, Lm) and the current
// loop (wc), and the design's sector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/reference/errors.hpp"
#include "scenario_constants.hpp"

namespace imsmc::oracle {
namespace {

constexpr const char* kName = "paper1-field-weakening-dq";
// Paper 2 Table 1 (the machine of [P1 defaults]) and paper 1's period: the independent source.
using test::scenario_constants::kLm;
using test::scenario_constants::kOmegaC;
using test::scenario_constants::kTr;
using test::scenario_constants::kTs;
constexpr double kPsiRated = 1.0, kOmegaRated = 150.0, kOmegaSet = 300.0, kRamp = 1.5;  // the scenario
constexpr double kU = 0x1p-53;                                 // unit roundoff of double

struct FwRun {
  ScenarioResult r;
  std::vector<double> t, omega, psi_ref, psi_d, psi_q, psi_n, u, u_ff, iqs_ref, ids_ref, x1, x2;
};

FwRun run_fw(Impl impl) {
  FwRun x;
  x.r = run_scenario(builtin_scenario(kName), impl, 34);
  const ScenarioTrace& tr = x.r.trace;
  x.t = tr.values("t [s]"), x.omega = tr.values("omega_m [rad/s]"), x.psi_ref = tr.values("psi_ref [Wb]");
  x.psi_d = tr.values("psi_dr [Wb]"), x.psi_q = tr.values("psi_qr [Wb]"), x.psi_n = tr.values("psi_norm [Wb]");
  x.u = tr.values("u [A]"), x.u_ff = tr.values("u_ff [A]"), x.iqs_ref = tr.values("i_qs_ref [A]");
  x.ids_ref = tr.values("i_ds_ref [A]"), x.x1 = tr.values("x1 [rad]"), x.x2 = tr.values("x2 [rad/s]");
  return x;
}

const std::vector<Impl>& impls() {
  static const std::vector<Impl> all{Impl::kReference, Impl::kDouble, Impl::kFloat, Impl::kReferenceFloat128,
                                     Impl::kReferenceMpDyn};
  return all;
}

// The flux reference is the field-weakening law [P1 field weakening] of the measured speed at
// each sample (closed form here: psi_rated for |omega| <= omega_rated, psi_rated omega_rated/|omega|
// above; one division, so within 1 u relative), the run really goes above rated speed (the
// reference reaches psi_rated omega_rated/omega_set = 0.5 Wb), and the current references are
// paper 1's (2)-(3) at that flux: i_ds* = psi_r*/Lm, i_qs* = (u + u_ff) psi_rated/psi_r* (the
// torque Kt(psi_rated)(u + u_ff) the design model (6) assumes).
TEST(FieldWeakeningScenario, FluxReferenceIsTheWeakeningLawOfTheMeasuredSpeed) {
  const FwRun x = run_fw(Impl::kReference);
  ASSERT_EQ(x.t.size(), 300u);  // 3 s at Ts = 0.01 s
  std::size_t above = 0;
  for (std::size_t k = 0; k < x.t.size(); ++k) {
    const double w = std::abs(x.omega[k]);
    const double expected = w <= kOmegaRated ? kPsiRated : kPsiRated * kOmegaRated / w;
    EXPECT_NEAR(x.psi_ref[k], expected, 2.0 * kU * expected) << "sample " << k;
    above += w > kOmegaRated;
    EXPECT_NEAR(x.ids_ref[k], x.psi_ref[k] / kLm, 4.0 * kU * x.ids_ref[k]) << "sample " << k;
    const double iq = (x.u[k] + x.u_ff[k]) * (kPsiRated / x.psi_ref[k]);
    EXPECT_NEAR(x.iqs_ref[k], iq, 4.0 * kU * std::abs(iq)) << "sample " << k;
  }
  EXPECT_GT(above, x.t.size() / 3) << "the run should spend the second half above rated speed";
  const double min_ref = *std::min_element(x.psi_ref.begin(), x.psi_ref.end());
  EXPECT_NEAR(min_ref, kPsiRated * kOmegaRated / kOmegaSet, 0.01 * kPsiRated * kOmegaRated / kOmegaSet);
}

// The rotor flux follows the weakened reference. In the frame of the indirect FOC (frame speed
// np omega_m + (Lm/Tr) i_qs*/psi_r*) model (1) gives for eps = (psi_dr - psi_r*) + j psi_qr,
// between the samples (psi_r* held),
//   d eps/dt = -(1/Tr + j w_slip) eps - (Lm/Tr) e_d - j (Lm/Tr) e_q,
// and eps jumps by -Delta r_j when the held reference r steps at t_j. The cancelled PI loops make
// e_d, e_q first-order: |e(t)| <= sum_j |Delta i*_j| e^{-wc (t - t_j)}, Delta i*_d = Delta r/Lm.
// Gronwall with eps(0) = 0 (pre-magnetised start at psi_rated, omega = 0):
//   |eps(t_k)| <= sum_{j<k} [|Delta r_j| + G (|Delta r_j|/Lm + |Delta i*_q,j|)] e^{-(t_k - t_j)/Tr},
//   G = Lm/(Tr (wc - 1/Tr)),
// and ||psi| - r| <= |eps|. A priori (the design): |Delta r_j| <= (psi_rated/omega_rated)
// |Delta omega_j| (the law's Lipschitz constant), so in the steady ramp the error is at most
// about (psi_rated/omega_rated) a Ts / (1 - e^{-Ts/Tr}) = Tr (psi_rated/omega_rated) a for the
// acceleration a = omega_set/t_ramp. Allowance 1e-9 Wb as for the constant-flux dq scenarios
// (RK4 truncation < 1e-11 Wb, rounding of 3e5 steps < 3.4e-11 Wb).
TEST(FieldWeakeningScenario, FluxFollowsTheWeakenedReferenceWithinTheGronwallBound) {
  const double G = kLm / (kTr * (kOmegaC - 1.0 / kTr));  // [Wb/A]
  const double lipschitz = kPsiRated / kOmegaRated;       // [Wb s/rad]
  for (Impl impl : impls()) {
    SCOPED_TRACE(impl_name(impl));
    const FwRun x = run_fw(impl);
    double max_bound = 0.0, max_ratio = 0.0, late_bound = 0.0, max_q_part = 0.0;
    for (std::size_t k = 1; k < x.t.size(); ++k) {
      const double dr = x.psi_ref[k] - x.psi_ref[k - 1];
      EXPECT_LE(std::abs(dr), lipschitz * std::abs(x.omega[k] - x.omega[k - 1]) * (1.0 + 4.0 * kU)) << k;
    }
    for (std::size_t k = 1; k < x.t.size(); ++k) {
      double bound = 0.0, q_part = 0.0;
      for (std::size_t j = 0; j < k; ++j) {
        const double dr = j == 0 ? x.psi_ref[0] - kPsiRated : x.psi_ref[j] - x.psi_ref[j - 1];
        const double dq = x.iqs_ref[j] - (j == 0 ? 0.0 : x.iqs_ref[j - 1]);
        const double decay = std::exp(-kTs * double(k - j) / kTr);
        bound += (std::abs(dr) * (1.0 + G / kLm) + G * std::abs(dq)) * decay;
        q_part += G * std::abs(dq) * decay;
      }
      const double eps = std::hypot(x.psi_d[k] - x.psi_ref[k - 1], x.psi_q[k]);
      EXPECT_LE(eps, bound + 1e-9) << "sample " << k;
      EXPECT_LE(std::abs(x.psi_n[k] - x.psi_ref[k - 1]), bound + 1e-9) << "sample " << k;
      max_bound = std::max(max_bound, bound);
      max_q_part = std::max(max_q_part, q_part);
      if (bound > 1e-6) max_ratio = std::max(max_ratio, eps / bound);
      if (x.t[k] >= kRamp + 10.0 * kTr) late_bound = std::max(late_bound, bound);
    }
    // The a priori bound of the design: Tr (psi_rated/omega_rated) a (a = 200 rad/s^2: 0.055 Wb),
    // with the factor 1 + G/Lm for the d-loop lag and 1/(1 - e^{-Ts/Tr}) against Ts/Tr for the
    // staircase, bounds the reference's part of the sum; the q steps' part is the largest
    // sum_j G |Delta i*_q,j| e^{-(t_k - t_j)/Tr} of the run (no allowance sized by hand).
    const double a = kOmegaSet / kRamp;
    const double a_priori = lipschitz * a * kTs / (1.0 - std::exp(-kTs / kTr)) * (1.0 + G / kLm);
    EXPECT_LE(max_bound, a_priori + max_q_part)
        << "max bound " << max_bound << " a priori " << a_priori << " q steps " << max_q_part;
    ::testing::Test::RecordProperty(std::string(impl_name(impl)) + "_max_flux_error_over_bound", std::to_string(max_ratio));
    // Once the speed is constant (10 Tr after the ramp) the flux is within 1 % of psi_r*.
    EXPECT_LT(late_bound, 0.01 * kPsiRated * kOmegaRated / kOmegaSet) << late_bound;
  }
}

// The speed reaches the above-rated set point. Once the flux has settled (10 Tr after the end of
// the ramp; the previous test bounds its error there below 1 %), the torque is the design's and
// the tracking error x = (theta - theta_ref, omega - omega_set) obeys the design model (6), on
// which the law keeps L = x^T P x non-increasing (the sector identity [P1 (30)] inside the
// sector, the K term outside). So for t >= t_c, |omega_m - omega_set| = |x2| <= sqrt(L(t_c)
// (P^-1)_22) (the largest x2 on the ellipse x^T P x = L). P is the CARE (30) solution for
// A = [[0, 1], [0, -a]], B = [0; b], Q = q I in closed form: p12 = sqrt(q)/b,
// p22 = (-a + sqrt(a^2 + b^2 (q + 2 p12)))/b^2, p11 = a p12 + b^2 p12 p22.
TEST(FieldWeakeningScenario, SpeedReachesTheAboveRatedSetPointWithinTheLyapunovBound) {
  constexpr double a = 0.1, b = 182.655, q = 100.0;  // [P1 defaults]; the paper's Q = 100 I
  const double p12 = std::sqrt(q) / b, p22 = (-a + std::sqrt(a * a + b * b * (q + 2.0 * p12))) / (b * b);
  const double p11 = a * p12 + b * b * p12 * p22;
  const double pinv22 = p11 / (p11 * p22 - p12 * p12);
  EXPECT_GT(kOmegaSet, kOmegaRated);
  for (Impl impl : impls()) {
    SCOPED_TRACE(impl_name(impl));
    const FwRun x = run_fw(impl);
    const auto L = x.r.trace.values("L [-]");
    std::size_t kc = 0;
    while (x.t[kc] < kRamp + 10.0 * kTr) ++kc;
    // L from the closed-form P agrees with the trace's (the design's P) to rounding.
    const double Lc = p11 * x.x1[kc] * x.x1[kc] + 2.0 * p12 * x.x1[kc] * x.x2[kc] + p22 * x.x2[kc] * x.x2[kc];
    EXPECT_NEAR(L[kc], Lc, 1e-9 * Lc);
    const double bound = std::sqrt(Lc * pinv22) * (1.0 + 1e-9);
    for (std::size_t k = kc; k < x.t.size(); ++k) {
      EXPECT_LE(L[k], L[kc] * (1.0 + 1e-12)) << "L increased after the flux settled, sample " << k;
      EXPECT_LE(std::abs(x.omega[k] - kOmegaSet), bound) << "sample " << k;
    }
    ::testing::Test::RecordProperty(std::string(impl_name(impl)) + "_speed_error_bound_rad_s", std::to_string(bound));
    // The bound itself: within 1 % of the distance between the set point and the rated speed.
    EXPECT_LT(bound, 0.01 * (kOmegaSet - kOmegaRated));
  }
}

// The scenario-file fields of the moving reference: read by name, validated naming the field,
// and only for plant dq_pi.
TEST(FieldWeakeningScenario, ScenarioFileFieldsAreReadAndValidatedNamingTheField) {
  const ScenarioConfig c = read_scenario(
      Json::parse(R"({"base": "paper1-continuous-dq", "omega_rated": "100", "speed_set_point": -250, "speed_ramp_time": "2"})"));
  EXPECT_EQ(c.omega_rated, 100.0);
  EXPECT_EQ(c.speed_set_point, -250.0);
  EXPECT_EQ(c.speed_ramp_time, 2.0);
  const std::pair<const char*, const char*> bad[] = {
      {R"({"base": "paper1-continuous-dq", "omega_rated": -1})", "scenario.omega_rated"},
      {R"({"base": "paper1-continuous-dq", "speed_ramp_time": 0})", "scenario.speed_ramp_time"},
      {R"({"base": "paper1-continuous-dq", "speed_set_point": "fast"})", "scenario.speed_set_point"},
      {R"({"base": "paper1-continuous", "omega_rated": 150})", "scenario.omega_rated"},
      {R"({"base": "paper1-field-weakening-dq", "plant": "design_model"})", "scenario.plant"},
  };
  for (const auto& [text, field] : bad) {
    try {
      (void)read_scenario(Json::parse(text));
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << text;
    }
  }
}

}  // namespace
}  // namespace imsmc::oracle
