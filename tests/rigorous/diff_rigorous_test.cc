// diff --rigorous in process (docs/rigorous.md, "Proved verdicts: diff --rigorous"): the
// enclosures are taken at the very coefficients the bindings' productions hold; a production
// output moved by 2^-20 relative, a production on gains moved by 4096 ulps (fault injection) and
// a budget shrunk below the measured error are each caught as proved mismatches or exceeded
// budgets; correct samples are proved matches.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "diff/fault_injection.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/diff/diff_paper2.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/rigorous/deployed.hpp"

namespace {

using namespace imsmc::oracle;
using rigorous::GainsScalar;
using rigorous::Proof;

std::vector<std::unique_ptr<CoreBinding>> enclosed_bindings() {
  std::vector<std::unique_ptr<CoreBinding>> out;
  for (auto& b : make_bindings()) {
    if (b->enclosed()) out.push_back(std::move(b));
  }
  return out;
}

const rigorous::DeployedCoefficients& of(const std::map<std::string, rigorous::DeployedCoefficients>& m,
                                         const std::string& core) {
  return m.at(core);
}

// The coefficients prove_sample encloses at (the deployment record, rounded by the rigorous
// room) against the production gains the bindings hold (rounded by the deploy room), member by
// member, and against the eval path (deployed_coefficients of the spec text, designed anew).
template <typename F>
void expect_same_gains(GainsScalar scalar) {
  std::map<std::string, rigorous::DeployedCoefficients> record;
  for (const char* spec : {kPaper1DiscreteSpec, kPaper1ContinuousCertifiedSpec, kPaper2BlockControlSpec}) {
    for (const GainsRecord& r : paper_deployment(spec).records) {
      record[core_name(r.core)] = rigorous::deployed_coefficients(r, scalar);
      const rigorous::DeployedCoefficients fresh = rigorous::deployed_coefficients(parse_json_exact(spec), "", scalar, r.core);
      EXPECT_EQ(fresh.values, record[core_name(r.core)].values) << core_name(r.core) << ": the eval path's coefficients differ";
    }
  }
  const auto& d = *paper_deployment(kPaper1DiscreteSpec).gains<F>().pr_sector_discrete;
  const auto& c = *paper_deployment(kPaper1ContinuousCertifiedSpec).gains<F>().pr_sector_continuous;
  const DeployedGains<F>& p2 = paper_deployment(kPaper2BlockControlSpec).gains<F>();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(of(record, "pr_sector_discrete").at("S_d", i), double(d.S_d[i]));
    EXPECT_EQ(of(record, "pr_sector_discrete").at("F", i), double(d.F[i]));
    EXPECT_EQ(of(record, "pr_sector_continuous").at("S", i), double(c.S[i]));
    EXPECT_EQ(of(record, "pr_sector_continuous").at("G", i), double(c.G[i]));
  }
  EXPECT_EQ(of(record, "pr_sector_discrete").at("kd_over_abs_sg"), double(d.kd_over_abs_sg));
  const auto& b = *p2.block_control;
  const auto& o = *p2.flux_load_observer;
  const auto& m = *p2.motor_discrete;
  const auto& rb = of(record, "block_control");
  EXPECT_EQ(rb.at("c1"), double(b.c1));
  EXPECT_EQ(rb.at("inv_c1"), double(b.inv_c1));
  EXPECT_EQ(rb.at("a"), double(b.a));
  EXPECT_EQ(rb.at("u0_sq"), double(b.u0_sq));
  EXPECT_EQ(rb.at("sigma_over_T"), double(b.sigma_over_T));
  EXPECT_EQ(rb.at("k1"), double(b.k1));
  EXPECT_EQ(of(record, "flux_load_observer").at("l1"), double(o.l1));
  EXPECT_EQ(of(record, "flux_load_observer").at("c1"), double(o.c1));
  EXPECT_EQ(of(record, "motor_discrete").at("T_over_sigma"), double(m.T_over_sigma));
  EXPECT_EQ(of(record, "motor_discrete").at("phi_ii"), double(m.phi_ii));
}

TEST(DiffRigorous, EnclosesAtTheBindingsGains) {
  expect_same_gains<float>(GainsScalar::kFloat);
  expect_same_gains<double>(GainsScalar::kDouble);
}

