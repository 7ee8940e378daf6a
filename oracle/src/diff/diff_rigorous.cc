// diff --rigorous (docs/rigorous.md, "Proved verdicts: diff --rigorous"): a one-step sample's
// claims (SampleClaims: the production's outputs with the plain judgement's tolerances, its
// decisions with their sensitivities) proved against the Arb enclosure of the deployed law at the
// same exact inputs, with the coefficients rounded from the very deployment record the binding's
// production gains are rounded from. Every comparison is between exact rationals.
//
// Inputs, decisions and sensitivities per core (SampleClaims order):
//   pr_sector_discrete   inputs x0, x1; decision in_sector (sensitivity of |s| - delta)
//   pr_sector_continuous inputs x0, x1, sigma_prev; decisions outside, inner, sigma
//                        (sensitivities of |s| - delta and |s| - alpha delta)
//   block_control        inputs omega, psi_alpha, psi_beta, i_alpha, i_beta, TL, Im_hat,
//                        omega_r[0..2], psi_r[0..2], observer (0/1); decisions saturated
//                        (sensitivity of ||u_eq|| - u0), flux_too_small
//   flux_load_observer   inputs omega, i_alpha, i_beta, omega_hat, TL_hat, psi_alpha, psi_beta
//   motor_discrete       inputs omega, psi_alpha, psi_beta, i_alpha, i_beta, theta, u_alpha,
//                        u_beta, TL
// A decision the production took differently from the law's certain decision is a proved
// mismatch only when the enclosed margin lies beyond the plain sensitivity (prove_decision);
// then the outputs of the branch it took cannot be judged against this enclosure and are left
// out (the sample is undecided, the plain judgement's boundary sample).
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

using reference::Rational;
using rigorous::Decision;
using rigorous::exact;
using rigorous::EnclosedStep;
using rigorous::Interval;
using rigorous::Proof;

// The deployed coefficients of `core` in the deployment of `spec`, rounded to the scalar.
const rigorous::DeployedCoefficients& coefficients(const char* spec, Core core, bool single, bool observer) {
  static std::mutex mutex;
  static std::map<std::tuple<std::string, Core, bool, bool>, rigorous::DeployedCoefficients> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_tuple(std::string(spec), core, single, observer);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  const GainsRecord* r = paper_deployment(spec).find(core);
  if (r == nullptr) throw NumericalError(std::string("diff --rigorous: the deployment has no ") + core_name(core) + " record");
  rigorous::DeployedCoefficients g =
      rigorous::deployed_coefficients(*r, single ? rigorous::GainsScalar::kFloat : rigorous::GainsScalar::kDouble);
  g.observer_mode = observer;
  return cache.emplace(key, std::move(g)).first->second;
}

// The plain judgement's output names -> (enclosure output, component).
std::pair<std::string, std::size_t> enclosure_name(const std::string& name) {
  static const std::map<std::string, std::pair<std::string, std::size_t>> kNames = {
      {"u_alpha", {"u", 0}},           {"u_beta", {"u", 1}},          {"u_eq_alpha", {"u_eq", 0}},
      {"u_eq_beta", {"u_eq", 1}},      {"S_alpha", {"S", 0}},         {"S_beta", {"S", 1}},
      {"omega_hat_next", {"omega_hat", 0}}, {"TL_hat_next", {"TL_hat", 0}},
      {"psi_hat_alpha_next", {"psi_hat", 0}}, {"psi_hat_beta_next", {"psi_hat", 1}}};
  const auto it = kNames.find(name);
  return it == kNames.end() ? std::make_pair(name, std::size_t{0}) : it->second;
}

