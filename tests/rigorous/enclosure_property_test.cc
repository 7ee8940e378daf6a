// The enclosures of the deployed laws contain independently computed values and meet the
// width bound, on generated inputs (RapidCheck) and generated sector designs.
//
// Metric and tolerance. The independent value is MPFR at 100 digits (laws_at_100_digits.hpp)
// from the same deployed coefficients; each of its at most ~80 operations rounds by <= 1e-100
// relative, and the largest amplification in these laws (sigma/T ~ 60 on a cancelling
// difference, 1/|Psi|^2 <= 1e6 at |Psi| >= 1e-3 Wb, |x| <= 1e3) keeps its error below
// 80 * 60 * 1e6 * 1e3 * 1e-100 < 1e-85 max(1, |value|). So the check is
//   lo - 1e-85 max(1, |v|) <= v <= hi + 1e-85 max(1, |v|),
// 45 orders below the enclosure's own width bound (hi - lo <= 1e-40 max(1, |v|)), which is
// checked exactly on the rational endpoints. A decision is compared when its MPFR margin
// exceeds the same tolerance.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <string>

#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/reference/errors.hpp"
#include "laws_at_100_digits.hpp"
#include "support/generators.hpp"

namespace imsmc::test::rigorous {
namespace {

namespace rig = oracle::rigorous;
using oracle::Json;

Mp to_mp(const reference::Rational& q) {
  return Mp(Mp(boost::multiprecision::numerator(q).str().c_str()) / Mp(boost::multiprecision::denominator(q).str().c_str()));
}

/// Checks containment and width of every output named in the MPFR step, and the decisions.
void check_step(const rig::EnclosedStep& e, const MpStep& ref, const std::string& what) {
  for (const auto& [key, v] : ref.values) {
    const auto open = key.find('[');
    const std::string name = key.substr(0, open);
    const std::size_t k = open == std::string::npos ? 0 : static_cast<std::size_t>(key[open + 1] - '0');
    const rig::EnclosedOutput& o = e.output(name);
    RC_ASSERT(k < o.values.size());
    const Mp lo = to_mp(o.values[k].lo), hi = to_mp(o.values[k].hi);
    const Mp scale = abs(v) > 1 ? Mp(abs(v)) : Mp(1);
    const Mp tol = Mp("1e-85") * scale;
    if (!(lo - tol <= v && v <= hi + tol)) {
      RC_FAIL(what + ": " + key + " = " + v.str(50) + " outside [" + o.values[k].lo_text + ", " + o.values[k].hi_text + "]");
    }
    if (!o.undecided_branch) {
      const reference::Rational width = o.values[k].hi - o.values[k].lo;
      if (!(to_mp(width) <= Mp("1e-40") * scale)) RC_FAIL(what + ": " + key + " wider than 1e-40: " + to_mp(width).str(5));
    }
  }
  for (const auto& [name, expected] : ref.decisions) {
    const rig::Decision d = e.decision(name);
    if (d == rig::Decision::kUndecided) continue;  // counted by the callers that expect none
    const auto m = ref.margins.find(name);
    if (m != ref.margins.end() && abs(m->second) <= Mp("1e-85")) continue;
    RC_ASSERT((d == rig::Decision::kTrue) == expected);
  }
}

double as_scalar(double v, rig::GainsScalar s) { return s == rig::GainsScalar::kFloat ? static_cast<double>(static_cast<float>(v)) : v; }

rc::Gen<rig::GainsScalar> gen_scalar() { return rc::gen::element(rig::GainsScalar::kFloat, rig::GainsScalar::kDouble); }

/// A value in [lo, hi], exactly a value of the scalar.
double gen_value(double lo, double hi, rig::GainsScalar s) { return as_scalar(*gen_real(lo, hi), s); }

Json discrete_spec(bool hysteresis) {
  Json spec = oracle::parse_json_exact(oracle::kPaper1DiscreteSpec);
  spec["Q"] = Json::array({Json::array({reference::to_hex(*gen_real(0.5, 200.0)), "0"}),
                           Json::array({"0", reference::to_hex(*gen_real(0.5, 200.0))})});
  spec["r"] = reference::to_hex(*gen_real(0.2, 0.95));
  spec["Kd"] = reference::to_hex(*gen_real(0.0, 0.5));
  if (hysteresis) spec["alpha"] = reference::to_hex(*gen_real(0.1, 0.9));
  return spec;
}

RC_GTEST_PROP(RigorousEnclosure, DiscreteSectorContainsTheReference, ()) {
  const rig::GainsScalar s = *gen_scalar();
  const bool hysteresis = *rc::gen::arbitrary<bool>();
  rig::DeployedCoefficients g;
  try {
    g = rig::deployed_coefficients(discrete_spec(hysteresis), "spec", s, oracle::Core::kPrSectorDiscrete);
  } catch (const InputError&) {
    RC_DISCARD("spec does not design");
  }
  rig::SectorInput in;
  for (std::size_t i = 0; i < g.n; ++i) in.x.push_back(gen_value(-5.0, 5.0, s));
  in.sigma_prev = hysteresis ? *rc::gen::inRange(0, 2) : 0;
  const rig::EnclosedStep e = rig::enclose_pr_sector_discrete(g, in);
  RC_ASSERT(e.decision("in_sector") != rig::Decision::kUndecided);
  check_step(e, mp_sector(MpCoefficients(g), in.x, true, in.sigma_prev), "pr_sector_discrete");
}

RC_GTEST_PROP(RigorousEnclosure, ContinuousSectorContainsTheReference, ()) {
  const rig::GainsScalar s = *gen_scalar();
  const char* spec = *rc::gen::element(oracle::kPaper1ContinuousSpec, oracle::kPaper1ContinuousCertifiedSpec);
  const rig::DeployedCoefficients g =
      rig::deployed_coefficients(oracle::parse_json_exact(spec), "spec", s, oracle::Core::kPrSectorContinuous);
  rig::SectorInput in;
  // Small states too, so that all three regions are reached.
  const double scale = *rc::gen::element(1e-3, 1.0, 50.0);
  for (std::size_t i = 0; i < g.n; ++i) in.x.push_back(gen_value(-scale, scale, s));
  in.sigma_prev = *rc::gen::inRange(0, 2);
  const rig::EnclosedStep e = rig::enclose_pr_sector_continuous(g, in);
  RC_ASSERT(e.decision("sigma") != rig::Decision::kUndecided);
  check_step(e, mp_sector(MpCoefficients(g), in.x, false, in.sigma_prev), "pr_sector_continuous");
}

rig::DeployedCoefficients paper2(oracle::Core core, rig::GainsScalar s, bool observer) {
  Json spec = oracle::parse_json_exact(oracle::kPaper2BlockControlSpec);
  if (observer) spec["mode"] = "observer";
  return rig::deployed_coefficients(spec, "spec", s, core);
}

RC_GTEST_PROP(RigorousEnclosure, BlockControlContainsTheReference, ()) {
  const rig::GainsScalar s = *gen_scalar();
  const rig::DeployedCoefficients g = paper2(oracle::Core::kBlockControl, s, *rc::gen::arbitrary<bool>());
  rig::BlockInput in;
  // Fluxes down to below the guard psi2_min; references anywhere, or near the state (small
  // errors, so that both saturation branches are reached).
  const double flux = *rc::gen::element(1e-4, 1.0);
  const double current = *rc::gen::element(0.1, 10.0);
  const bool near = *rc::gen::arbitrary<bool>();
  in.omega = gen_value(-150.0, 150.0, s);
  in.psi_alpha = gen_value(-flux, flux, s);
  in.psi_beta = gen_value(-flux, flux, s);
  in.i_alpha = gen_value(-current, current, s);
  in.i_beta = gen_value(-current, current, s);
  in.TL = gen_value(-5.0, 5.0, s);
  in.Im_hat = gen_value(0.0, 10.0, s);
  const double psi2 = in.psi_alpha * in.psi_alpha + in.psi_beta * in.psi_beta;
  for (std::size_t k = 0; k < 3; ++k) {
    in.omega_r[k] = near ? as_scalar(in.omega + *gen_real(-0.1, 0.1), s) : gen_value(-150.0, 150.0, s);
    in.psi_r[k] = near ? as_scalar(psi2 * (1 + *gen_real(-1e-3, 1e-3)), s) : gen_value(0.0, 1.0, s);
  }
  const rig::EnclosedStep e = rig::enclose_block_control(g, in);
  RC_ASSERT(e.decision("flux_too_small") != rig::Decision::kUndecided);
  RC_CLASSIFY(e.decision("saturated") == rig::Decision::kTrue, "saturated");
  RC_CLASSIFY(e.decision("flux_too_small") == rig::Decision::kTrue, "flux too small");
  check_step(e, mp_block(MpCoefficients(g), in), "block_control");
}

RC_GTEST_PROP(RigorousEnclosure, ObserverContainsTheReference, ()) {
  const rig::GainsScalar s = *gen_scalar();
  const rig::DeployedCoefficients g = paper2(oracle::Core::kFluxLoadObserver, s, false);
  const rig::ObserverInput in{gen_value(-150.0, 150.0, s), gen_value(-10.0, 10.0, s), gen_value(-10.0, 10.0, s),
                              gen_value(-150.0, 150.0, s), gen_value(-5.0, 5.0, s),   gen_value(-1.0, 1.0, s),
                              gen_value(-1.0, 1.0, s)};
  check_step(rig::enclose_flux_load_observer(g, in), mp_observer(MpCoefficients(g), in), "flux_load_observer");
}

RC_GTEST_PROP(RigorousEnclosure, MotorContainsTheReference, ()) {
  const rig::GainsScalar s = *gen_scalar();
  const rig::DeployedCoefficients g = paper2(oracle::Core::kMotorDiscrete, s, false);
  const rig::MotorInput in{gen_value(-150.0, 150.0, s), gen_value(-1.0, 1.0, s),   gen_value(-1.0, 1.0, s),
                           gen_value(-10.0, 10.0, s),   gen_value(-10.0, 10.0, s), gen_value(-1e3, 1e3, s),
                           gen_value(-400.0, 400.0, s), gen_value(-400.0, 400.0, s), gen_value(-5.0, 5.0, s)};
  check_step(rig::enclose_motor_discrete(g, in), mp_motor(MpCoefficients(g), in), "motor_discrete");
}

}  // namespace
}  // namespace imsmc::test::rigorous

