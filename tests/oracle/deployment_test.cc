// Deployment gains (oracle/deployment.hpp, `imsmc design --emit-gains/--emit-header`): the
// emitted coefficients are the reference's values rounded once to nearest, checked against the
// independent 60-digit reference vectors, and the generated headers (built by the tool during
// the build) compile and give bit-identical Gains to the JSON path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "paper1_continuous_certified_double_gains.hpp"
#include "paper1_discrete_double_namespaced_gains.hpp"
#include "paper1_discrete_float_namespaced_gains.hpp"
#include "support/compare.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;
using reference::parse_scalar;

Json load(const std::string& name) { return read_json_file(std::string(IMSMC_GENERATED_DIR) + "/" + name); }

// Values of the paper-1 discrete design from tests/data/reference-vectors.jsonl (45 digits,
// an independent 60-digit mpmath transcription). Rounding a 45-digit value and our 50-digit value
// to double can differ only if the exact value lies within 1e-45 (relative) of a rounding tie.
const char* kSd1 = "10.0902140374860260758083718206480513945856548";
const char* kSGamma = "18.5123654459997525766241910648180950923673082";
const char* kPhi01 = "0.00999500166625008331944642832344025297644097640";
const char* kPhi11 = "0.999000499833374991668055357167655974702355902";

TEST(Deployment, DiscreteGainsAreTheReferenceRoundedOnce) {
  const auto records = records_from_gains_json(load("paper1_discrete_double_gains.json"), "gains");
  ASSERT_EQ(records.size(), 1u);
  const auto g = discrete_sector_gains<double, 2>(records[0]);
  EXPECT_EQ(g.validate(), production::Status::kOk);
  EXPECT_TRUE(test::bit_equal(g.S_d[0], 10.0));
  EXPECT_TRUE(test::bit_equal(g.S_d[1], parse_scalar<double>(kSd1)));
  EXPECT_TRUE(test::bit_equal(g.S_d_Gamma, parse_scalar<double>(kSGamma)));
  // F = S_d Phi / (S_d Gamma), formed here at 50 digits from the vectors' values.
  reference::ScopedDigits digits(50);
  const MpDyn sg = parse_scalar<MpDyn>(kSGamma);
  const MpDyn F0 = MpDyn(10) / sg;  // Phi(0,0) = 1, Phi(1,0) = 0
  const MpDyn F1 = (MpDyn(10) * parse_scalar<MpDyn>(kPhi01) + parse_scalar<MpDyn>(kSd1) * parse_scalar<MpDyn>(kPhi11)) / sg;
  EXPECT_TRUE(test::bit_equal(g.F[0], static_cast<double>(F0)));
  EXPECT_TRUE(test::bit_equal(g.F[1], static_cast<double>(F1)));
  EXPECT_TRUE(test::bit_equal(g.kd_over_abs_sg, static_cast<double>(parse_scalar<MpDyn>("0.012") / sg)));
  // Delta_d = r Q = 0.91 * 100 I: exactly 91 on the diagonal.
  EXPECT_EQ(g.Delta_d[0][0], 91.0);
  EXPECT_EQ(g.Delta_d[0][1], 0.0);
  EXPECT_FALSE(g.hysteresis);
}

// A gains file naming a core the production does not have is refused at that record's "core",
// not read as some default core.
TEST(Deployment, AnUnknownCoreInAGainsFileIsAnInputErrorNamingItsField) {
  Json gains = load("paper1_discrete_double_gains.json");
  for (const char* bad : {"warp_drive", "PR_SECTOR_DISCRETE", "pr_sector_discrete\xff"}) {
    gains["gains"][0]["core"] = std::string(bad);
    try {
      (void)records_from_gains_json(gains, "g");
      ADD_FAILURE() << "accepted core " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), "wrong_value") << e.what();
      EXPECT_EQ(e.field(), "g.gains[0].core") << e.what();
    }
  }
  gains["gains"][0]["core"] = "pr_sector_discrete";
  EXPECT_EQ(records_from_gains_json(gains, "g").at(0).core, Core::kPrSectorDiscrete);
}

TEST(Deployment, FloatGainsRoundFromTheReferenceNotFromDouble) {
  const auto f = discrete_sector_gains<float, 2>(records_from_gains_json(load("paper1_discrete_float_gains.json"), "g")[0]);
  // Single rounding: the float nearest to the 45-digit value (parse_scalar rounds once).
  EXPECT_TRUE(test::bit_equal(f.S_d[1], parse_scalar<float>(kSd1)));
  EXPECT_TRUE(test::bit_equal(f.S_d_Gamma, parse_scalar<float>(kSGamma)));
}

