// Example tests of the proof obligations (proofs/obligations.hpp): paper 2's Table 2 and its
// refutations, paper 1's two continuous configurations and its discrete design, built from the
// independent 45-digit reference vectors (tests/data/reference-vectors.jsonl), and re-checks
// of every emitted witness by the kernel from the JSON alone.
#include "imsmc/proofs/obligations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/test_data.hpp"
#include "proofs/proof_test_helpers.hpp"

namespace imsmc::proofs {
namespace {

using test::pow2;
using test::find;

Rational dec(const char* text) { return exact_text(text); }

Rational from_json(const nlohmann::json& j) { return exact_text(j.get<std::string>()); }
Vector vector_from_json(const nlohmann::json& j) {
  Vector v;
  for (const auto& e : j) v.push_back(from_json(e));
  return v;
}

// --- paper 2 ----------------------------------------------------------------------------------

// Table 2 (k = 0.9, u0 = 330, g = 1.9, l1 = 0.5, l2 = -0.5) with Table 1's T = 1e-3 s,
// J = 0.01 kg m^2, alpha = Rr/Lr = 10.1/0.4128 1/s, as the firmware would store them in `T`.
template <typename T>
BlockControlCertificateInput table2() {
  BlockControlCertificateInput in;
  in.k1 = exact(T(0.9));
  in.k2 = exact(T(0.9));
  in.u0 = exact(T(330));
  in.g = exact(T(1.9));
  in.l1 = exact(T(0.5));
  in.l2 = exact(T(-0.5));
  in.T_over_J = exact(T(T(1e-3) / T(0.01)));
  in.alpha_T = dec("10.1") / dec("0.4128") * dec("0.001");  // exact, from the spec's decimals
  in.a = exact(T(std::exp(-10.1 / 0.4128 * 1e-3)));
  // sigma/T with sigma = Ls - M^2/Lr [H] (Table 1), the B_2^{-1} scale of u_eq ([P2 (12)]).
  in.sigma_over_T = exact(T((0.4 - 0.377 * 0.377 / 0.4128) / 1e-3));
  return in;
}

TEST(ProofObligations, Paper2Table2IsProvedForDoubleAndFloat) {
  for (const auto& results : {prove_block_control(table2<double>()),
                              prove_block_control(table2<float>())}) {
    ASSERT_EQ(results.size(), 7u);
    for (const auto& r : results) EXPECT_EQ(r.status, Status::kProved) << to_json(r).dump(2);
    EXPECT_TRUE(all_proved(results));
  }
  // Paper 2 eq. (13), [P2 (12)]: the reaching region ||d_k|| < u0 T/sigma = 330 * 1e-3 / 0.055695 = 5.925 A.
  const ObligationResult reach = find(prove_block_control(table2<double>()), "block_control.saturated_reaching");
  EXPECT_NEAR(to_double(from_json(reach.witness["region_radius"])), 330 * 1e-3 / (0.4 - 0.377 * 0.377 / 0.4128), 1e-9);
  // Its boundary witness: S_k = d_k saturates and S_{k+1} = S_k (no strict decrease).
  EXPECT_EQ(reach.witness["outside_region"]["S_k_plus_1"], reach.witness["outside_region"]["S_k"]);
  // [P2 (16)-(19)]: a1 = -0.5, a2 = -0.45 exactly for the exact T/J = 1/10.
  const ObligationResult j = prove_observer_jury(dec("0.5"), dec("-0.5"), dec("0.1"));
  EXPECT_EQ(from_json(j.witness["a2"]), dec("-0.45"));
  EXPECT_EQ(from_json(j.witness["P_at_minus_1"]), dec("1.05"));
  EXPECT_NE(j.witness["roots_approx"].get<std::string>().find("0.965891"), std::string::npos);
}

TEST(ProofObligations, FluxContractionEnclosureContainsTheTrueValue) {
  // [P2 (1)]: a = e^{-alpha T} = 0.97582984 (8 digits) for Table 1, T = 1 ms.
  const Rational x = dec("10.1") / dec("0.4128") * dec("0.001");
  const Enclosure e = exp_neg_enclosure(x);
  EXPECT_LT(e.lower, e.upper);
  EXPECT_LT(e.upper - e.lower, pow2(-90));  // N terms until t < 2^-120, then 2^-96 roundings
  EXPECT_LT(abs(e.upper - dec("0.97582984")), dec("5e-9"));
  // Against long double exp (error below 2 ulp = 2^-62 near 1), independent of the series.
  for (const char* text : {"0.001", "0.0244670542635658914728682170542635658914728682", "1",
                           "5", "30"}) {
    const Rational xi = dec(text);
    const Enclosure ei = exp_neg_enclosure(xi);
    const Rational reference = exact(static_cast<double>(std::exp(-to_long_double(xi))));
    // double(expl) is within 2^-62 + 2^-53 relative of the true value: allow 2^-52 relative.
    EXPECT_LE(ei.lower, reference * (1 + pow2(-52))) << text;
    EXPECT_GE(ei.upper, reference * (1 - pow2(-52))) << text;
    EXPECT_LT(ei.upper, 1);
  }
  EXPECT_EQ(exp_neg_enclosure(Rational(0)).upper, 1);
  EXPECT_THROW(exp_neg_enclosure(Rational(-1)), InputError);
}

TEST(ProofObligations, Paper2RefutationsEachNameTheViolatedCondition) {
  auto status_of = [](BlockControlCertificateInput in, const std::string& id) {
    return find(prove_block_control(in), id).status;
  };
  const auto base = table2<double>();
  for (const char* l2 : {"0", "0.5", "1e-30"}) {  // l2 >= 0 gives P(1) = -(T/J) l2 <= 0
    auto in = base;
    in.l2 = dec(l2);
    const auto r = find(prove_block_control(in), "observer.jury_19");
    EXPECT_EQ(r.status, Status::kRefuted) << l2;
    EXPECT_FALSE(r.witness["conditions"]["P(1) > 0"].get<bool>());
  }
  // l1 outside (-1, 3): no l2 at all makes (19) stable (the region of [P2 (16)-(19)] is empty).
  for (const char* l1 : {"-1", "-1.5", "3", "3.5", "-20"}) {
    for (const char* l2 : {"-1000", "-100", "-30", "-10", "-1", "-0.5", "-1e-9", "0", "10"}) {
      auto in = base;
      in.l1 = dec(l1);
      in.l2 = dec(l2);
      EXPECT_EQ(status_of(in, "observer.jury_19"), Status::kRefuted) << l1 << " " << l2;
    }
  }
  for (const char* g : {"0", "2", "-0.1", "2.5"}) {
    auto in = base;
    in.g = dec(g);
    EXPECT_EQ(status_of(in, "observer.g_range"), Status::kRefuted) << g;
  }
  for (const char* k : {"1", "1.5", "0", "-0.9"}) {
    auto in1 = base, in2 = base;
    in1.k1 = dec(k);
    in2.k2 = dec(k);
    EXPECT_EQ(status_of(in1, "block_control.k1_range"), Status::kRefuted) << k;
    EXPECT_EQ(status_of(in1, "block_control.k2_range"), Status::kProved) << k;
    EXPECT_EQ(status_of(in2, "block_control.k2_range"), Status::kRefuted) << k;
  }
  auto in = base;
  in.u0 = 0;
  EXPECT_EQ(status_of(in, "block_control.u0_positive"), Status::kRefuted);
  in = base;
  in.alpha_T = 0;
  EXPECT_EQ(status_of(in, "observer.flux_contraction"), Status::kRefuted);
  in = base;
  in.a = Rational(1);
  EXPECT_EQ(status_of(in, "observer.flux_contraction"), Status::kRefuted);
  // Just inside the boundaries: proved (the claims are strict, the arithmetic exact).
  in = base;
  in.k1 = 1 - pow2(-100);
  in.g = 2 - pow2(-100);
  in.l2 = -pow2(-100);
  for (const auto& r : prove_block_control(in)) EXPECT_EQ(r.status, Status::kProved) << r.id;
}

// --- paper 1: the reference vectors --------------------------------------------------------

struct SectorRecord {
  Matrix A, B, Q, P, S;
  Rational r, alpha, K, SB, K_min;
  Matrix Phi, Gamma;  // discrete records only
};

Matrix matrix_from_json(const nlohmann::json& j) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : j) {
    rows.emplace_back();
    if (row.is_array()) {
      for (const auto& e : row) rows.back().push_back(e.get<std::string>());
    } else {
      rows.back().push_back(row.get<std::string>());
    }
  }
  return exact_matrix(rows);
}

