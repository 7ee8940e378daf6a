// `imsmc prove`: certificates of the deployed (rounded) paper designs. Paper 1's own continuous
// configuration is refuted on the gain hypothesis; the certified one, the discrete design and
// paper 2's Table 2 are proved; an observer gain outside the Jury region is refuted; a bad spec
// exits 2 (through the CLI).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

std::string status_of(const Json& cert, const std::string& id) {
  for (const Json& o : cert["obligations"]) {
    if (o["id"] == id) return o["status"];
  }
  return "(absent)";
}

struct ProveRun {
  int exit_code;
  Json cert;
};

ProveRun prove(const std::string& spec_text, const char* scalar) {
  const std::string dir = test::make_temp_dir("prove");
  test::write_text(dir + "/spec.json", spec_text);
  const auto r = test::run_imsmc({"prove", dir + "/spec.json", "--scalar", scalar});
  std::filesystem::remove_all(dir);
  return {r.exit_code, Json::parse(r.out)};
}

TEST(Prove, PaperOneContinuousIsRefutedOnTheGainHypothesis) {
  const ProveRun r = prove(kPaper1ContinuousSpec, "double");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(r.cert["all_proved"].get<bool>());
  EXPECT_EQ(status_of(r.cert, "pr_continuous.gain_hypothesis"), "refuted");
  EXPECT_EQ(status_of(r.cert, "pr_continuous.P_positive_definite"), "proved");
  EXPECT_EQ(r.cert["spec_sha256"].get<std::string>().size(), 64u);
}

TEST(Prove, CertifiedDiscreteAndTableTwoAreProvedAtBothScalars) {
  for (const char* scalar : {"double", "float"}) {
    for (const char* spec : {kPaper1ContinuousCertifiedSpec, kPaper1DiscreteSpec, kPaper2BlockControlSpec}) {
      const ProveRun r = prove(spec, scalar);
      EXPECT_EQ(r.exit_code, 0) << scalar << " " << r.cert.dump(1).substr(0, 2000);
      EXPECT_TRUE(r.cert["all_proved"].get<bool>());
      EXPECT_EQ(r.cert["scalar"], scalar);
    }
  }
}

TEST(Prove, ObserverGainOutsideTheJuryRegionIsRefuted) {
  Json spec = parse_json_exact(kPaper2BlockControlSpec);
  spec["l2"] = "0.5";  // l2 >= 0 violates P(1) = -(T/J) l2 > 0 ([P2 (16)-(19)])
  const ProveRun r = prove(spec.dump(), "double");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(status_of(r.cert, "observer.jury_19"), "refuted");
  spec["l2"] = "-0.5";
  spec["k1"] = "1.2";  // 0 < k_i < 1 is needed for z1_{k+1} = K1 z1_k to contract
  EXPECT_EQ(status_of(prove(spec.dump(), "double").cert, "block_control.k1_range"), "refuted");
}

// Every certificate the tool emits is re-checked by the kernel from the JSON alone
// (its own exact "inputs", no spec, no reference), proved and refuted ones alike.
struct RecheckRun {
  int exit_code;
  Json report;
};

RecheckRun recheck_through_cli(const Json& certificate) {
  const std::string dir = test::make_temp_dir("recheck");
  test::write_text(dir + "/cert.json", certificate.dump(2));
  const auto r = test::run_imsmc({"prove", "--recheck", dir + "/cert.json"});
  std::filesystem::remove_all(dir);
  return {r.exit_code, Json::parse(r.out)};
}

std::vector<std::pair<std::string, Json>> emitted_certificates() {
  std::vector<std::pair<std::string, Json>> out;
  for (const char* scalar : {"double", "float"}) {
    for (const char* spec : {kPaper1ContinuousSpec, kPaper1ContinuousCertifiedSpec, kPaper1DiscreteSpec,
                             kPaper2BlockControlSpec}) {
      out.emplace_back(std::string(scalar) + " " + parse_json_exact(spec)["law"].get<std::string>(),
                       prove(spec, scalar).cert);
    }
  }
  return out;
}

