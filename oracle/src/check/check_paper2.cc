// `imsmc check` for paper-2 traces (block_control, flux_load_observer).
//
// Tolerance (external code need not share the production's operation order): for every output,
//   tol = 4 E + 2^-100 (1 + |y|),
// E the running-error bound of the production's operation sequence for that output
// (oracle/paper2_budget.hpp, evaluated at Float128 at the row's exact inputs with the spec's
// exact coefficients, each rounded once to the declared scalar). The documented safety factor 4
// covers a different but equally conditioned evaluation order of the same formulas (other
// association of the sums, separate reciprocals of |Psi|^2 and |Psi_{k+1}|^2, c1 applied by
// division instead of 1/c1): each such change alters the count of roundings on a term by at most
// a factor of about 2 and the bound is first order in them; an implementation of a different
// formula is meant to fail. Saturation (block control): margin ||u_eq|| - u0 with sensitivity
// 4 (E(||u_eq||) + gamma_2 u0); within it the row is `boundary` and u is checked against the
// branch the external code took (the branch whose reference value its u is closer to).
// With --rigorous the same rows, tolerances and sensitivity are judged against the enclosures
// of the deployed laws (row_proof.hpp).
#include "imsmc/oracle/check/trace_check.hpp"

#include <algorithm>
#include <memory>
#include <utility>
#include <optional>

#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/diff/diff_paper2.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/observers.hpp"
#include "row_proof.hpp"

