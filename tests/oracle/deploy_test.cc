// deploy() (oracle/deploy/deployment.hpp): one design per spec, its exact coefficients formed by
// the production builders at MpDyn. Checked against the reference's own transcription of the
// paper-2 constants ([P2 (1)], [P2 (5)-(8)], reference::paper2_constants) at the same precision,
// and the Gains field lists (production::for_each_field) against the records' layout.
#include <gtest/gtest.h>

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;

MpDyn exact(const GainsRecord& r, const char* name) { return reference::from_rational<MpDyn>(r.field(name).exact.at(0)); }

// Metric: |x - y| <= tol |y|. At d digits the builder's value and the reference's differ by a few
// roundings of each (relative 10^-d each) plus the cancellation of the reference's direct
// T - (1 - a)/alpha, log10(2/(alpha T)) = 1.9 digits for the paper (alpha T = 0.0245): a
// tolerance of 10^-(d-5) leaves three digits for the roundings.
void expect_close(const MpDyn& x, const MpDyn& y, const MpDyn& tol, const char* what) {
  EXPECT_LE(abs(x - y), tol * abs(y)) << what << ": " << x.str(30) << " vs " << y.str(30);
}

void check_paper2_coefficients(unsigned digits) {
  reference::ScopedDigits scoped(digits);
  const Deployment d = deploy(parse_json_exact(kPaper2BlockControlSpec), "");
  const auto& design = std::get<BlockControlDesign>(d.design);
  const auto& c = design.constants;  // the reference's transcription, [P2 (1)]
  const MpDyn T = design.spec.T_s, M = design.spec.motor.M, J = design.spec.motor.J;
  const MpDyn tol = pow(MpDyn(10), -static_cast<int>(digits) + 5);
  const GainsRecord& b = d.record(Core::kBlockControl);
  expect_close(exact(b, "a"), c.a, tol, "a");
  expect_close(exact(b, "c1"), c.c1, tol, "c1");
  expect_close(exact(b, "inv_c2"), MpDyn(1) / c.c2, tol, "inv_c2");
  expect_close(exact(b, "c_theta"), c.mu / c.alpha * (T - (MpDyn(1) - c.a) / c.alpha), tol, "c_theta");
  expect_close(exact(b, "m2"), (MpDyn(1) - c.a) * M * (MpDyn(1) - c.a) * M, tol, "m2");
  expect_close(exact(b, "phi_ii"), MpDyn(1) - T * c.gamma, tol, "phi_ii");
  expect_close(exact(b, "sigma_over_T"), c.sigma / T, tol, "sigma_over_T");
  const GainsRecord& m = d.record(Core::kMotorDiscrete);
  expect_close(exact(m, "T_over_sigma"), T / c.sigma, tol, "T_over_sigma");
  expect_close(exact(m, "c_load_theta"), T * T / (MpDyn(2) * J), tol, "c_load_theta");
  const GainsRecord& o = d.record(Core::kFluxLoadObserver);
  expect_close(exact(o, "m_i"), (MpDyn(1) - c.a) * M, tol, "m_i");
}

TEST(Deploy, Paper2CoefficientsAgreeWithTheReferenceTranscriptionAt50Digits) { check_paper2_coefficients(50); }

// At 200 digits the builders' series for T - (1 - a)/alpha runs past its 40 long double terms.
TEST(Deploy, Paper2CoefficientsAgreeWithTheReferenceTranscriptionAt200Digits) { check_paper2_coefficients(200); }