TEST(DiffRigorous, CorrectSamplesAreProvedAndAMovedOutputIsAProvedMismatch) {
  for (const auto& b : enclosed_bindings()) {
    SCOPED_TRACE(b->core() + " " + b->scalar());
    int moved = 0;
    for (std::uint64_t i = 0; i < 24; ++i) {
      const SampleVerdict v = b->run_case(5, i);
      ASSERT_TRUE(v.claims) << "an enclosed binding gives claims";
      const SampleClaims claims = v.claims();
      const RigorousSample r = prove_sample(b->core(), b->scalar(), claims);
      if (v.verdict == Verdict::kMatch) {
        EXPECT_EQ(r.proof, Proof::kProvedMatch) << "case " << i;
      }
      if (r.proof != Proof::kProvedMatch) continue;
      EXPECT_TRUE(r.measured);
      EXPECT_LE(r.ratio, 1.0);
      // The largest output moved by 2^-20 relative: beyond its tolerance whenever that tolerance
      // is below 2^-21 of the value (the double cores; float tolerances can exceed 2^-20).
      std::size_t k = 0;
      for (std::size_t j = 1; j < claims.outputs.size(); ++j) {
        if (std::fabs(claims.outputs[j].production) > std::fabs(claims.outputs[k].production)) k = j;
      }
      const double y = claims.outputs[k].production;
      if (!(claims.outputs[k].tolerance_abs < Ref(std::ldexp(std::fabs(y), -21)))) continue;
      SampleClaims wrong = claims;
      wrong.outputs[k].production = y + std::ldexp(y, -20);
      const RigorousSample w = prove_sample(b->core(), b->scalar(), wrong);
      EXPECT_EQ(w.proof, Proof::kProvedMismatch) << "case " << i << ", " << claims.outputs[k].name;
      EXPECT_TRUE(w.exceeded);
      EXPECT_GT(w.ratio, 1.0);
      ++moved;
    }
    if (b->scalar() == "double") {
      EXPECT_GT(moved, 0) << "no double sample had an output to move";
    }
  }
}

TEST(DiffRigorous, AShrunkBudgetIsExceeded) {
  // The largest measured ratio of a correct campaign, r <= 1; the same samples with every
  // tolerance divided by 2/r claim a budget half the error measured: the ratio doubles past 1.
  const auto bindings = enclosed_bindings();
  const CampaignSummary s = run_campaign(bindings, "motor_discrete", 64, 3, Shard{}, 1, {}, true, true);
  ASSERT_EQ(s.results.size(), 2u);
  for (const CoreSummary& c : s.results) {
    ASSERT_TRUE(c.rigorous);
    EXPECT_EQ(c.rigorous->exceeded, 0u);
    const double r = c.rigorous->max_budget_ratio;
    ASSERT_GT(r, 0.0);
    ASSERT_LE(r, 1.0);
    const CoreBinding* b = select_bindings(bindings, "motor_discrete")[c.scalar == "float" ? 0 : 1];
    SampleClaims claims = b->run_case(3, c.rigorous->worst_index).claims();
    for (OutputCheck& o : claims.outputs) o.tolerance_abs *= Ref(r / 2);
    const RigorousSample shrunk = prove_sample(b->core(), b->scalar(), claims);
    EXPECT_TRUE(shrunk.exceeded) << c.scalar;
    EXPECT_NEAR(shrunk.ratio, 2.0, 1e-9) << c.scalar;
  }
}

TEST(DiffRigorous, InjectedFaultsAreProvedMismatchesAndExceedTheBudgets) {
  std::vector<std::unique_ptr<CoreBinding>> faulty;
  for (bool single : {true, false}) {
    faulty.push_back(make_pr_sector_discrete_binding(single, 4096));
    faulty.push_back(make_pr_sector_continuous_binding(single, 4096));
    faulty.push_back(make_block_control_binding(single, 4096, Paper2Perturbation::kInvC1));
    faulty.push_back(make_flux_load_observer_binding(single, 4096, Paper2Perturbation::kC1));
    faulty.push_back(make_motor_discrete_binding(single, 4096, Paper2Perturbation::kC1));
  }
  const CampaignSummary s = run_campaign(faulty, "all", 150, 4, Shard{}, 2, {}, true, true);
  ASSERT_EQ(s.results.size(), 10u);
  for (const CoreSummary& c : s.results) {
    ASSERT_TRUE(c.rigorous);
    EXPECT_GT(c.rigorous->proofs.proved_mismatch, 0u) << c.core << " " << c.scalar;
    EXPECT_GT(c.rigorous->max_budget_ratio, 1.0) << c.core << " " << c.scalar;
  }
  EXPECT_TRUE(s.any_mismatch());
  EXPECT_TRUE(s.any_budget_exceeded());
  EXPECT_EQ(s.to_json()["budgets"]["holds"], false);
}

}  // namespace