// Proves every output but those in `skip` (their branch differs from the law's) and measures
// worst_error / tolerance when no output is skipped.
void prove_outputs(const EnclosedStep& step, const SampleClaims& c, std::initializer_list<const char*> skip,
                   RigorousSample& r) {
  r.measured = skip.size() == 0;
  for (const OutputCheck& o : c.outputs) {
    if (std::any_of(skip.begin(), skip.end(), [&](const char* s) { return o.name.rfind(s, 0) == 0; })) continue;
    const auto [name, k] = enclosure_name(o.name);
    const Interval& exact_value = step.output(name).values.at(k);
    double ratio = INFINITY;
    bool exceeded = true;
    if (!std::isfinite(o.production)) {
      r.proof = Proof::kProvedMismatch;
    } else {
      const Rational produced = exact(o.production), tol = exact(o.tolerance_abs);
      r.proof = rigorous::combine(r.proof, rigorous::prove_output(exact_value, produced, tol));
      const Rational err = rigorous::worst_error(exact_value, produced);
      exceeded = rigorous::compare_exact(err, tol) > 0;
      // The ratio is reported rounded: err rounded to 113 bits changes it by at most 2^-112 relative.
      const Ref err_q = reference::from_rational<Ref>(err);
      ratio = o.tolerance_abs > 0 ? static_cast<double>(Ref(err_q / o.tolerance_abs)) : (err_q > 0 ? INFINITY : 0.0);
    }
    if (!r.measured) continue;
    r.exceeded = r.exceeded || exceeded;
    if (ratio > r.ratio || r.worst_output.empty()) r.ratio = std::max(r.ratio, ratio), r.worst_output = o.name;
  }
}

Decision certain(bool b) { return b ? Decision::kTrue : Decision::kFalse; }

RigorousSample prove_sector(const SampleClaims& c, Core core, bool single) {
  const bool discrete = core == Core::kPrSectorDiscrete;
  const rigorous::DeployedCoefficients& g = coefficients(c.spec, core, single, false);
  rigorous::SectorInput in;
  in.x = {c.inputs.at(0), c.inputs.at(1)};
  if (!discrete) in.sigma_prev = c.inputs.at(2) != 0 ? 1 : 0;
  const EnclosedStep step = discrete ? enclose_pr_sector_discrete(g, in) : enclose_pr_sector_continuous(g, in);
  const Interval &s = step.output("s").values[0], &delta = step.output("delta").values[0];
  const bool outer = rigorous::sector_margin_beyond(s, delta, 1, exact(c.sensitivities.at(0)));
  RigorousSample r;
  if (discrete) {
    r.proof = rigorous::prove_decision(step.decision("in_sector"), c.decisions.at(0), outer);
  } else {
    const bool inner = rigorous::sector_margin_beyond(s, delta, exact(g.at("alpha")), exact(c.sensitivities.at(1)));
    r.proof = rigorous::combine(
        rigorous::prove_decision(certain(step.region == "outside"), c.decisions.at(0), outer),
        rigorous::combine(rigorous::prove_decision(certain(step.region == "inner"), c.decisions.at(1), inner),
                          rigorous::prove_decision(step.decision("sigma"), c.decisions.at(2), outer && inner)));
  }
  if (r.proof == Proof::kProvedMatch) {
    prove_outputs(step, c, {}, r);
  } else {
    prove_outputs(step, c, {"u"}, r);
  }
  return r;
}

RigorousSample prove_block_control(const SampleClaims& c, bool single) {
  const std::vector<double>& x = c.inputs;
  const rigorous::DeployedCoefficients& g = coefficients(c.spec, Core::kBlockControl, single, x.at(13) != 0);
  rigorous::BlockInput in;
  in.omega = x[0], in.psi_alpha = x[1], in.psi_beta = x[2], in.i_alpha = x[3], in.i_beta = x[4];
  in.TL = x[5], in.Im_hat = x[6];
  for (std::size_t j = 0; j < 3; ++j) in.omega_r[j] = x[7 + j], in.psi_r[j] = x[10 + j];
  const EnclosedStep step = enclose_block_control(g, in);
  RigorousSample r;
  // The flux guard's and the saturation's margins as check --rigorous measures them (proof.hpp).
  const bool flux_beyond = rigorous::flux_guard_margins(g, x[1], x[2], x[3], x[4]).beyond();
  r.proof = rigorous::prove_decision(step.decision("flux_too_small"), c.decisions.at(1), flux_beyond);
  if (r.proof != Proof::kProvedMatch) return r;  // the fault output against the law's, or the reverse
  const auto& ueq = step.output("u_eq").values;
  const bool sat_beyond = rigorous::saturation_margin_beyond(ueq.at(0), ueq.at(1), g.at("u0_sq"), exact(c.sensitivities.at(0)));
  r.proof = rigorous::prove_decision(step.decision("saturated"), c.decisions.at(0), sat_beyond);
  if (r.proof == Proof::kProvedMatch) {
    prove_outputs(step, c, {}, r);
  } else {
    prove_outputs(step, c, {"u_alpha", "u_beta"}, r);
  }
  return r;
}

