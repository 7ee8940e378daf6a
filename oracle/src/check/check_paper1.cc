// `imsmc check` of paper-1 traces: back-to-back check of an external PR-sliding-sector
// controller from a recorded trace (docs/cli.md, "check"), and the dispatch by law.
//
// Each row holds the inputs the external controller saw and the outputs it produced, in the
// declared scalar. The reference recomputes every output at those exact inputs. Tolerances assume
// only that the external code evaluates the printed formula in the declared scalar with each
// coefficient rounded once (it need not share the production's precomputations):
//   pr_sector_discrete  u: gamma_{2N+4} (sum_ij |S_i Phi_ij x_j| + Kd delta + |S_d Gamma| |u|) / |S_d Gamma|
//   pr_sector_continuous u: gamma_{2N+4} (sum_ij |S_i A_ij x_j| + K |s| + SB |u|) / SB
// and the sector decision's sensitivity gamma_{N+2} (sum|S_i x_i| + sqrt(|x|^T |Delta| |x|)) makes a row a
// `boundary` row when the margin is within it (either branch accepted, both outputs reported).
// With --rigorous the same row, tolerance and sensitivity are judged against the enclosure of
// the deployed law (row_proof.hpp).
#include "imsmc/oracle/check/trace_check.hpp"

#include <optional>

#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/trace_csv.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "row_proof.hpp"

namespace imsmc::oracle {
namespace {

constexpr const char* kSectorBasis = "gamma_{2N+4} printed-formula term sizes";

/// The discrete law with `alpha` (inner-sector hysteresis, [P1 (38)]): its active flag in the
/// outer band is the previous sample's, which the trace must then record as sigma_prev.
bool discrete_hysteresis(const Json& spec, Law law) {
  return law == Law::kPrSectorDiscrete && optional(spec, "alpha") != nullptr;
}

std::vector<std::string> sector_columns(Law law, std::size_t n, bool hysteresis) {
  std::vector<std::string> c{"k"};
  for (std::size_t i = 1; i <= n; ++i) c.push_back("x" + std::to_string(i));
  if (law == Law::kPrSectorContinuous) c.insert(c.end(), {"sigma_prev", "sigma"});
  if (hysteresis) c.push_back("sigma_prev");
  c.push_back("u");
  return c;
}

// One row of a PR-sector trace: the state, the external u, and (continuous) sigma_prev/sigma.
template <typename F>
class SectorJudge {
 public:
  SectorJudge(const Json& spec, Law law, const TraceReader& reader, bool rigorous)
      : reader_(reader), continuous_(law == Law::kPrSectorContinuous), hysteresis_(discrete_hysteresis(spec, law)) {
    if (continuous_) {
      cd_ = reference::design_continuous_sector(read_continuous_sector_spec<Ref>(spec));
      S_ = cd_.S, Delta_ = cd_.Delta, M_ = cd_.spec.A, divisor_ = cd_.SB, gain_ = cd_.spec.K;
    } else {
      dd_ = reference::design_discrete_sector(read_discrete_sector_spec<Ref>(spec));
      S_ = dd_.S, Delta_ = dd_.Delta, M_ = dd_.Phi, divisor_ = abs(dd_.SGamma), gain_ = dd_.spec.Kd;
    }
    n_ = static_cast<std::size_t>(S_.size());
    const std::vector<std::string> names = sector_columns(law, n_, hysteresis_);
    reader.require(names);
    for (const std::string& c : names) col_.push_back(reader.column(c));
    if (rigorous) {
      gains_ = row_proof::gains(spec, std::is_same_v<F, float> ? "float" : "double",
                                continuous_ ? Core::kPrSectorContinuous : Core::kPrSectorDiscrete);
    }
  }

  RowJudgement operator()(const TraceRow& row, RowDetail* detail) const;