TEST(Deployment, GeneratedHeaderEqualsTheJsonPath) {
  constexpr auto header = imsmc_generated::make_pr_sector_continuous_gains();
  static_assert(header.validate() == production::Status::kOk, "generated gains are valid at compile time");
  const auto json = continuous_sector_gains<double, 2>(
      records_from_gains_json(load("paper1_continuous_certified_double_gains.json"), "g")[0]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(test::bit_equal(header.S[i], json.S[i]));
    EXPECT_TRUE(test::bit_equal(header.G[i], json.G[i]));
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(test::bit_equal(header.Delta[i][k], json.Delta[i][k]));
  }
  EXPECT_TRUE(test::bit_equal(header.SB, json.SB));
  // SB = B^T P B = 182.655^2 * P(1,1) with the vectors' P(1,1) (Q = diag(1, 0.1)):
  EXPECT_TRUE(test::bit_equal(header.SB, parse_scalar<double>("60.7408160900229871333075298299446454865321368")));
  std::ifstream in(std::string(IMSMC_GENERATED_DIR) + "/paper1_continuous_certified_double_gains.hpp");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(imsmc_generated::kSpecSha256), std::string::npos);
  EXPECT_NE(text.str().find("Generated by imsmc"), std::string::npos);
}

// Several generated headers share one translation unit: the include guards name the namespace,
// the scalar and the spec hash (the float and double headers of one spec used to share a
// guard), and --header-namespace keeps their factories apart.
TEST(Deployment, GeneratedHeadersInTheirOwnNamespacesShareATranslationUnit) {
  constexpr auto d = gains_a::make_pr_sector_discrete_gains();
  constexpr auto f = gains_b::inner::make_pr_sector_discrete_gains();
  static_assert(std::is_same_v<decltype(f.S_d[0]), const float&>);
  static_assert(std::is_same_v<decltype(d.S_d[0]), const double&>);
  const auto json_d = discrete_sector_gains<double, 2>(records_from_gains_json(load("paper1_discrete_double_gains.json"), "g")[0]);
  const auto json_f = discrete_sector_gains<float, 2>(records_from_gains_json(load("paper1_discrete_float_gains.json"), "g")[0]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(test::bit_equal(d.S_d[i], json_d.S_d[i]));
    EXPECT_TRUE(test::bit_equal(f.S_d[i], json_f.S_d[i]));
    EXPECT_TRUE(test::bit_equal(f.F[i], json_f.F[i]));
  }
  EXPECT_STREQ(gains_a::kSpecSha256, gains_b::inner::kSpecSha256);
}

TEST(Deployment, AHeaderNamespaceThatIsNotACppNameIsRejected) {
  const std::string dir = test::make_temp_dir("header-ns");
  for (const char* bad : {"1abc", "a::", "::a", "a-b", "__x", "_Upper", "a::b c", ""}) {
    const auto r = test::run_imsmc({"design", std::string(IMSMC_SOURCE_DIR) + "/oracle/specs/paper1-discrete.json",
                                    "--emit-header", dir + "/h.hpp", "--header-namespace", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.out.find("--header-namespace"), std::string::npos) << bad << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/h.hpp")) << bad;
  }
  std::filesystem::remove_all(dir);
}

TEST(Deployment, BlockControlRecordsCoverTheThreePaper2Cores) {
  const auto records = records_from_gains_json(load("paper2_block_control_double_gains.json"), "g");
  ASSERT_EQ(records.size(), 3u);
  const auto bc = block_control_gains<double>(records[0]);
  const auto obs = flux_load_observer_gains<double>(records[1]);
  const auto motor = motor_discrete_gains<double>(records[2]);
  EXPECT_EQ(bc.validate(), production::Status::kOk);
  EXPECT_EQ(obs.validate(), production::Status::kOk);
  EXPECT_EQ(motor.validate(), production::Status::kOk);
  // [P2 (5)-(8)]: c1 = 0.270658 (derived, no printed M), c2 = 0.0177838, a = 0.97582984;
  // those are printed rounded, so the tolerance is half a unit of the last printed digit.
  EXPECT_NEAR(bc.c1, 0.270658, 5e-7);
  EXPECT_NEAR(1.0 / bc.inv_c2, 0.0177838, 5e-8);
  EXPECT_NEAR(bc.a, 0.97582984, 5e-9);
  EXPECT_EQ(obs.l2, -0.5);
  EXPECT_TRUE(test::bit_equal(obs.c1, bc.c1));
}

}  // namespace
}  // namespace imsmc::oracle