namespace imsmc::test::rigorous {
namespace {

// Saturation near its boundary: the deployed u0^2 replaced by the largest double below this
// sample's ||u_eq||^2 (by the MPFR law), so the margin is about one ulp of u0^2, ~1e-16
// relative. At the default schedule the decision is certain and true (the margin is far above
// the tolerance); with the working precision capped at 24 bits (balls ~1e-7 wide) it is
// undecided and u is the hull of both branches: it contains u_eq and u0 u_eq / ||u_eq||.
TEST(RigorousEnclosure, SaturationNearItsBoundaryIsUndecidedAtLowPrecisionAndHullsBothBranches) {
  const reference::ScopedDigits digits(50);
  rig::DeployedCoefficients g = paper2(oracle::Core::kBlockControl, rig::GainsScalar::kDouble, false);
  rig::BlockInput in;
  in.omega = 10, in.psi_alpha = 0.5, in.psi_beta = -0.25, in.i_alpha = 1.5, in.i_beta = -2, in.TL = 0.5, in.Im_hat = 1;
  in.omega_r = {20, 20, 20};
  in.psi_r = {0.25, 0.25, 0.25};
  const MpStep base = mp_block(MpCoefficients(g), in);
  const Mp n2 = base.margins.at("saturated") + g.at("u0_sq");
  double u0_sq = static_cast<double>(n2);
  if (Mp(u0_sq) >= n2) u0_sq = std::nextafter(u0_sq, 0.0);
  g.values["u0_sq"] = {u0_sq};
  g.values["u0"] = {std::sqrt(u0_sq)};
  const MpStep ref = mp_block(MpCoefficients(g), in);
  ASSERT_TRUE(ref.decisions.at("saturated"));
  ASSERT_LT(ref.margins.at("saturated"), Mp("1e-10") * n2);
  const rig::EnclosedStep full = rig::enclose_block_control(g, in);
  EXPECT_EQ(full.decision("saturated"), rig::Decision::kTrue);
  rig::EncloseOptions low;
  low.start_bits = low.max_bits = 24;
  const rig::EnclosedStep capped = rig::enclose_block_control(g, in, low);
  EXPECT_EQ(capped.decision("saturated"), rig::Decision::kUndecided);
  const rig::EnclosedOutput& u = capped.output("u");
  EXPECT_TRUE(u.undecided_branch);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string at = "[" + std::to_string(k) + "]";
    for (const Mp& v : {ref.values.at("u_eq" + at), ref.values.at("u" + at)}) {
      EXPECT_TRUE(to_mp(u.values[k].lo) <= v && v <= to_mp(u.values[k].hi)) << v.str(30) << " " << u.values[k].lo_text;
    }
  }
}

}  // namespace
}  // namespace imsmc::test::rigorous