// The design records of paper 1 in the reference vectors, keyed by law and Q(1,1).
std::vector<SectorRecord> load_records(const std::string& law) {
  std::vector<SectorRecord> out;
  for (const imsmc::test::DataLine& line : imsmc::test::reference_vector_lines()) {
    const auto j = nlohmann::json::parse(line.text);
    if (j["request"]["op"] != "design" || j["request"]["spec"]["law"] != law) continue;
    const auto& spec = j["request"]["spec"];
    const auto& e = j["expected"];
    SectorRecord rec;
    rec.A = matrix_from_json(spec["A"]);
    rec.B = matrix_from_json(spec["B"]);
    rec.Q = matrix_from_json(spec["Q"]);
    rec.r = from_json(spec["r"]);
    rec.P = matrix_from_json(e["P"]);
    rec.S = Matrix::row(vector_from_json(e["S"]));
    if (law == "pr_sector_continuous") {
      rec.alpha = from_json(spec["alpha"]);
      rec.K = from_json(spec["K"]);
      rec.SB = from_json(e["SB"]);
      rec.K_min = from_json(e["K_min"]);
    } else {
      rec.Phi = matrix_from_json(e["Phi"]);
      rec.Gamma = matrix_from_json(e["Gamma"]);
    }
    out.push_back(rec);
  }
  return out;
}