namespace imsmc::oracle {
namespace {

constexpr const char* kBasis = "4 x paper2_budget running error of the production sequence + 2^-100(1+|y|)";

template <typename F>
OutputCheck external_check(const char* name, F y_hat, const Ref& y_ref, const budget::Er<F>& ev) {
  const Ref tol = 4 * ev.e + ldexp(Ref(1) + abs(y_ref), -100);
  return check_output<F>(name, y_hat, y_ref, tol, kBasis);
}

double worst_ulps(const std::vector<OutputCheck>& checks) {
  double worst = 0;
  for (const OutputCheck& c : checks) worst = std::max(worst, c.error_ulps);
  return worst;
}

/// The report entry of a mismatching row: the first output out of tolerance, every output.
template <typename F>
Json mismatch_entry(const TraceRow& row, const std::vector<OutputCheck>& checks, const Json& extra) {
  const OutputCheck* bad = &checks.front();
  for (const OutputCheck& c : checks) {
    if (!c.ok) {
      bad = &c;
      break;
    }
  }
  Json j{{"k", row.k},
         {"line", row.line},
         {"field", bad->name},
         {"external", reference::to_hex(static_cast<F>(bad->production))},
         {"reference", reference::to_hex(static_cast<F>(bad->reference))},
         {"reference_decimal", reference::to_decimal(bad->reference, 25)},
         {"tolerance", reference::to_decimal(bad->tolerance_abs, 4)},
         {"tolerance_kind", "absolute"},
         {"tolerance_basis", kBasis}};
  Json outputs = Json::object();
  for (const OutputCheck& c : checks) outputs[c.name] = c.to_json();
  j["outputs"] = outputs;
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

const std::vector<std::string> kBlockControlColumns = {
    "k",      "omega",    "psi_alpha", "psi_beta", "i_alpha",  "i_beta",  "theta",   "TL",     "Im_hat",
    "omega_r0", "omega_r1", "omega_r2", "psi_r0",  "psi_r1",   "psi_r2",  "u_alpha", "u_beta"};
const std::vector<std::string> kObserverColumns = {
    "k",          "omega",       "i_alpha",       "i_beta",        "u_alpha",           "u_beta",
    "omega_hat",  "TL_hat",      "psi_hat_alpha", "psi_hat_beta",  "omega_hat_next",    "TL_hat_next",
    "psi_hat_alpha_next", "psi_hat_beta_next"};

/// Column indices by name, resolved once.
struct Columns {
  const TraceReader& reader;
  std::vector<std::size_t> index;
  Columns(const TraceReader& r, const std::vector<std::string>& names) : reader(r) {
    r.require(names);
    for (const std::string& n : names) index.push_back(r.column(n));
  }
  template <typename F>
  F value(const TraceRow& row, std::size_t i) const {
    return cell_value<F>(reader, row, index[i]);
  }
};

template <typename F>
std::optional<rigorous::DeployedCoefficients> rigorous_gains(bool rigorous, const Json& spec, Core core) {
  if (!rigorous) return std::nullopt;
  return row_proof::gains(spec, std::is_same_v<F, float> ? "float" : "double", core);
}

/// What the paper-2 judges of one check share, formed once: the spec and the reference's
/// constants ([P2 (1)], [P2 (5)-(8)]) at Float128, the judge's own precision, and the
/// deployment's exact coefficients (paper2_coefficients: the budgets' values).
struct Paper2Judging {
  reference::BlockControlSpec<Ref> spec;
  reference::Paper2Constants<Ref> constants;
  budget::Paper2Coefficients coefficients;
};

/// Paper2Judging made by the first judge that asks, after its columns are checked (so a trace
/// judged by both cores reports the same first error as when each judge formed its own).
class Paper2JudgingOnce {
 public:
  explicit Paper2JudgingOnce(const Json& spec) : spec_(spec) {}
  std::shared_ptr<const Paper2Judging> get() {
    if (!made_) {
      auto spec = read_block_control_spec<Ref>(spec_);
      auto constants = reference::paper2_constants(spec.motor, spec.T_s);
      made_ = std::make_shared<const Paper2Judging>(
          Paper2Judging{std::move(spec), std::move(constants), paper2_coefficients(spec_)});
    }
    return made_;
  }

 private:
  const Json& spec_;
  std::shared_ptr<const Paper2Judging> made_;
};

/// The proved-mismatch entry of a row gets its k and line.
void locate(const TraceRow& row, RowDetail* detail) {
  if (detail == nullptr || detail->proved_mismatch.is_null()) return;
  detail->proved_mismatch["k"] = row.k;
  detail->proved_mismatch["line"] = row.line;
}

template <typename F>
class BlockControlJudge {
 public:
  BlockControlJudge(const Json& spec_json, const TraceReader& reader, bool rigorous, Paper2JudgingOnce& judging)
      : cols_(reader, kBlockControlColumns),
        j_(judging.get()),
        observer_(j_->spec.mode == reference::BlockControlMode::kObserver),
        gains_(rigorous_gains<F>(rigorous, spec_json, Core::kBlockControl)) {}

  RowJudgement operator()(const TraceRow& row, RowDetail* detail) const {
    // Columns in kBlockControlColumns order: 0 k, 1 omega, 2 psi_alpha, 3 psi_beta, 4 i_alpha,
    // 5 i_beta, 6 theta, 7 TL, 8 Im_hat, 9-11 omega_r0..2, 12-14 psi_r0..2, 15 u_alpha, 16 u_beta.
    auto val = [&](std::size_t i) { return Ref(cols_.value<F>(row, i)); };
    budget::BlockControlPoint p;
    p.omega = val(1), p.psi_alpha = val(2), p.psi_beta = val(3);
    p.i_alpha = val(4), p.i_beta = val(5), p.TL = val(7), p.im_hat = val(8);
    p.omega_r = {val(9), val(10), val(11)};
    p.psi_r = {val(12), val(13), val(14)};
    (void)val(6);  // validated; the law does not use the angle
    const F ua = cols_.value<F>(row, 15), ub = cols_.value<F>(row, 16);
    // |Psi_k| = 0 or a predicted |Psi_{k+1}| = 0 is where the law is undefined: the reference
    // throws InputError("singular_flux"); name the row.
    reference::BlockControlStep<Ref> r;
    try {
      r = reference_block_control_step(j_->spec, j_->constants, p);
    } catch (const InputError& e) {
      throw InputError("singular_flux", cols_.reader.field(row, cols_.index[2]), e.what());
    }
    const auto ev = budget::block_control_budget<F>(j_->coefficients, observer_, p);
    const Ref u0 = j_->spec.u0;
    const Ref sens = 4 * (ev.ueq_norm.e + Ref(gamma_n<F>(2)) * u0);
    const std::array<Ref, 2> u_sat{u0 * r.u_eq(0) / r.u_eq_norm, u0 * r.u_eq(1) / r.u_eq_norm};
    const std::array<Ref, 2> u_lin{r.u_eq(0), r.u_eq(1)};
    const bool near = abs(r.margin_saturation) <= sens;
    // The branch the external code took: the one whose reference value its u is closer to.
    auto dist = [&](const std::array<Ref, 2>& y) { return abs(Ref(ua) - y[0]) + abs(Ref(ub) - y[1]); };
    const bool ext_sat = near ? dist(u_sat) < dist(u_lin) : r.saturated;
    const auto& y = ext_sat ? u_sat : u_lin;
    const auto& e = ext_sat ? ev.u_sat : ev.u_eq;
    const std::vector<OutputCheck> checks = {external_check<F>("u_alpha", ua, y[0], e[0]),
                                             external_check<F>("u_beta", ub, y[1], e[1])};
    const bool ok = checks[0].ok && checks[1].ok;
    const Verdict v = classify(ok, near, /*same_branch=*/true);  // the branch is judged through u
    Json* proof_entry = detail != nullptr ? &detail->proved_mismatch : nullptr;
    const rigorous::Proof proof =
        gains_ ? prove(row, checks, sens, dist(u_sat) < dist(u_lin), proof_entry) : rigorous::Proof::kProvedMatch;
    locate(row, detail);
    if (detail != nullptr) {
      detail->mismatch = mismatch_entry<F>(
          row, checks,
          Json{{"core", "block_control"},
               {"mode", observer_ ? "observer" : "full_state"},
               {"decision", DecisionMargin{"saturated: ||u_eq|| - u0", r.margin_saturation, sens}.to_json()},
               {"reference_saturated", r.saturated}});
    }
    return {v, worst_ulps(checks), proof};
  }

 private:
  /// The row against the enclosure of the deployed law, with the plain tolerances of u (of the
  /// branch judged), the saturation sensitivity and the branch whose reference u is closer.
  rigorous::Proof prove(const TraceRow& row, const std::vector<OutputCheck>& checks, const Ref& sens, bool ext_sat,
                        Json* entry) const {
    auto d = [&](std::size_t i) { return static_cast<double>(cols_.value<F>(row, i)); };
    row_proof::BlockRow b;
    b.in.omega = d(1), b.in.psi_alpha = d(2), b.in.psi_beta = d(3), b.in.i_alpha = d(4), b.in.i_beta = d(5);
    b.in.TL = d(7), b.in.Im_hat = d(8);
    b.in.omega_r = {d(9), d(10), d(11)};
    b.in.psi_r = {d(12), d(13), d(14)};
    b.u_ext = {d(15), d(16)};
    b.tol = {checks[0].tolerance_abs, checks[1].tolerance_abs};
    b.sensitivity = sens;
    b.external_saturated = ext_sat;
    return row_proof::prove_block_control(*gains_, b, entry);
  }

  Columns cols_;
  std::shared_ptr<const Paper2Judging> j_;
  bool observer_;
  std::optional<rigorous::DeployedCoefficients> gains_;  // --rigorous
};

template <typename F>
class ObserverJudge {
 public:
  ObserverJudge(const Json& spec_json, const TraceReader& reader, bool rigorous, Paper2JudgingOnce& judging)
      : cols_(reader, kObserverColumns),
        j_(judging.get()),
        gains_(rigorous_gains<F>(rigorous, spec_json, Core::kFluxLoadObserver)) {}

  RowJudgement operator()(const TraceRow& row, RowDetail* detail) const {
    // Columns in kObserverColumns order: 1 omega, 2 i_alpha, 3 i_beta, 4-5 u, 6 omega_hat,
    // 7 TL_hat, 8-9 psi_hat, 10-13 the *_next outputs.
    auto val = [&](std::size_t i) { return cols_.value<F>(row, i); };
    const F w = val(1), ia = val(2), ib = val(3), wh = val(6), tl = val(7), pa = val(8), pb = val(9);
    (void)val(4), (void)val(5);  // validated; [P2 (15)] does not use the voltage
    reference::AlphaBetaVec<Ref> i;
    i << Ref(ia), Ref(ib);
    reference::FluxLoadEstimate<Ref> est{Ref(wh), Ref(tl), {}};
    est.psi_hat << Ref(pa), Ref(pb);
    const auto r = reference::flux_load_observer_step(j_->spec, j_->constants, Ref(w), i, est);
    const auto ev =
        budget::observer_budget<F>(j_->coefficients, Ref(w), Ref(ia), Ref(ib), Ref(wh), Ref(tl), Ref(pa), Ref(pb));
    const std::vector<OutputCheck> checks = {external_check<F>("omega_hat_next", val(10), r.omega_hat, ev[0]),
                                             external_check<F>("TL_hat_next", val(11), r.TL_hat, ev[1]),
                                             external_check<F>("psi_hat_alpha_next", val(12), r.psi_hat(0), ev[2]),
                                             external_check<F>("psi_hat_beta_next", val(13), r.psi_hat(1), ev[3])};
    bool ok = true;
    for (const OutputCheck& c : checks) ok = ok && c.ok;
    rigorous::Proof proof = rigorous::Proof::kProvedMatch;
    if (gains_) {
      row_proof::ObserverRow o;
      o.in = {w, ia, ib, wh, tl, pa, pb};
      for (std::size_t k = 0; k < 4; ++k) o.next[k] = val(10 + k), o.tol[k] = checks[k].tolerance_abs;
      proof = row_proof::prove_observer(*gains_, o, detail != nullptr ? &detail->proved_mismatch : nullptr);
    }
    locate(row, detail);
    if (detail != nullptr) detail->mismatch = mismatch_entry<F>(row, checks, Json{{"core", "flux_load_observer"}});
    return {ok ? Verdict::kMatch : Verdict::kMismatch, worst_ulps(checks), proof};
  }

 private:
  Columns cols_;
  std::shared_ptr<const Paper2Judging> j_;
  std::optional<rigorous::DeployedCoefficients> gains_;  // --rigorous
};

/// Both cores on one row: the worse verdict and proof; a mismatch (a proved mismatch) is
/// reported on the core that failed (the block control first).
RowJudge both(RowJudge controller, RowJudge observer) {
  return [controller, observer](const TraceRow& row, RowDetail* detail) {
    const RowJudgement a = controller(row, nullptr), b = observer(row, nullptr);
    const RowJudgement worst{std::max(a.verdict, b.verdict), std::max(a.error_ulps, b.error_ulps),
                             rigorous::combine(a.proof, b.proof)};
    if (detail != nullptr) {
      RowDetail dc, dob;
      (void)controller(row, &dc);
      (void)observer(row, &dob);
      detail->mismatch = std::move(a.verdict == Verdict::kMismatch ? dc.mismatch : dob.mismatch);
      detail->proved_mismatch =
          std::move(a.proof == rigorous::Proof::kProvedMismatch ? dc.proved_mismatch : dob.proved_mismatch);
    }
    return worst;
  };
}

template <typename F>
RowJudge paper2_judge(const Json& spec, const TraceReader& reader, bool controller, bool observer, bool rigorous) {
  Paper2JudgingOnce judging(spec);  // the spec read and designed once for both judges
  if (controller && observer) {
    return both(BlockControlJudge<F>(spec, reader, rigorous, judging), ObserverJudge<F>(spec, reader, rigorous, judging));
  }
  if (observer) return ObserverJudge<F>(spec, reader, rigorous, judging);
  return BlockControlJudge<F>(spec, reader, rigorous, judging);
}

}  // namespace

TraceCheck check_paper2_trace(const Json& spec, TraceReader& reader, const std::string& scalar, unsigned threads,
                              bool rigorous) {
  const bool observer = reader.has_column("omega_hat");
  const bool controller = !observer || reader.has_column("omega_r0");
  TraceCheck out;
  out.rigorous = rigorous;
  out.trace_kind = controller && observer ? "block_control+flux_load_observer"
                   : observer             ? "flux_load_observer"
                                          : "block_control";
  if (controller) out.used_columns = kBlockControlColumns;
  if (observer) {
    for (const std::string& c : kObserverColumns) {
      if (std::find(out.used_columns.begin(), out.used_columns.end(), c) == out.used_columns.end()) {
        out.used_columns.push_back(c);
      }
    }
  }
  const RowJudge judge = scalar == "float" ? paper2_judge<float>(spec, reader, controller, observer, rigorous)
                                           : paper2_judge<double>(spec, reader, controller, observer, rigorous);
  judge_rows(reader, judge, threads, out.tally);
  return out;
}

}  // namespace imsmc::oracle
