// Proved verdicts of trace rows (declared in row_proof.hpp; docs/rigorous.md "Proved verdicts:
// check --rigorous"). Each output: prove_output(enclosure, external, tolerance), the tolerance
// being the plain check's for that output converted exactly (it is the claim judged). Each
// decision the row shows: prove_decision(law's decision, the row's, beyond), `beyond` when the
// enclosure of the decision's margin lies outside the plain check's rounding sensitivity of it.
// When the row took the other side of a certain decision its outputs belong to the other branch,
// which is not enclosed: the row's proof is then the decision's. Everything here compares exact
// rationals.
#include "row_proof.hpp"

#include <utility>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle::row_proof {
namespace {

using reference::Rational;
using rigorous::Decision;
using rigorous::exact;
using rigorous::DeployedCoefficients;
using rigorous::Interval;
using rigorous::Proof;

Json interval_json(const Interval& i) { return Json{{"lo", i.lo_text}, {"hi", i.hi_text}}; }

Decision decided(bool b) { return b ? Decision::kTrue : Decision::kFalse; }

/// The parts of one row's proof, combined; the entry of the first proved-mismatching part.
class Parts {
 public:
  Parts(const DeployedCoefficients& g, Json* entry) : float_(g.scalar == rigorous::GainsScalar::kFloat), entry_(entry) {}

  std::string hex(double v) const {
    return float_ ? reference::to_hex(static_cast<float>(v)) : reference::to_hex(v);
  }

  void output(const std::string& field, double external, const Interval& enclosure, const Ref& tolerance) {
    const Proof p = rigorous::prove_output(enclosure, exact(external), exact(tolerance));
    add(p, [&] {
      return Json{{"field", field},
                  {"kind", "output"},
                  {"external", hex(external)},
                  {"enclosure", interval_json(enclosure)},
                  {"tolerance", reference::to_decimal(tolerance, 4)},
                  {"tolerance_kind", "absolute (the plain check's tolerance of this output)"}};
    });
  }

  /// A decision the row shows (`produced`) against the law's; `margin` describes the enclosure
  /// of the margin's quantities, `sensitivity` the rounding sensitivity of the margin (text).
  void decision(const std::string& field, Json external, const std::string& name, Decision law, bool produced,
                bool beyond, Json margin, const std::string& sensitivity) {
    add(rigorous::prove_decision(law, produced, beyond), [&] {
      return Json{{"field", field},
                  {"kind", "decision"},
                  {"decision", name},
                  {"external", std::move(external)},
                  {"external_decision", produced},
                  {"law_decision", rigorous::decision_json(law)},
                  {"enclosure", std::move(margin)},
                  {"tolerance", sensitivity},
                  {"tolerance_kind", "decision sensitivity"}};
    });
  }

  Proof proof() const { return proof_; }

 private:
  template <typename MakeEntry>
  void add(Proof p, MakeEntry make_entry) {
    if (p == Proof::kProvedMismatch && entry_ != nullptr && entry_->is_null()) *entry_ = make_entry();
    proof_ = rigorous::combine(proof_, p);
  }

  bool float_;
  Json* entry_;
  Proof proof_ = Proof::kProvedMatch;
};

Json intervals_json(const std::vector<Interval>& v) {
  Json a = Json::array();
  for (const Interval& i : v) a.push_back(interval_json(i));
  return a;
}

}  // namespace

DeployedCoefficients gains(const Json& spec, const std::string& scalar, Core core) {
  const reference::ScopedDigits digits(kDefaultDigits);  // as `imsmc design --emit-gains` by default
  return rigorous::deployed_coefficients(spec, "", rigorous::read_gains_scalar(Json(scalar), "--scalar"), core);
}

Proof prove_sector(const DeployedCoefficients& g, bool continuous, const SectorRow& row, Json* entry) {
  const rigorous::SectorInput in{row.x, row.sigma_prev};
  const rigorous::EnclosedStep e = continuous ? rigorous::enclose_pr_sector_continuous(g, in)
                                              : rigorous::enclose_pr_sector_discrete(g, in);
  const Interval& u = e.output("u").values.front();
  const Decision in_sector = continuous ? Decision::kUndecided : e.decision("in_sector");
  // The active branch: sigma under hysteresis ([P1 (38)], both laws), else outside the sector.
  const bool hysteresis = continuous || g.hysteresis;
  const Decision law = hysteresis ? e.decision("sigma") : decided(in_sector == Decision::kFalse);
  const bool produced = continuous ? row.sigma_ext == 1 : row.u_ext != 0;  // discrete: told by u
  Parts parts(g, entry);
  if (law == decided(produced)) {
    parts.output("u", row.u_ext, u, produced ? row.tol_u : Ref(0));  // inactive: exactly 0, as the plain check
    return parts.proof();
  }
  // Discrete: a zero u within tolerance of the law's u does not tell the branches apart.
  if (!continuous && !produced &&
      rigorous::prove_output(u, Rational(0), exact(row.tol_u)) == Proof::kProvedMatch) {
    parts.output("u", 0.0, u, row.tol_u);
    return parts.proof();
  }
  const Interval& s = e.output("s").values.front();
  const Interval& delta = e.output("delta").values.front();
  const Rational sens = exact(row.sensitivity);
  const bool beyond = rigorous::sector_margin_beyond(s, delta, Rational(1), sens) &&
                      (!hysteresis || rigorous::sector_margin_beyond(s, delta, exact(g.at("alpha")), sens));
  parts.decision(continuous ? "sigma" : "u", continuous ? Json(row.sigma_ext) : Json(parts.hex(row.u_ext)),
                 continuous ? "sigma" : "active (u != 0)", law, produced, beyond,
                 Json{{"s", interval_json(s)}, {"delta", interval_json(delta)}},
                 reference::to_decimal(row.sensitivity, 4));
  return parts.proof();
}