const SectorRecord& continuous_record(const Rational& q11) {
  static const std::vector<SectorRecord> records = load_records("pr_sector_continuous");
  for (const auto& rec : records)
    if (rec.Q(0, 0) == q11) return rec;
  throw std::runtime_error("no continuous record with Q(0,0) = " + to_string(q11));
}

// The deployed certificate input: P, S rounded to `Scalar` (or kept at 45 digits when Scalar is
// void-like Rational), Delta = r Q, R = (1 - r) Q as deployed.
template <typename Scalar>
Matrix deploy(const Matrix& M) {
  if constexpr (std::is_same_v<Scalar, Rational>) {
    return M;
  } else {
    Matrix D = M;
    for (std::size_t i = 0; i < M.rows(); ++i)
      for (std::size_t j = 0; j < M.cols(); ++j)
        D(i, j) = exact(static_cast<Scalar>(to_double(M(i, j))));
    return D;
  }
}

template <typename Scalar>
ContinuousSectorCertificateInput continuous_input(const SectorRecord& rec, const Rational& K,
                                                  const Rational& eps) {
  ContinuousSectorCertificateInput in;
  in.A = rec.A;
  in.B = rec.B;
  in.Q = rec.Q;
  in.r = rec.r;
  in.alpha = rec.alpha;
  in.K = K;
  in.P = deploy<Scalar>(rec.P);
  in.S = deploy<Scalar>(rec.S);
  in.Delta = deploy<Scalar>(rec.r * rec.Q);
  in.R = deploy<Scalar>((1 - rec.r) * rec.Q);
  in.eps = eps;
  return in;
}