RigorousSample prove_state_update(const SampleClaims& c, Core core, bool single) {
  const std::vector<double>& x = c.inputs;
  const rigorous::DeployedCoefficients& g = coefficients(c.spec, core, single, false);
  RigorousSample r;
  if (core == Core::kFluxLoadObserver) {
    const rigorous::ObserverInput in{x.at(0), x.at(1), x.at(2), x.at(3), x.at(4), x.at(5), x.at(6)};
    prove_outputs(enclose_flux_load_observer(g, in), c, {}, r);
  } else {
    const rigorous::MotorInput in{x.at(0), x.at(1), x.at(2), x.at(3), x.at(4), x.at(5), x.at(6), x.at(7), x.at(8)};
    prove_outputs(enclose_motor_discrete(g, in), c, {}, r);
  }
  return r;
}

}  // namespace

RigorousSample prove_sample(const std::string& core, const std::string& scalar, const SampleClaims& claims) {
  const bool single = scalar == "float";
  if (claims.spec == nullptr) throw NumericalError("diff --rigorous: " + core + " gave no claims");
  // The campaign registry names its cores (CoreBinding::core()): the name is read once, here.
  const std::optional<Core> known = core_from_name(core);
  if (!known) throw NumericalError("diff --rigorous: no enclosure of " + core);
  switch (*known) {
    case Core::kPrSectorDiscrete:
    case Core::kPrSectorContinuous: return prove_sector(claims, *known, single);
    case Core::kBlockControl: return prove_block_control(claims, single);
    case Core::kFluxLoadObserver:
    case Core::kMotorDiscrete: return prove_state_update(claims, *known, single);
  }
  throw NumericalError("diff --rigorous: no enclosure of " + core);
}

void RigorousSummary::add(std::uint64_t index, const RigorousSample& r, bool plain_boundary) {
  proofs.add(r.proof);
  if (r.proof == Proof::kUndecided && plain_boundary) ++undecided_at_boundary;
  if (r.proof == Proof::kProvedMismatch) first_proved_mismatch_index = std::min(first_proved_mismatch_index, index);
  if (!r.measured) return;
  ++measured;
  if (r.exceeded) ++exceeded;
  if (r.ratio > max_budget_ratio || (r.ratio == max_budget_ratio && index < worst_index)) {
    max_budget_ratio = r.ratio, worst_index = index, worst_output = r.worst_output;
  }
}

void RigorousSummary::add(const RigorousSummary& o) {
  proofs.add(o.proofs);
  undecided_at_boundary += o.undecided_at_boundary;
  measured += o.measured;
  exceeded += o.exceeded;
  first_proved_mismatch_index = std::min(first_proved_mismatch_index, o.first_proved_mismatch_index);
  if (o.worst_index != UINT64_MAX &&
      (o.max_budget_ratio > max_budget_ratio || (o.max_budget_ratio == max_budget_ratio && o.worst_index < worst_index))) {
    max_budget_ratio = o.max_budget_ratio, worst_index = o.worst_index, worst_output = o.worst_output;
  }
}

}  // namespace imsmc::oracle