TEST(Prove, EveryEmittedCertificateRechecksFromItsJsonAlone) {
  for (const auto& [label, cert] : emitted_certificates()) {
    ASSERT_TRUE(cert.contains("inputs")) << label;
    const proofs::RecheckReport report = proofs::recheck_certificate(Json::parse(cert.dump()));
    EXPECT_TRUE(report.ok()) << label << " failed: " << Json(report.failed).dump();
    EXPECT_EQ(report.obligations, cert["obligations"].size()) << label;
    const RecheckRun cli = recheck_through_cli(cert);
    EXPECT_EQ(cli.exit_code, 0) << label << " " << cli.report.dump();
    EXPECT_TRUE(cli.report["rechecked"].get<bool>()) << label;
  }
}

TEST(Prove, TamperedCertificatesDoNotRecheck) {
  const Json refuted = prove(kPaper1ContinuousSpec, "double").cert;
  const Json proved = prove(kPaper1DiscreteSpec, "double").cert;
  {  // claiming all_proved for a refuted design
    Json c = refuted;
    c["all_proved"] = true;
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_FALSE(r.report["all_proved_consistent"].get<bool>());
  }
  {  // a multiplier that does not certify: tau = 0 leaves Phi^T P Phi - P + (1 - eps) R_d <= 0 false
    Json c = proved;
    for (Json& o : c["obligations"])
      if (o["id"] == "pr_discrete.sector_decrease") o["witness"]["tau"] = "0";
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.report["failed"], Json::array({"pr_discrete.sector_decrease"}));
  }
  {  // the inputs changed under the verdicts: an indefinite P_d
    Json c = proved;
    c["inputs"]["P"][0][0] = "-1";
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_FALSE(r.report["failed"].empty());
  }
  {  // a status flipped from refuted to proved on the gain hypothesis
    Json c = refuted;
    for (Json& o : c["obligations"])
      if (o["id"] == "pr_continuous.gain_hypothesis") o["status"] = "proved";
    EXPECT_EQ(recheck_through_cli(c).exit_code, 1);
  }
}

TEST(Prove, MalformedCertificateExits2NamingTheField) {
  Json c = prove(kPaper2BlockControlSpec, "double").cert;
  c["inputs"].erase("l2");
  const RecheckRun r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.report["error"]["field"], "inputs.l2");
  c.erase("inputs");
  EXPECT_EQ(recheck_through_cli(c).report["error"]["field"], "inputs");
  // The discrete law's row F must be 1 x n: a 2 x 2 one is malformed, not a failed proof.
  Json d = prove(kPaper1DiscreteSpec, "double").cert;
  d["inputs"]["F"] = d["inputs"]["Phi"];
  const RecheckRun bad_F = recheck_through_cli(d);
  EXPECT_EQ(bad_F.exit_code, 2);
  EXPECT_EQ(bad_F.report["error"]["field"], "inputs.F");
}

// ---------------------------------------------------------------------------------------------
// Findings of the black-box campaign: a re-check must derive the complete obligation set and
// every derived input itself, and reject oversized inputs before any work.

Json obligation_ids_of(const Json& cert, const char* status = nullptr) {
  Json ids = Json::array();
  for (const Json& o : cert["obligations"])
    if (status == nullptr || o["status"] == status) ids.push_back(o["id"]);
  return ids;
}

bool names_field(const Json& report, const std::string& field) {
  for (const Json& p : report["inputs_rejected"])
    if (p["field"] == field) return true;
  return false;
}

TEST(ProveRecheck, DeletingTheRefutedObligationsOfPaperOneIsCaught) {
  Json c = prove(kPaper1ContinuousSpec, "double").cert;
  const Json refuted = obligation_ids_of(c, "refuted");
  ASSERT_EQ(refuted.size(), 2u) << c.dump(1);
  Json kept = Json::array();
  for (const Json& o : c["obligations"])
    if (o["status"] == "proved") kept.push_back(o);
  c["obligations"] = kept;
  c["all_proved"] = true;
  const RecheckRun r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 1) << r.report.dump();
  EXPECT_EQ(r.report["missing"], refuted);
  EXPECT_FALSE(r.report["all_proved_consistent"].get<bool>());
}

TEST(ProveRecheck, EverySingleDeletionFromAnAllProvedCertificateIsCaught) {
  for (const char* spec : {kPaper1ContinuousCertifiedSpec, kPaper1DiscreteSpec, kPaper2BlockControlSpec}) {
    const Json cert = prove(spec, "double").cert;
    ASSERT_TRUE(cert["all_proved"].get<bool>());
    for (std::size_t i = 0; i < cert["obligations"].size(); ++i) {
      Json c = cert;
      c["obligations"].erase(i);
      const RecheckRun r = recheck_through_cli(c);
      EXPECT_EQ(r.exit_code, 1) << cert["obligations"][i]["id"];
      EXPECT_EQ(r.report["missing"], Json::array({cert["obligations"][i]["id"]}));
    }
  }
}