TEST(ProofObligations, Paper1OwnConfigurationIsRefutedOnTheGainHypothesis) {
  // Q = 100 I, K = 45: K_min = SB/2 = 913.72 (reference vectors), so K > SB/2 fails.
  const SectorRecord& rec = continuous_record(Rational(100));
  const auto results = prove_continuous_sector(continuous_input<double>(rec, rec.K, dec("1e-9")));
  const ObligationResult& gain = find(results, "pr_continuous.gain_hypothesis");
  ASSERT_EQ(gain.status, Status::kRefuted) << to_json(gain).dump(2);
  ASSERT_TRUE(gain.witness.contains("counterexample_direction")) << to_json(gain).dump(2);
  // Re-check the direction independently, from the JSON and the identity form of
  // [P1 (40)]: dL/dt = -x^T Q x - (1/SB)[x^T N x + (2K - SB) s^2] (exact P, S at 45 digits; the
  // rounding changes the value by ~1e-14 relative, far below its size here).
  const Vector x = vector_from_json(gain.witness["counterexample_direction"]["x"]);
  const Rational s = (rec.S * x)[0];
  const Matrix StS = rec.S.transpose() * rec.S;
  const Matrix N = StS * rec.A + rec.A.transpose() * StS;
  const Rational dLdt = -quadratic_form(rec.Q, x) -
                        (quadratic_form(N, x) + (2 * rec.K - rec.SB) * s * s) / rec.SB;
  EXPECT_GT(dLdt, 0);
  EXPECT_GT(s * s, rec.alpha * rec.alpha * rec.r * quadratic_form(rec.Q, x));  // outside S_i
  const Rational reported = from_json(gain.witness["counterexample_direction"]["dL_dt"]);
  EXPECT_LT(abs(reported - dLdt), dLdt * dec("1e-9"));
  // The deployed law itself does not decrease L everywhere outside the inner sector at K = 45
  // ([P1 (40)]: max dL/dt > 0 on the active region for K = 45): refuted with a state,
  // re-checked here with the identity form above.
  const ObligationResult& active = find(results, "pr_continuous.active_decrease");
  ASSERT_EQ(active.status, Status::kRefuted) << to_json(active).dump(2);
  const Vector xa = vector_from_json(active.witness["x"]);
  const Rational sa = (rec.S * xa)[0];
  EXPECT_GE(sa * sa, rec.alpha * rec.alpha * rec.r * quadratic_form(rec.Q, xa));
  EXPECT_GT(-quadratic_form(rec.Q, xa) -
                (quadratic_form(N, xa) + (2 * rec.K - rec.SB) * sa * sa) / rec.SB,
            0);
  // The other four obligations hold for the paper's design.
  for (const auto& r : results)
    if (r.id != gain.id && r.id != active.id) {
      EXPECT_EQ(r.status, Status::kProved) << to_json(r).dump(2);
    }
}

TEST(ProofObligations, CertifiedConfigurationIsProvedAtEveryDeployedPrecision) {
  // Q = diag(1, 0.1), K = 45 > K_min = 30.37 (reference vectors). Margins: the Riccati residual
  // of the rounded P, S is ~||P|| ||A|| u, i.e. ~1e-16 (double), ~1e-7 (float), ~1e-46 (45
  // digits), against eps lambda_min(R) = eps * 0.009; eps = 1e-6, 1e-2, 1e-30 leave >= 1e3.
  const SectorRecord& rec = continuous_record(Rational(1));
  const std::vector<std::vector<ObligationResult>> runs = {
      prove_continuous_sector(continuous_input<double>(rec, rec.K, dec("1e-6"))),
      prove_continuous_sector(continuous_input<float>(rec, exact(45.0f), dec("1e-2"))),
      prove_continuous_sector(continuous_input<Rational>(rec, rec.K, dec("1e-30")))};
  for (const auto& results : runs) {
    ASSERT_EQ(results.size(), 6u);
    for (const auto& r : results) EXPECT_EQ(r.status, Status::kProved) << to_json(r).dump(2);
    const ObligationResult& gain = find(results, "pr_continuous.gain_hypothesis");
    const Rational K0 = from_json(gain.witness["K0"]);
    EXPECT_GT(K0, 0);
    EXPECT_LT(K0, rec.K);
  }
}

