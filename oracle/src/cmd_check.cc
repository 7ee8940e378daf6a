// `imsmc check --spec SPEC --trace TRACE.csv [--scalar double|float] [--report FILE]`:
// back-to-back check of an external controller from a recorded trace (issue 7, item 4).
//
// Each row holds the inputs the external controller saw and the outputs it produced, in the
// declared scalar. The reference recomputes every output at those exact inputs. Tolerances assume
// only that the external code evaluates the printed formula in the declared scalar with each
// coefficient rounded once (it need not share the production's precomputations):
//   pr_sector_discrete  u: gamma_{2N+4} (sum_ij |S_i Phi_ij x_j| + Kd delta + |S_d Gamma| |u|) / |S_d Gamma|
//   pr_sector_continuous u: gamma_{2N+4} (sum_ij |S_i A_ij x_j| + K |s| + SB |u|) / SB
// and the sector decision's sensitivity gamma_{N+2} (sum|S_i x_i| + sqrt(|x|^T |Delta| |x|)) makes a row a
// `boundary` row when the margin is within it (either branch accepted, both outputs reported).
#include <iostream>

#include "imsmc/oracle/check_paper2.hpp"
#include "imsmc/oracle/commands.hpp"
#include "imsmc/oracle/compare.hpp"
#include "imsmc/oracle/contract.hpp"
#include "imsmc/oracle/diff.hpp"
#include "imsmc/oracle/spec_io.hpp"
#include "imsmc/oracle/trace_csv.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

struct Tally {
  std::uint64_t match = 0, boundary = 0, mismatch = 0;
  double max_error_ulps = 0;
  Json first_mismatch = nullptr;
  void add(Verdict v, double err_ulps, const std::function<Json()>& detail) {
    max_error_ulps = std::max(max_error_ulps, err_ulps);
    if (v == Verdict::kMatch) ++match;
    if (v == Verdict::kBoundary) ++boundary;
    if (v == Verdict::kMismatch) {
      if (mismatch++ == 0) first_mismatch = detail();
    }
  }
};

std::vector<std::string> state_columns(std::size_t n) {
  std::vector<std::string> c;
  for (std::size_t i = 1; i <= n; ++i) c.push_back("x" + std::to_string(i));
  return c;
}