 private:
  const TraceReader& reader_;
  bool continuous_;
  bool hysteresis_;  // discrete law with alpha: the trace has sigma_prev
  reference::ContinuousSectorDesign<Ref> cd_;
  reference::DiscreteSectorDesign<Ref> dd_;
  reference::RowVec<Ref> S_;
  reference::Mat<Ref> Delta_, M_;  // M = Phi (discrete) or A (continuous)
  Ref divisor_;                    // |S_d Gamma| or SB
  Ref gain_;                       // Kd or K
  std::size_t n_ = 0;
  std::vector<std::size_t> col_;   // k, x1..xn, [sigma_prev, [sigma]], u
  std::optional<rigorous::DeployedCoefficients> gains_;  // --rigorous

  rigorous::Proof prove(const std::vector<F>& xf, int sigma_prev, int sigma_ext, F u_ext, const Ref& tol_u,
                        const Ref& sens, Json* entry) const {
    row_proof::SectorRow r{std::vector<double>(xf.begin(), xf.end()), sigma_prev, sigma_ext, u_ext, tol_u, sens};
    return row_proof::prove_sector(*gains_, continuous_, r, entry);
  }
};

template <typename F>
RowJudgement SectorJudge<F>::operator()(const TraceRow& row, RowDetail* detail) const {
  const std::size_t n = n_;
  reference::Vec<Ref> x(static_cast<Eigen::Index>(n));
  std::vector<F> xf(n);
  for (std::size_t i = 0; i < n; ++i) {
    xf[i] = cell_value<F>(reader_, row, col_[1 + i]);
    x(static_cast<Eigen::Index>(i)) = Ref(xf[i]);
  }
  const F u_ext = cell_value<F>(reader_, row, col_.back());
  int sigma_prev = 0, sigma_ext = 0;
  if (continuous_ || hysteresis_) {
    const std::size_t sp_col = col_[1 + n], sg_col = continuous_ ? col_[2 + n] : sp_col;
    const double sp = cell_value<double>(reader_, row, sp_col), se = cell_value<double>(reader_, row, sg_col);
    if ((sp != 0 && sp != 1) || (se != 0 && se != 1)) {
      throw InputError("out_of_range", reader_.field(row, sp != 0 && sp != 1 ? sp_col : sg_col), "sigma must be 0 or 1");
    }
    sigma_prev = static_cast<int>(sp);
    sigma_ext = continuous_ ? static_cast<int>(se) : 0;
  }
  Ref s_terms = 0, quad = 0, m_terms = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    s_terms += abs(S_(i) * x(i));
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      quad += abs(x(i) * Delta_(i, j) * x(j));
      m_terms += abs(S_(i) * M_(i, j) * x(j));
    }
  }
  Ref margin, margin_inner = 0, u_active, s, delta;
  bool ref_active;
  int ref_sigma = 0;
  if (continuous_) {
    const auto r = reference::pr_sector_continuous_step(cd_, x, sigma_prev);
    margin = r.margin_sector, margin_inner = r.margin_inner, s = r.s, delta = r.delta;
    ref_active = r.sigma == 1, ref_sigma = r.sigma;
    u_active = -((S_ * M_ * x).value() + gain_ * s) / divisor_;
  } else {
    const auto r = reference::pr_sector_discrete_step(dd_, x, sigma_prev);
    margin = r.margin_sector, s = r.s, delta = r.delta, ref_active = r.sigma == 1;
    if (hysteresis_) margin_inner = *r.margin_inner;
    const Ref sgn = dd_.SGamma * s > 0 ? Ref(1) : Ref(-1);
    u_active = -((S_ * M_ * x).value() + gain_ * sgn * delta) / dd_.SGamma;
  }
  const int N = static_cast<int>(n);
  const Ref sens = Ref(gamma_n<F>(N + 2)) * (s_terms + sqrt(quad));
  const bool near = abs(margin) <= sens || ((continuous_ || hysteresis_) && abs(margin_inner) <= sens);
  const Ref tol_u = Ref(gamma_n<F>(2 * N + 4)) *
                    (m_terms + gain_ * (continuous_ ? abs(s) : delta) + divisor_ * abs(Ref(u_ext))) / divisor_;
  const bool ext_active = continuous_ ? sigma_ext == 1 : u_ext != F(0);
  const OutputCheck taken = ext_active ? check_output<F>("u", u_ext, u_active, tol_u, kSectorBasis)
                                       : check_output<F>("u", u_ext, Ref(0), Ref(0), "inactive branch: exactly 0");
  // A discrete trace has no sigma column: when the active-branch value is itself within
  // tolerance of 0, a zero u cannot tell the branches apart and is accepted.
  const bool indistinguishable = !continuous_ && abs(u_active) <= tol_u;
  const bool same_branch = ext_active == ref_active || indistinguishable;
  const Verdict v = classify(taken.ok, near, same_branch);
  const rigorous::Proof proof = gains_ ? prove(xf, sigma_prev, sigma_ext, u_ext, tol_u, sens,
                                                detail != nullptr ? &detail->proved_mismatch : nullptr)
                                       : rigorous::Proof::kProvedMatch;
  if (detail != nullptr) {
    // A wrong branch with an in-tolerance u is reported on sigma (the continuous trace has it).
    Json xs = Json::array();
    for (F xi : xf) xs.push_back(reference::to_hex(xi));
    const Ref y = ref_active ? u_active : Ref(0);
    Json j{{"k", row.k},
           {"line", row.line},
           {"field", taken.ok && continuous_ ? "sigma" : "u"},
           {"x", xs},
           {"external", reference::to_hex(u_ext)},
           {"reference", reference::to_hex(static_cast<F>(y))},
           {"reference_decimal", reference::to_decimal(y, 25)},
           {"tolerance", reference::to_decimal(ref_active ? tol_u : Ref(0), 4)},
           {"tolerance_kind", "absolute"},
           {"tolerance_basis", ref_active ? kSectorBasis : "inactive: exactly 0"},
           {"decision_margin", reference::to_decimal(margin, 6)},
           {"decision_sensitivity", reference::to_decimal(sens, 4)},
           {"reference_active", ref_active}};
    if (continuous_) {
      j["sigma_prev"] = sigma_prev;
      j["external_sigma"] = sigma_ext;
      j["reference_sigma"] = ref_sigma;
    } else if (hysteresis_) {
      j["sigma_prev"] = sigma_prev;
    }
    detail->mismatch = std::move(j);
  }
  if (detail != nullptr && !detail->proved_mismatch.is_null()) {
    detail->proved_mismatch["k"] = row.k;
    detail->proved_mismatch["line"] = row.line;
  }
  return {v, taken.error_ulps, proof};
}

}  // namespace

TraceCheck check_trace(const Json& spec, TraceReader& reader, const std::string& scalar, unsigned threads,
                       bool rigorous) {
  const Law law = read_law(spec);
  if (law == Law::kPrSectorContinuous || law == Law::kPrSectorDiscrete) {
    TraceCheck out;
    out.rigorous = rigorous;
    out.trace_kind = law_name(law);
    const Json A = require(spec, "A");
    out.used_columns = sector_columns(law, A.is_array() ? A.size() : 0, discrete_hysteresis(spec, law));
    reader.require(out.used_columns);
    const RowJudge judge = scalar == "float" ? RowJudge(SectorJudge<float>(spec, law, reader, rigorous))
                                             : RowJudge(SectorJudge<double>(spec, law, reader, rigorous));
    judge_rows(reader, judge, threads, out.tally);
    return out;
  }
  // block_control spec: a block_control and/or flux_load_observer trace (oracle/src/check/check_paper2.cc).
  return check_paper2_trace(spec, reader, scalar, threads, rigorous);
}

}  // namespace imsmc::oracle