TEST(ProofObligations, GainThresholdIsSharpAtKmin) {
  // 0.1 % above / below the reference K_min (913.72 for Q = 100 I, 30.37 for diag(1, 0.1)).
  for (const Rational& q11 : {Rational(100), Rational(1)}) {
    const SectorRecord& rec = continuous_record(q11);
    const Rational above = rec.K_min * dec("1.001"), below = rec.K_min * dec("0.999");
    EXPECT_EQ(prove_gain_hypothesis(continuous_input<double>(rec, above, 0)).status,
              Status::kProved);
    EXPECT_EQ(prove_gain_hypothesis(continuous_input<double>(rec, below, 0)).status,
              Status::kRefuted);
  }
}

TEST(ProofObligations, WidenedSectorIsRefutedWithACheckedState) {
  // Delta = 2Q instead of rQ: on the boundary (S x)^2 = 2 x^T Q x the unforced derivative is
  // s^2 - x^T Q x = x^T Q x > 0, so the decrease claim fails; the witness must be in the cone
  // and increase L, as re-checked here from the JSON.
  const SectorRecord& rec = continuous_record(Rational(100));
  auto in = continuous_input<Rational>(rec, rec.K, dec("1e-30"));
  in.Delta = Rational(2) * rec.Q;
  const ObligationResult r = find(prove_continuous_sector(in), "pr_continuous.sector_decrease");
  ASSERT_EQ(r.status, Status::kRefuted) << to_json(r).dump(2);
  const Vector x = vector_from_json(r.witness["x"]);
  const Rational s = (in.S * x)[0];
  EXPECT_LE(s * s, quadratic_form(in.Delta, x));
  const Matrix D = in.A.transpose() * in.P + in.P * in.A;
  EXPECT_GT(quadratic_form(D, x), -(1 - in.eps) * quadratic_form(in.R, x));
}

TEST(ProofObligations, SectorCertificateIsRecheckedFromJsonAlone) {
  const SectorRecord& rec = continuous_record(Rational(1));
  const auto in = continuous_input<double>(rec, rec.K, dec("1e-6"));
  const auto results = prove_continuous_sector(in);
  // Round-trip every obligation through JSON text, then re-run the kernel on what it says.
  const nlohmann::json certificate = nlohmann::json::parse(to_json(find(
      results, "pr_continuous.sector_decrease")).dump());
  const Rational tau = from_json(certificate["witness"]["tau"]);
  const Rational eps = from_json(certificate["witness"]["eps"]);
  const Matrix M = in.A.transpose() * in.P + in.P * in.A + (1 - eps) * in.R;
  EXPECT_TRUE(check_s_lemma_certificate(M, in.S, in.Delta, tau).holds);
  const nlohmann::json p_cert = nlohmann::json::parse(
      to_json(find(results, "pr_continuous.P_positive_definite")).dump());
  EXPECT_EQ(vector_from_json(p_cert["witness"]["ldlt_pivots"]),
            check_positive_definite(in.P).factor.d);
  const nlohmann::json gain = nlohmann::json::parse(
      to_json(find(results, "pr_continuous.gain_hypothesis")).dump());
  const Rational K0 = from_json(gain["witness"]["K0"]);
  const Matrix StS = in.S.transpose() * in.S;
  const Matrix N40 = 2 * K0 * in.alpha * in.alpha * in.r * in.Q + StS * in.A + in.A.transpose() * StS;
  EXPECT_TRUE(check_positive_definite(N40).holds);
  EXPECT_GT(in.K, from_json(gain["witness"]["SB"]) / 2);
}

TEST(ProofObligations, InconsistentDimensionsNameTheField) {
  const SectorRecord& rec = continuous_record(Rational(1));
  auto in = continuous_input<double>(rec, rec.K, dec("1e-6"));
  in.S = Matrix(2, 2);
  try {
    prove_continuous_sector(in);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "S");
  }
  in = continuous_input<double>(rec, rec.K, Rational(1));
  EXPECT_THROW(prove_continuous_sector(in), InputError);
}

// --- paper 1, discrete --------------------------------------------------------------------

