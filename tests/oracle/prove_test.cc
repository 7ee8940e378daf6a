// `imsmc prove`: certificates of the deployed (rounded) paper designs. Paper 1's own continuous
// configuration is refuted on the gain hypothesis; the certified one, the discrete design and
// paper 2's Table 2 are proved; an observer gain outside the Jury region is refuted; a bad spec
// exits 2 (issue 8 tests, through the CLI).
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/json_io.hpp"
#include "imsmc/oracle/paper_specs.hpp"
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
  spec["l2"] = "0.5";  // l2 >= 0 violates P(1) = -(T/J) l2 > 0 (formulas.md item 7)
  const ProveRun r = prove(spec.dump(), "double");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(status_of(r.cert, "observer.jury_19"), "refuted");
  spec["l2"] = "-0.5";
  spec["k1"] = "1.2";  // 0 < k_i < 1 is needed for z1_{k+1} = K1 z1_k to contract
  EXPECT_EQ(status_of(prove(spec.dump(), "double").cert, "block_control.k1_range"), "refuted");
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
