// PR-sector laws ([P1 (38)], [P1 (39)], [P1 (47)]) against the independent reference vectors
// (tests/data/reference-vectors.jsonl: 60-digit mpmath transcription made outside the project).
// The design records are built from the vectors' own 45-digit paper-1 design values, so these
// tests exercise the laws alone, whatever the state of the design core.
// Tolerance: the vectors' stated 1e-30 (relative, max-norm per field). The 45-digit design data
// carry relative errors <= 5e-46, which the laws amplify at most by the cancellation in
// S Phi x + Kd sign() delta (|u| vs its terms: at most ~1e3 on these vectors), far below 1e-30.
#include <gtest/gtest.h>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "law_vectors.hpp"

namespace imsmc::test::laws {
namespace {

using reference::Mp50;
using reference::MpDyn;
using reference::Vec;

// check(v, x) for each of the 5 vectors of the step op `op`, whose spec must be design_v's; x is
// the vector's state, read exactly.
template <typename Check>
void for_each_step_vector(const std::string& op, const VectorLine& design_v, Check check) {
  const auto vectors = load_vectors(op);
  ASSERT_EQ(vectors.size(), 5u);
  for (const auto& v : vectors) {
    ASSERT_EQ(v.request.at("spec"), design_v.request.at("spec")) << "vector line " << v.line_number;
    check(v, oracle::read_vector<Mp50>(v.request.at("x"), "x"));
  }
}

TEST(PrSectorDiscreteVectors, LawAsPrintedMatchesEveryVector) {
  const reference::ScopedDigits digits(50);  // for reading the expectations
  const VectorLine design_v = design_vector("pr_sector_discrete", "100");
  const auto design = discrete_design_from<Mp50>(design_v);
  for_each_step_vector("pr_sector_discrete.step", design_v, [&](const VectorLine& v, const Vec<Mp50>& x) {
    const auto step = reference::pr_sector_discrete_step(design, x);
    const Json actual = pr_sector_discrete_outputs(step);
    expect_fields_match(actual, v.expected, v.tolerance, "line " + std::to_string(v.line_number));
    EXPECT_EQ(step.sigma, step.in_sector ? 0 : 1);
  });
}

TEST(PrSectorContinuousVectors, LawWithHysteresisMatchesEveryVector) {
  const reference::ScopedDigits digits(50);
  const VectorLine design_v = design_vector("pr_sector_continuous", "0.1");
  const auto design = continuous_design_from<Mp50>(design_v);
  for_each_step_vector("pr_sector_continuous.step", design_v, [&](const VectorLine& v, const Vec<Mp50>& x) {
    const int sigma_prev = oracle::read_flag(v.request.at("sigma_prev"), "sigma_prev");
    const auto step = reference::pr_sector_continuous_step(design, x, sigma_prev);
    const Json actual = pr_sector_continuous_outputs(step);
    expect_fields_match(actual, v.expected, v.tolerance, "line " + std::to_string(v.line_number));
  });
}

// The vectors' outer-band cases all come with sigma_prev = 0; the other branch of the
// hysteresis (stay on in the band) is checked against the law's formula (39) evaluated here.
TEST(PrSectorContinuousVectors, OuterBandKeepsThePreviousSigma) {
  const reference::ScopedDigits digits(50);
  const auto design = continuous_design_from<Mp50>(design_vector("pr_sector_continuous", "0.1"));
  reference::Vec<Mp50> x(2);
  x << Mp50("3.9129"), Mp50("-5.3165");  // the outer-band state of vector line 27
  const auto off = reference::pr_sector_continuous_step(design, x, 0);
  const auto on = reference::pr_sector_continuous_step(design, x, 1);
  EXPECT_EQ(off.region, reference::SectorRegion::kOuter);
  EXPECT_EQ(on.region, reference::SectorRegion::kOuter);
  EXPECT_EQ(off.sigma, 0);
  EXPECT_EQ(on.sigma, 1);
  EXPECT_EQ(off.u, Mp50(0));
  // (39) by hand: u = -(S A x + K s)/SB with S A = [0, S0 - 0.1 S1] for A = [[0,1],[0,-0.1]].
  const Mp50 s = design.S(0) * x(0) + design.S(1) * x(1);
  const Mp50 SAx = (design.S(0) - Mp50("0.1") * design.S(1)) * x(1);
  const Mp50 expected = -(SAx + Mp50(45) * s) / design.SB;
  using std::abs;
  // Two evaluations of the same 3-term expression in different association: a few ulps of
  // the largest term (|S A x| ~ 6, |K s| ~ 100) -> 1e-45 absolute is ~1e4 ulps of slack.
  EXPECT_LE(abs(on.u - expected), Mp50("1e-45"));
  EXPECT_GT(on.margin_inner, 0);
  EXPECT_LE(on.margin_sector, 0);
}

TEST(PrSectorLaws, RejectsBadInput) {
  const auto design = continuous_design_from<double>(design_vector("pr_sector_continuous", "100"));
  reference::Vec<double> x3(3);
  x3 << 1, 2, 3;
  EXPECT_THROW(reference::pr_sector_continuous_step(design, x3, 0), ::imsmc::InputError);
  reference::Vec<double> x(2);
  x << 1, 2;
  EXPECT_THROW(reference::pr_sector_continuous_step(design, x, 2), ::imsmc::InputError);
  const auto d = discrete_design_from<double>(design_vector("pr_sector_discrete", "100"));
  EXPECT_THROW(reference::pr_sector_discrete_step(d, x3), ::imsmc::InputError);
}

}  // namespace
}  // namespace imsmc::test::laws