DiscreteSectorCertificateInput discrete_input(const SectorRecord& rec, bool to_double_gains,
                                              const Rational& eps) {
  DiscreteSectorCertificateInput in;
  const Matrix Delta = rec.r * rec.Q, R = (1 - rec.r) * rec.Q;
  in.Phi = to_double_gains ? deploy<double>(rec.Phi) : rec.Phi;
  in.Gamma = to_double_gains ? deploy<double>(rec.Gamma) : rec.Gamma;
  in.P = to_double_gains ? deploy<double>(rec.P) : rec.P;
  in.S = to_double_gains ? deploy<double>(rec.S) : rec.S;
  in.Delta = Delta;
  in.R = R;
  // ||Phi_exact - Phi||_2 <= ||Phi - Phi_45||_F + ||Phi_45 - Phi_exact||_F, the latter below
  // 2 * 1e-45 (four entries of magnitude <= 1, each within half a unit of the 45th digit).
  Rational gap2 = 0;
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) gap2 += (in.Phi(i, j) - rec.Phi(i, j)) * (in.Phi(i, j) - rec.Phi(i, j));
  in.Phi_gap_bound = sqrt_upper_bound(gap2) + dec("2e-45");
  in.eps = eps;
  // The law's coefficients ([P1 (47)]) formed exactly from S, Phi, Gamma with paper 1's K_d = 0.012.
  const Rational SG = (in.S * in.Gamma)(0, 0);
  in.F = (1 / SG) * (in.S * in.Phi);
  in.kd_over_abs_sg = dec("0.012") / (SG > 0 ? SG : -SG);
  return in;
}

TEST(ProofObligations, DiscreteDesignIsProvedWithTheRoundingCover) {
  const auto records = load_records("pr_sector_discrete");
  ASSERT_EQ(records.size(), 1u);
  // Margins: eps lambda_min(R_d) = 9 eps against the cover 2 rho ||P Phi||_F ~ 2e4 rho and the
  // DARE residual of the rounded data (~1e-12 for double, ~1e-41 at 45 digits).
  for (const auto& [deployed_double, eps] :
       {std::pair{true, dec("1e-6")}, std::pair{false, dec("1e-30")}}) {
    const auto results = prove_discrete_sector(discrete_input(records[0], deployed_double, eps));
    ASSERT_EQ(results.size(), 6u);
    for (const auto& r : results) EXPECT_EQ(r.status, Status::kProved) << to_json(r).dump(2);
  }
  auto wide = discrete_input(records[0], true, dec("1e-6"));
  wide.Delta = Rational(2) * records[0].Q;
  EXPECT_EQ(find(prove_discrete_sector(wide), "pr_discrete.sector_decrease").status,
            Status::kRefuted);
  // Without the law's coefficients the active claim cannot be decided on them: refuted, named.
  auto lawless = discrete_input(records[0], true, dec("1e-6"));
  lawless.F.reset();
  const ObligationResult no_law = find(prove_discrete_sector(lawless), "pr_discrete.active_decrease");
  EXPECT_EQ(no_law.status, Status::kRefuted);
  EXPECT_TRUE(no_law.witness.contains("violated"));
  // K_d = 50 (the paper asks 0 <= K_d <= 1) throws the state to |s_{k+1}| = 50 delta_k: L grows
  // on active steps, and the refutation is an exact state that re-checks.
  auto overshoot = discrete_input(records[0], true, dec("1e-6"));
  *overshoot.kd_over_abs_sg *= 50 / dec("0.012");
  const ObligationResult grows = find(prove_discrete_sector(overshoot), "pr_discrete.active_decrease");
  ASSERT_EQ(grows.status, Status::kRefuted) << to_json(grows).dump(2);
  const Vector x = vector_from_json(grows.witness["x"]);
  const Rational s = from_json(grows.witness["s"]);
  EXPECT_GT(s * s, from_json(grows.witness["xT_Delta_x"]));
  EXPECT_TRUE(recheck(overshoot, nlohmann::json::parse(to_json(grows).dump())));
  // A gap bound so large that the cover swamps the margin: no longer provable.
  auto loose = discrete_input(records[0], true, dec("1e-6"));
  loose.Phi_gap_bound = dec("1e-2");
  EXPECT_NE(find(prove_discrete_sector(loose), "pr_discrete.sector_decrease").status,
            Status::kProved);
}

}  // namespace
}  // namespace imsmc::proofs