// The stability claims where the laws act ([P1 (47)] discrete decrease, [P2 (12)] reaching
// under saturation) are part of the complete set: a certificate without them, with a forged
// multiplier, or without the law's coefficients they were decided on, does not re-check.
Json& obligation_named(Json& cert, const std::string& id) {
  for (Json& o : cert["obligations"])
    if (o["id"] == id) return o;
  throw std::runtime_error("no obligation " + id);
}

TEST(ProveRecheck, TheActiveStabilityClaimsAreRequiredAndRechecked) {
  for (const auto& [spec, id] : {std::pair{kPaper1DiscreteSpec, "pr_discrete.active_decrease"},
                                 std::pair{kPaper2BlockControlSpec, "block_control.saturated_reaching"}}) {
    const Json cert = prove(spec, "float").cert;
    Json c = cert;
    ASSERT_EQ(obligation_named(c, id)["status"], "proved") << id;
    Json kept = Json::array();
    for (const Json& o : cert["obligations"])
      if (o["id"] != id) kept.push_back(o);
    c["obligations"] = kept;
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1) << id;
    EXPECT_EQ(r.report["missing"], Json::array({id}));
  }
  // A forged Young parameter theta: Delta L's bound at theta = 2^-200 has a huge delta^2/theta
  // term, so the carried tau no longer certifies it.
  Json forged = prove(kPaper1DiscreteSpec, "double").cert;
  obligation_named(forged, "pr_discrete.active_decrease")["witness"]["theta"] = "1/" + std::string("1606938044258990275541962092341162602522202993782792835301376");
  RecheckRun r = recheck_through_cli(forged);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.report["failed"], Json::array({"pr_discrete.active_decrease"}));
  // Without the law's coefficients the proved verdict has nothing to stand on.
  Json stripped = prove(kPaper1DiscreteSpec, "double").cert;
  stripped["inputs"].erase("F");
  r = recheck_through_cli(stripped);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.report["failed"], Json::array({"pr_discrete.active_decrease"}));
  Json no_sigma = prove(kPaper2BlockControlSpec, "double").cert;
  no_sigma["inputs"].erase("sigma_over_T");
  r = recheck_through_cli(no_sigma);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.report["failed"], Json::array({"block_control.saturated_reaching"}));
}

TEST(ProveRecheck, AnObligationRenamedToAnothersIdIsCaught) {
  Json c = prove(kPaper1DiscreteSpec, "double").cert;
  const Json first = c["obligations"][0]["id"], second = c["obligations"][1]["id"];
  c["obligations"][0]["id"] = second;
  const RecheckRun r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.report["duplicated"], Json::array({second}));
  EXPECT_EQ(r.report["missing"], Json::array({first}));
  c["obligations"][0]["id"] = "pr_discrete.made_up";
  EXPECT_EQ(recheck_through_cli(c).report["unexpected"], Json::array({"pr_discrete.made_up"}));
}

TEST(ProveRecheck, APhiGapBoundBelowTheRederivedOneIsCaught) {
  const Json cert = prove(kPaper1DiscreteSpec, "double").cert;
  const proofs::Rational rho = proofs::exact_text(cert["inputs"]["Phi_gap_bound"].get<std::string>());
  for (const std::string& bound : {std::string("-1"), std::string("0"), proofs::to_string(rho / 2)}) {
    Json c = cert;
    c["inputs"]["Phi_gap_bound"] = bound;
    for (Json& o : c["obligations"])  // keep the witness consistent with the carried bound
      if (o["id"] == "pr_discrete.sector_decrease") o["witness"]["rho"] = bound;
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1) << bound;
    EXPECT_TRUE(names_field(r.report, "inputs.Phi_gap_bound")) << r.report.dump();
  }
  Json c = cert;  // the plant the bound is re-derived from must be carried
  c["inputs"].erase("Ts");
  const RecheckRun r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.report["error"]["field"], "inputs.Ts");
}

TEST(ProveRecheck, AStoredSBThatIsNotSBIsCaught) {
  Json c = prove(kPaper1ContinuousCertifiedSpec, "double").cert;
  const proofs::Rational SB = proofs::exact_text(c["inputs"]["SB"].get<std::string>());
  c["inputs"]["SB"] = proofs::to_string(SB * 2);
  const RecheckRun r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(names_field(r.report, "inputs.SB")) << r.report.dump();
}

