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
#include "imsmc/oracle/check_paper2.hpp"

#include "imsmc/oracle/compare.hpp"
#include "imsmc/oracle/diff.hpp"
#include "imsmc/oracle/diff_paper2.hpp"
#include "imsmc/oracle/spec_io.hpp"
#include "imsmc/oracle/trace_csv.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/observers.hpp"

namespace imsmc::oracle {
namespace {

constexpr const char* kBasis = "4 x paper2_budget running error of the production sequence + 2^-100(1+|y|)";

template <typename F>
OutputCheck external_check(const char* name, F y_hat, const Ref& y_ref, const budget::Er<F>& ev) {
  const Ref tol = 4 * ev.e + ldexp(Ref(1) + abs(y_ref), -100);
  return check_output<F>(name, y_hat, y_ref, tol, kBasis);
}

template <typename F>
void record(Paper2TraceTally& t, const Trace& trace, std::size_t row, const std::vector<OutputCheck>& checks,
            Verdict v, const std::string& field_override, const Json& extra) {
  double worst = 0;
  for (const OutputCheck& c : checks) worst = std::max(worst, c.error_ulps);
  t.max_error_ulps = std::max(t.max_error_ulps, worst);
  if (v == Verdict::kMatch) ++t.match;
  if (v == Verdict::kBoundary) ++t.boundary;
  if (v != Verdict::kMismatch) return;
  if (t.mismatch++ > 0) return;
  const OutputCheck* bad = &checks.front();
  for (const OutputCheck& c : checks) {
    if (!c.ok) {
      bad = &c;
      break;
    }
  }
  Json j{{"k", trace.rows[row][trace.column("k")]},
         {"line", trace.line_of_row[row]},
         {"field", field_override.empty() ? bad->name : field_override},
         {"external", reference::to_hex(static_cast<F>(bad->production))},
         {"reference", reference::to_hex(static_cast<F>(bad->reference))},
         {"reference_decimal", reference::to_decimal(bad->reference, 25)},
         {"tolerance", reference::to_decimal(bad->tolerance_abs, 4)},
         {"tolerance_basis", kBasis}};
  Json outputs = Json::object();
  for (const OutputCheck& c : checks) outputs[c.name] = c.to_json();
  j["outputs"] = outputs;
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  t.first_mismatch = j;
}

template <typename F>
void check_block_control(const Json& spec_json, const std::string& path, Paper2TraceTally& tally) {
  const Trace t = read_trace_csv(path, {"k", "omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta", "TL",
                                        "Im_hat", "omega_r0", "omega_r1", "omega_r2", "psi_r0", "psi_r1", "psi_r2",
                                        "u_alpha", "u_beta"});
  const auto spec = read_block_control_spec<Ref>(spec_json);
  const auto constants = reference::paper2_constants(spec.motor, spec.T_s);
  const budget::Paper2Coefficients k = paper2_coefficients(spec_json);
  const bool observer = spec.mode == reference::BlockControlMode::kObserver;
  auto col = [&](const char* n) { return t.column(n); };
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    auto val = [&](const char* n) { return Ref(trace_value<F>(t, row, col(n))); };
    budget::BlockControlPoint p;
    p.omega = val("omega"), p.psi_alpha = val("psi_alpha"), p.psi_beta = val("psi_beta");
    p.i_alpha = val("i_alpha"), p.i_beta = val("i_beta"), p.TL = val("TL"), p.im_hat = val("Im_hat");
    p.omega_r = {val("omega_r0"), val("omega_r1"), val("omega_r2")};
    p.psi_r = {val("psi_r0"), val("psi_r1"), val("psi_r2")};
    (void)trace_value<F>(t, row, col("theta"));  // validated; the law does not use the angle
    const F ua = trace_value<F>(t, row, col("u_alpha")), ub = trace_value<F>(t, row, col("u_beta"));
    // |Psi_k| = 0 or a predicted |Psi_{k+1}| = 0 is where the law is undefined: the reference
    // throws InputError("singular_flux"); name the row.
    reference::BlockControlStep<Ref> r;
    try {
      r = reference_block_control_step(spec, constants, p);
    } catch (const InputError& e) {
      throw InputError("singular_flux", t.field(row, col("psi_alpha")), e.what());
    }
    const auto ev = budget::block_control_budget<F>(k, observer, p);
    const Ref u0 = spec.u0;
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
    record<F>(tally, t, row, checks, v, "",
              Json{{"mode", observer ? "observer" : "full_state"},
                   {"decision", DecisionMargin{"saturated: ||u_eq|| - u0", r.margin_saturation, sens}.to_json()},
                   {"reference_saturated", r.saturated}});
  }
}

template <typename F>
void check_observer(const Json& spec_json, const std::string& path, Paper2TraceTally& tally) {
  const Trace t = read_trace_csv(path, {"k", "omega", "i_alpha", "i_beta", "u_alpha", "u_beta", "omega_hat", "TL_hat",
                                        "psi_hat_alpha", "psi_hat_beta", "omega_hat_next", "TL_hat_next",
                                        "psi_hat_alpha_next", "psi_hat_beta_next"});
  const auto spec = read_block_control_spec<Ref>(spec_json);
  const auto constants = reference::paper2_constants(spec.motor, spec.T_s);
  const budget::Paper2Coefficients k = paper2_coefficients(spec_json);
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    auto val = [&](const char* n) { return trace_value<F>(t, row, t.column(n)); };
    const F w = val("omega"), ia = val("i_alpha"), ib = val("i_beta"), wh = val("omega_hat"), tl = val("TL_hat"),
            pa = val("psi_hat_alpha"), pb = val("psi_hat_beta");
    (void)val("u_alpha"), (void)val("u_beta");  // validated; (15) does not use the voltage
    reference::AlphaBetaVec<Ref> i;
    i << Ref(ia), Ref(ib);
    reference::FluxLoadEstimate<Ref> est{Ref(wh), Ref(tl), {}};
    est.psi_hat << Ref(pa), Ref(pb);
    const auto r = reference::flux_load_observer_step(spec, constants, Ref(w), i, est);
    const auto ev = budget::observer_budget<F>(k, Ref(w), Ref(ia), Ref(ib), Ref(wh), Ref(tl), Ref(pa), Ref(pb));
    const std::vector<OutputCheck> checks = {
        external_check<F>("omega_hat_next", val("omega_hat_next"), r.omega_hat, ev[0]),
        external_check<F>("TL_hat_next", val("TL_hat_next"), r.TL_hat, ev[1]),
        external_check<F>("psi_hat_alpha_next", val("psi_hat_alpha_next"), r.psi_hat(0), ev[2]),
        external_check<F>("psi_hat_beta_next", val("psi_hat_beta_next"), r.psi_hat(1), ev[3])};
    bool ok = true;
    for (const OutputCheck& c : checks) ok = ok && c.ok;
    record<F>(tally, t, row, checks, ok ? Verdict::kMatch : Verdict::kMismatch, "", Json::object());
  }
}

}  // namespace

Paper2TraceTally check_paper2_trace(const Json& spec, const std::string& trace_path, const std::string& scalar) {
  const Trace header = read_trace_csv(trace_path, {"k"});
  bool observer_trace = false;
  for (const std::string& c : header.columns) observer_trace = observer_trace || c == "omega_hat";
  Paper2TraceTally tally;
  tally.trace_kind = observer_trace ? "flux_load_observer" : "block_control";
  const bool single = scalar == "float";
  if (observer_trace) {
    single ? check_observer<float>(spec, trace_path, tally) : check_observer<double>(spec, trace_path, tally);
  } else {
    single ? check_block_control<float>(spec, trace_path, tally) : check_block_control<double>(spec, trace_path, tally);
  }
  return tally;
}

}  // namespace imsmc::oracle