namespace imsmc::proofs {
namespace {

// Every emitted obligation re-checks from its JSON text alone, and tampering is caught.
template <typename Input>
void expect_rechecks(const Input& in, const std::vector<ObligationResult>& results) {
  for (const auto& r : results) {
    const nlohmann::json j = nlohmann::json::parse(to_json(r).dump());
    EXPECT_TRUE(recheck(in, j)) << j.dump(2);
    nlohmann::json flipped = j;
    flipped["status"] = j["status"] == "proved" ? "refuted" : "proved";
    EXPECT_FALSE(recheck(in, flipped)) << flipped.dump(2);
    nlohmann::json unknown = j;
    unknown["status"] = "unknown";
    EXPECT_FALSE(recheck(in, unknown));
  }
}

TEST(ProofRecheck, EveryCertificateRechecksFromJsonAlone) {
  expect_rechecks(table2<double>(), prove_block_control(table2<double>()));
  auto bad = table2<double>();
  bad.l2 = dec("0.5");
  bad.g = dec("2");
  expect_rechecks(bad, prove_block_control(bad));
  for (const Rational& q11 : {Rational(100), Rational(1)}) {
    const auto in = continuous_input<double>(continuous_record(q11), Rational(45), dec("1e-6"));
    expect_rechecks(in, prove_continuous_sector(in));
  }
  auto wide = continuous_input<Rational>(continuous_record(Rational(100)), Rational(45), dec("1e-30"));
  wide.Delta = Rational(2) * continuous_record(Rational(100)).Q;
  expect_rechecks(wide, prove_continuous_sector(wide));
  const auto records = load_records("pr_sector_discrete");
  const auto din = discrete_input(records[0], true, dec("1e-6"));
  expect_rechecks(din, prove_discrete_sector(din));
}

TEST(ProofRecheck, TamperedWitnessesAreRejected) {
  const auto in = continuous_input<double>(continuous_record(Rational(1)), Rational(45), dec("1e-6"));
  const auto results = prove_continuous_sector(in);
  nlohmann::json sector = to_json(find(results, "pr_continuous.sector_decrease"));
  ASSERT_EQ(sector["status"], "proved");
  sector["witness"]["tau"] = "1000";  // M - 1000 H is not NSD (H is indefinite)
  EXPECT_FALSE(recheck(in, sector));
  sector["witness"]["tau"] = "-1";
  EXPECT_FALSE(recheck(in, sector));
  nlohmann::json gain = to_json(find(results, "pr_continuous.gain_hypothesis"));
  gain["witness"]["K0"] = "45";  // K0 < K fails
  EXPECT_FALSE(recheck(in, gain));
  gain["witness"]["K0"] = "1";   // (40) at K0 = 1 < K0_min = 8.56 is not PD
  EXPECT_FALSE(recheck(in, gain));
  nlohmann::json p = to_json(find(results, "pr_continuous.P_positive_definite"));
  p["witness"]["ldlt_pivots"][0] = "1";
  EXPECT_FALSE(recheck(in, p));
  // A claimed counterexample that is not one.
  const auto paper = continuous_input<double>(continuous_record(Rational(100)), Rational(45), dec("1e-9"));
  nlohmann::json active = to_json(find(prove_continuous_sector(paper), "pr_continuous.active_decrease"));
  ASSERT_EQ(active["status"], "refuted");
  active["witness"]["x"] = nlohmann::json::array({"0", "0"});
  EXPECT_FALSE(recheck(paper, active));
  active["witness"]["x"] = nlohmann::json::array({"not a number", "1"});
  EXPECT_FALSE(recheck(paper, active));
}

}  // namespace
}  // namespace imsmc::proofs
