// `imsmc prove`: certificates of the deployed (rounded) paper designs. Paper 1's own continuous
// configuration is refuted on the gain hypothesis; the certified one, the discrete design and
// paper 2's Table 2 are proved; an observer gain outside the Jury region is refuted; a bad spec
// exits 2 (through the CLI).
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/json_io.hpp"
#include "imsmc/oracle/paper_specs.hpp"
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