// Rows of a PR-sector trace: the state, the external u, and (continuous) sigma_prev/sigma.
template <typename F>
Tally check_sector(const Json& spec, Law law, const Trace& t) {
  Tally tally;
  const bool continuous = law == Law::kPrSectorContinuous;
  reference::ContinuousSectorDesign<Ref> cd;
  reference::DiscreteSectorDesign<Ref> dd;
  reference::RowVec<Ref> S;
  reference::Mat<Ref> Delta, M;  // M = Phi (discrete) or A (continuous)
  Ref divisor;                   // |S_d Gamma| or SB
  Ref gain;                      // Kd or K
  if (continuous) {
    cd = reference::design_continuous_sector(read_continuous_sector_spec<Ref>(spec));
    S = cd.S, Delta = cd.Delta, M = cd.spec.A, divisor = cd.SB, gain = cd.spec.K;
  } else {
    dd = reference::design_discrete_sector(read_discrete_sector_spec<Ref>(spec));
    S = dd.S, Delta = dd.Delta, M = dd.Phi, divisor = abs(dd.SGamma), gain = dd.spec.Kd;
  }
  const std::size_t n = static_cast<std::size_t>(S.size());
  std::vector<std::size_t> xcol;
  for (const std::string& name : state_columns(n)) xcol.push_back(t.column(name));
  const std::size_t ucol = t.column("u"), kcol = t.column("k");
  const std::size_t sp_col = continuous ? t.column("sigma_prev") : 0, sg_col = continuous ? t.column("sigma") : 0;
  const int N = static_cast<int>(n);
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    reference::Vec<Ref> x(static_cast<Eigen::Index>(n));
    std::vector<F> xf(n);
    for (std::size_t i = 0; i < n; ++i) {
      xf[i] = trace_value<F>(t, row, xcol[i]);
      x(static_cast<Eigen::Index>(i)) = Ref(xf[i]);
    }
    const F u_ext = trace_value<F>(t, row, ucol);
    int sigma_prev = 0, sigma_ext = 0;
    if (continuous) {
      const double sp = trace_value<double>(t, row, sp_col), se = trace_value<double>(t, row, sg_col);
      if ((sp != 0 && sp != 1) || (se != 0 && se != 1)) {
        throw InputError("out_of_range", t.field(row, sp != 0 && sp != 1 ? sp_col : sg_col), "sigma must be 0 or 1");
      }
      sigma_prev = static_cast<int>(sp);
      sigma_ext = static_cast<int>(se);
    }
    Ref s_terms = 0, quad = 0, m_terms = 0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      s_terms += abs(S(i) * x(i));
      for (Eigen::Index j = 0; j < x.size(); ++j) {
        quad += abs(x(i) * Delta(i, j) * x(j));
        m_terms += abs(S(i) * M(i, j) * x(j));
      }
    }
    Ref margin, margin_inner = 0, u_active, s, delta;
    bool ref_active;
    int ref_sigma = 0;
    if (continuous) {
      const auto r = reference::pr_sector_continuous_step(cd, x, sigma_prev);
      margin = r.margin_sector, margin_inner = r.margin_inner, s = r.s, delta = r.delta;
      ref_active = r.sigma == 1, ref_sigma = r.sigma;
      u_active = -((S * M * x).value() + gain * s) / divisor;
    } else {
      const auto r = reference::pr_sector_discrete_step(dd, x);
      margin = r.margin_sector, s = r.s, delta = r.delta, ref_active = r.sigma == 1;
      const Ref sgn = dd.SGamma * s > 0 ? Ref(1) : Ref(-1);
      u_active = -((S * M * x).value() + gain * sgn * delta) / dd.SGamma;
    }
    const Ref sens = Ref(gamma_n<F>(N + 2)) * (s_terms + sqrt(quad));
    const bool near = abs(margin) <= sens || (continuous && abs(margin_inner) <= sens);
    const Ref tol_u = Ref(gamma_n<F>(2 * N + 4)) *
                      (m_terms + gain * (continuous ? abs(s) : delta) + divisor * abs(Ref(u_ext))) / divisor;
    const bool ext_active = continuous ? sigma_ext == 1 : u_ext != F(0);
    const OutputCheck taken =
        ext_active ? check_output<F>("u", u_ext, u_active, tol_u, "gamma_{2N+4} printed-formula term sizes")
                   : check_output<F>("u", u_ext, Ref(0), Ref(0), "inactive branch: exactly 0");
    // A discrete trace has no sigma column: when the active-branch value is itself within
    // tolerance of 0, a zero u cannot tell the branches apart and is accepted.
    const bool indistinguishable = !continuous && abs(u_active) <= tol_u;
    const bool same_branch = ext_active == ref_active || indistinguishable;
    const Verdict v = classify(taken.ok, near, same_branch);
    // A wrong branch with an in-tolerance u is reported on sigma (the continuous trace has it).
    const std::string field = taken.ok && continuous ? "sigma" : "u";
    tally.add(v, taken.error_ulps, [&] {
      Json xs = Json::array();
      for (F xi : xf) xs.push_back(reference::to_hex(xi));
      Json j{{"k", t.rows[row][kcol]},
             {"line", t.line_of_row[row]},
             {"field", field},
             {"x", xs},
             {"external", reference::to_hex(u_ext)},
             {"reference", reference::to_hex(static_cast<F>(ref_active ? u_active : Ref(0)))},
             {"reference_decimal", reference::to_decimal(ref_active ? u_active : Ref(0), 25)},
             {"tolerance", reference::to_decimal(ref_active ? tol_u : Ref(0), 4)},
             {"tolerance_basis", ref_active ? "gamma_{2N+4} printed-formula term sizes" : "inactive: exactly 0"},
             {"decision_margin", reference::to_decimal(margin, 6)},
             {"decision_sensitivity", reference::to_decimal(sens, 4)},
             {"reference_active", ref_active}};
      if (continuous) {
        j["sigma_prev"] = sigma_prev;
        j["external_sigma"] = sigma_ext;
        j["reference_sigma"] = ref_sigma;
      }
      return j;
    });
  }
  return tally;
}

}  // namespace

int run_check(const CheckOptions& options) {
  const Json spec = read_json_file(options.spec_path);
  const Law law = read_law(spec);
  std::vector<std::string> required{"k"};
  Tally tally;
  std::string core = law_name(law);  // which core the trace records (paper 2: told by its header)
  if (law == Law::kPrSectorContinuous || law == Law::kPrSectorDiscrete) {
    const Json A = require(spec, "A");
    const std::size_t n = A.is_array() ? A.size() : 0;
    for (const std::string& c : state_columns(n)) required.push_back(c);
    if (law == Law::kPrSectorContinuous) required.insert(required.end(), {"sigma_prev", "sigma"});
    required.push_back("u");
    const Trace trace = read_trace_csv(options.trace_path, required);
    tally = options.scalar == "float" ? check_sector<float>(spec, law, trace) : check_sector<double>(spec, law, trace);
  } else {
    // block_control spec: a block_control or flux_load_observer trace (oracle/src/check_paper2.cc).
    const Paper2TraceTally t = check_paper2_trace(spec, options.trace_path, options.scalar);
    tally.match = t.match, tally.boundary = t.boundary, tally.mismatch = t.mismatch;
    tally.max_error_ulps = t.max_error_ulps, tally.first_mismatch = t.first_mismatch;
    core = t.trace_kind;
  }
  Json report{{"spec", options.spec_path}, {"trace", options.trace_path}, {"scalar", options.scalar},
              {"law", law_name(law)},      {"core", core},
              {"rows", tally.match + tally.boundary + tally.mismatch},
              {"match", tally.match},      {"boundary", tally.boundary},
              {"mismatch", tally.mismatch}, {"max_error_ulps", tally.max_error_ulps},
              {"first_mismatch", tally.first_mismatch}};
  const std::string text = report.dump(2) + "\n";
  if (!options.report_path.empty()) write_file_atomic(options.report_path, text);
  std::cout << text;
  return tally.mismatch > 0 ? kExitViolation : kExitOk;
}

}  // namespace imsmc::oracle