Proof prove_block_control(const DeployedCoefficients& g, const BlockRow& row, Json* entry) {
  const rigorous::EnclosedStep e = rigorous::enclose_block_control(g, row.in);
  const rigorous::EnclosedOutput& u = e.output("u");
  Parts parts(g, entry);
  auto outputs = [&] {
    parts.output("u_alpha", row.u_ext[0], u.values[0], row.tol[0]);
    parts.output("u_beta", row.u_ext[1], u.values[1], row.tol[1]);
  };
  const bool fault_law = e.decision("flux_too_small") == Decision::kTrue;
  const bool fault_ext = row.u_ext[0] == 0 && row.u_ext[1] == 0;  // the core's fault output
  if (fault_law != fault_ext) {
    // A zero u within tolerance of the law's u does not tell the branches apart.
    const bool zero_fits = fault_ext && rigorous::prove_output(u.values[0], 0, exact(row.tol[0])) == Proof::kProvedMatch &&
                           rigorous::prove_output(u.values[1], 0, exact(row.tol[1])) == Proof::kProvedMatch;
    if (zero_fits) {
      outputs();
      return parts.proof();
    }
    const rigorous::FluxGuardMargins f =
        rigorous::flux_guard_margins(g, row.in.psi_alpha, row.in.psi_beta, row.in.i_alpha, row.in.i_beta);
    parts.decision("u", Json::array({parts.hex(row.u_ext[0]), parts.hex(row.u_ext[1])}), "flux_too_small",
                   decided(fault_law), fault_ext, f.beyond(), f.to_json(),
                   "enclosure.sensitivities");
    return parts.proof();
  }
  if (!fault_law) {
    const Decision sat = e.decision("saturated");
    // u within tolerance of the law's branch: the branch the row took is the law's or cannot be
    // told from it.
    if (sat != Decision::kUndecided) {
      Parts fits(g, nullptr);
      fits.output("u_alpha", row.u_ext[0], u.values[0], row.tol[0]);
      fits.output("u_beta", row.u_ext[1], u.values[1], row.tol[1]);
      if (fits.proof() == Proof::kProvedMatch) return Proof::kProvedMatch;
    }
    const std::vector<Interval>& u_eq = e.output("u_eq").values;
    const bool beyond = rigorous::saturation_margin_beyond(u_eq[0], u_eq[1], g.at("u0_sq"), exact(row.sensitivity));
    parts.decision("u", Json::array({parts.hex(row.u_ext[0]), parts.hex(row.u_ext[1])}), "saturated", sat,
                   row.external_saturated, beyond, Json{{"u_eq", intervals_json(e.output("u_eq").values)}},
                   reference::to_decimal(row.sensitivity, 4));
    // The other side of a certain decision: the outputs are of the branch not enclosed.
    if (sat != Decision::kUndecided && (sat == Decision::kTrue) != row.external_saturated) return parts.proof();
  }
  outputs();  // undecided saturation: against the hull of both branches
  return parts.proof();
}

Proof prove_observer(const DeployedCoefficients& g, const ObserverRow& row, Json* entry) {
  const rigorous::EnclosedStep e = rigorous::enclose_flux_load_observer(g, row.in);
  const std::vector<Interval>& psi = e.output("psi_hat").values;
  Parts parts(g, entry);
  parts.output("omega_hat_next", row.next[0], e.output("omega_hat").values.front(), row.tol[0]);
  parts.output("TL_hat_next", row.next[1], e.output("TL_hat").values.front(), row.tol[1]);
  parts.output("psi_hat_alpha_next", row.next[2], psi[0], row.tol[2]);
  parts.output("psi_hat_beta_next", row.next[3], psi[1], row.tol[3]);
  return parts.proof();
}

Json rigorous_report(const TraceTally& tally, const std::string& scalar) {
  Json j = tally.proofs.to_json();
  j["gains"] = scalar;
  j["what_is_proved"] =
      "proved_match: every output of the row lies within its stated tolerance (the plain check's, converted "
      "exactly; it is the claim judged) of the exact real value of the law the production core evaluates, at "
      "imsmc's deployed coefficients rounded once to the declared scalar (those `imsmc design --emit-gains` "
      "writes) and at the row's inputs taken exactly, and every decision the row shows is the exact one. "
      "proved_mismatch: an output is farther than its tolerance from every value the enclosure admits, or a "
      "decision differs from the exact one by more than the plain check's rounding sensitivity. undecided: "
      "neither (a decision within its rounding sensitivity whose sides differ, an undecided saturation, an "
      "enclosure straddling the tolerance edge). A controller whose coefficients are rounded otherwise is "
      "judged against imsmc's.";
  j["proved_mismatches_listed"] = tally.proved_mismatches.size();
  j["proved_mismatches"] = tally.proved_mismatches;
  return j;
}

}  // namespace imsmc::oracle::row_proof