TEST(ProveRecheck, RelabelledOrMissingLawAndScalarAreCaught) {
  const Json cert = prove(kPaper1DiscreteSpec, "double").cert;
  {
    Json c = cert;
    c["law"] = "pr_sector_continuous";
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(names_field(r.report, "law")) << r.report.dump();
  }
  {  // a double design relabelled float: its margin and its coefficients are not a float's
    Json c = cert;
    c["scalar"] = "float";
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(names_field(r.report, "inputs.eps")) << r.report.dump();
    EXPECT_TRUE(names_field(r.report, "inputs.P")) << r.report.dump();
  }
  for (const char* field : {"law", "scalar"}) {
    Json c = cert;
    c.erase(field);
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 2) << field;
    EXPECT_EQ(r.report["error"]["field"], field);
  }
  Json c = cert;
  c["scalar"] = "half";
  EXPECT_EQ(recheck_through_cli(c).report["error"]["field"], "scalar");
}

TEST(ProveRecheck, AlphaTIsRecomputedAndBounded) {
  const Json cert = prove(kPaper2BlockControlSpec, "double").cert;
  {  // a carried alpha_T that is not (Rr/Lr) T: named, and no enclosure is attempted
    Json c = cert;
    c["inputs"]["alpha_T"] = "1e400";
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(names_field(r.report, "inputs.alpha_T")) << r.report.dump();
  }
  {  // a primary input making alpha T huge is out of range, before any work
    Json c = cert;
    c["inputs"]["T"] = "1e400";
    const RecheckRun r = recheck_through_cli(c);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.report["error"]["field"], "inputs.alpha_T");
  }
}

TEST(ProveRecheck, OversizedNumbersExit2NamingTheField) {
  Json c = prove(kPaper1DiscreteSpec, "double").cert;
  c["inputs"]["P"][0][1] = "1" + std::string(3000, '0');
  RecheckRun r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.report["error"]["field"], "inputs.P[0][1]");
  c["inputs"]["P"][0][1] = "1e99999";  // short text, huge value
  r = recheck_through_cli(c);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.report["error"]["field"], "inputs.P[0][1]");
}

TEST(ProveSpec, HugeLiteralsAndLargeDesignsExit2Quickly) {
  for (const std::size_t digits : {30000u, 100000u}) {
    Json spec = parse_json_exact(kPaper2BlockControlSpec);
    spec["k1"] = "0." + std::string(digits, '9');
    const auto start = std::chrono::steady_clock::now();
    const ProveRun r = prove(spec.dump(), "double");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 2) << digits;
    EXPECT_EQ(r.cert["error"]["field"], "k1");
    EXPECT_LT(seconds, 3.0) << digits;  // was 7 s and > 20 s
  }
  Json spec = parse_json_exact(kPaper1ContinuousSpec);
  const std::size_t n = 100;
  Json A = Json::array(), B = Json::array(), Q = Json::array();
  for (std::size_t i = 0; i < n; ++i) {
    Json row = Json::array(), qrow = Json::array();
    for (std::size_t j = 0; j < n; ++j) {
      row.push_back(j == i + 1 ? "1" : "0");
      qrow.push_back(i == j ? "1" : "0");
    }
    A.push_back(row);
    Q.push_back(qrow);
    B.push_back(Json::array({i + 1 == n ? "1" : "0"}));
  }
  spec["A"] = A;
  spec["B"] = B;
  spec["Q"] = Q;
  const auto start = std::chrono::steady_clock::now();
  const ProveRun r = prove(spec.dump(), "double");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.cert["error"]["code"], "not_supported");
  EXPECT_EQ(r.cert["error"]["field"], "A");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3.0);  // was 8.5 s
}

TEST(Prove, SpecAndRecheckAreExclusive) {
  EXPECT_EQ(test::run_imsmc({"prove"}).exit_code, 2);
  EXPECT_EQ(test::run_imsmc({"prove", "a.json", "--recheck", "b.json"}).exit_code, 2);
}

TEST(Prove, InvalidSpecExits2) {
  Json spec = parse_json_exact(kPaper1DiscreteSpec);
  spec["r"] = "1";
  const ProveRun r = prove(spec.dump(), "double");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.cert["error"]["field"], "r");
}

}  // namespace
}  // namespace imsmc::oracle