TEST(Deploy, RecordsByCoreAndTypedGainsOfEveryCore) {
  reference::ScopedDigits scoped(50);
  const Deployment d = deploy(parse_json_exact(kPaper2BlockControlSpec), "abc");
  EXPECT_EQ(d.spec_sha256, "abc");
  EXPECT_EQ(d.law, Law::kBlockControl);
  EXPECT_EQ(d.record(Core::kFluxLoadObserver).core, Core::kFluxLoadObserver);
  EXPECT_STREQ(core_name(d.record(Core::kFluxLoadObserver).core), "flux_load_observer");
  EXPECT_THROW(d.record(Core::kPrSectorDiscrete), NumericalError);
  EXPECT_TRUE(d.gains<float>().block_control && d.gains<double>().motor_discrete);
  EXPECT_FALSE(d.gains<double>().pr_sector_continuous);
  EXPECT_THROW(required(d.gains<double>().pr_sector_discrete, Core::kPrSectorDiscrete), InputError);
  // The typed Gains are the record rounded once (the same conversion a gains file takes).
  EXPECT_EQ(d.gains<double>().block_control->c_theta,
            reference::from_rational<double>(d.record(Core::kBlockControl).field("c_theta").exact[0]));
  const Deployment s = deploy(parse_json_exact(kPaper1DiscreteSpec), "");
  EXPECT_TRUE(s.gains<float>().pr_sector_discrete.has_value());
  EXPECT_TRUE(std::holds_alternative<reference::DiscreteSectorDesign<MpDyn>>(s.design));
}

// The number of scalars visited, and the names: every member of a Gains type is in its list
// once, checked against the type's size (all members are T but the flags, which take one slot of
// T each after padding).
template <typename G>
std::size_t visited_scalars(std::set<std::string>& names) {
  G g{};
  std::size_t count = 0;
  production::for_each_field(g, [&](const char* name, const auto& member) {
    EXPECT_TRUE(names.insert(name).second) << name;
    count += sizeof(member) / sizeof(double);
  });
  return count;
}

TEST(Deploy, EachGainsTypeListsEveryCoefficientOnce) {
  using Continuous = production::PrSectorContinuousGains<double, 2>;
  using Discrete = production::PrSectorDiscreteGains<double, 2>;
  std::set<std::string> a, b, c, d, e;
  EXPECT_EQ(visited_scalars<production::MotorDiscreteGains<double>>(a), sizeof(production::MotorDiscreteGains<double>) / 8);
  EXPECT_EQ(visited_scalars<production::FluxLoadObserverGains<double>>(b),
            sizeof(production::FluxLoadObserverGains<double>) / 8);
  EXPECT_EQ(visited_scalars<production::BlockControlGains<double>>(c), sizeof(production::BlockControlGains<double>) / 8 - 1);
  EXPECT_EQ(visited_scalars<Continuous>(d), sizeof(Continuous) / 8);
  EXPECT_EQ(visited_scalars<Discrete>(e), sizeof(Discrete) / 8 - 1);
  // The records deploy forms carry the same names, in the same order.
  reference::ScopedDigits scoped(50);
  const Deployment p = deploy(parse_json_exact(kPaper1ContinuousSpec), "");
  std::vector<std::string> record_names;
  for (const GainField& f : p.record(Core::kPrSectorContinuous).fields) record_names.push_back(f.name);
  EXPECT_EQ(record_names, (std::vector<std::string>{"S", "G", "SB", "Delta", "alpha"}));
}

// The cores' names are those a gains file carries (docs/cli.md, "Deployment gains"), each read back as its core.
TEST(Deploy, EveryCoreHasItsDocumentedNameAndIsFoundByIt) {
  const std::vector<std::string> documented{"pr_sector_continuous", "pr_sector_discrete", "block_control",
                                            "flux_load_observer", "motor_discrete"};
  ASSERT_EQ(kAllCores.size(), documented.size());
  for (std::size_t i = 0; i < kAllCores.size(); ++i) {
    EXPECT_EQ(core_name(kAllCores[i]), documented[i]);
    EXPECT_EQ(core_from_name(documented[i]), kAllCores[i]);
  }
  EXPECT_FALSE(core_from_name("unknown").has_value());
}

}  // namespace
}  // namespace imsmc::oracle
