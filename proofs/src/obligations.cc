// Proof obligations for deployed designs (the generic matrix claims and the re-check); see
// obligations.hpp and proofs/docs/*.md. The laws' obligations: obligations_paper1.cc, _paper2.cc.
// Every verdict comes from the kernel (kernel.hpp); search.hpp only proposes witnesses.
#include "imsmc/proofs/obligations.hpp"

#include <cmath>
#include <complex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/search.hpp"
#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {

using namespace detail;

std::string to_string(Status status) {
  switch (status) {
    case Status::kProved:
      return "proved";
    case Status::kRefuted:
      return "refuted";
    case Status::kUnknown:
      break;
  }
  return "unknown";
}

nlohmann::json to_json(const ObligationResult& r) {
  return {{"id", r.id},
          {"claim", r.claim},
          {"equation", r.equation},
          {"status", to_string(r.status)},
          {"witness", r.witness}};
}

bool all_proved(const std::vector<ObligationResult>& results) {
  for (const auto& r : results)
    if (r.status != Status::kProved) return false;
  return true;
}

nlohmann::json json_exact(const Rational& value) { return to_string(value); }

nlohmann::json json_exact(const Vector& value) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rational& v : value) out.push_back(to_string(v));
  return out;
}

nlohmann::json json_exact(const Matrix& value) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < value.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t j = 0; j < value.cols(); ++j) row.push_back(to_string(value(i, j)));
    out.push_back(row);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Paper 1: generic matrix obligations

namespace {

// The verdict of a definiteness check: proved with the LDL^T pivots, or refuted with the
// witness x and its exact x^T M x.
void record_definiteness(ObligationResult& r, const DefinitenessCheck& c) {
  if (c.holds) {
    r.status = Status::kProved;
    r.witness["ldlt_pivots"] = pivots_json(c);
  } else {
    r.status = Status::kRefuted;
    r.witness["x"] = json_exact(c.witness);
    r.witness["xT_M_x"] = json_exact(c.witness_value);
  }
}

}  // namespace

ObligationResult prove_positive_definite(const std::string& id, const std::string& name,
                                         const std::string& equation, const Matrix& M) {
  ObligationResult r = make(id, name + " > 0 (x^T " + name + " x > 0 for every x != 0)", equation);
  const Matrix Ms = symmetric_part(M);
  if (!(Ms == M)) r.witness["symmetrized"] = true;  // x^T M x only sees the symmetric part
  record_definiteness(r, check_positive_definite(Ms, name));
  return r;
}

ObligationResult prove_positive_semidefinite(const std::string& id, const std::string& name,
                                             const std::string& equation, const Matrix& M) {
  ObligationResult r = make(id, name + " >= 0 (x^T " + name + " x >= 0 for every x)", equation);
  const Matrix Ms = symmetric_part(M);
  if (!(Ms == M)) r.witness["symmetrized"] = true;
  const DefinitenessCheck c = check_positive_semidefinite(Ms, name);
  record_definiteness(r, c);
  if (c.holds) r.witness["ldlt_order"] = c.factor.order;
  return r;
}

ObligationResult prove_sector_matrix(const std::string& id, const std::string& equation,
                                     const Matrix& Delta) {
  ObligationResult r = prove_positive_semidefinite(id, "Delta", equation, Delta);
  r.claim = "Delta >= 0 and Delta != 0 (the sector |s| <= sqrt(x^T Delta x) is not degenerate)";
  if (r.status == Status::kProved && Delta.is_zero()) {
    r.status = Status::kRefuted;
    r.witness["violated"] = "Delta != 0 fails (Delta = 0)";
  }
  return r;
}

ObligationResult detail::prove_cone_claim(ObligationResult r, const Matrix& M, const Matrix& H,
                                          const std::string& certificate_text) {
  for (const Rational& tau : search::propose_multipliers(M, H)) {
    const DefinitenessCheck c = check_cone_certificate(M, H, tau);
    if (c.holds) {
      r.status = Status::kProved;
      r.witness["tau"] = json_exact(tau);
      r.witness["tau_approx"] = approx(tau);
      r.witness["certificate"] = certificate_text;
      r.witness["ldlt_pivots_of_negative"] = pivots_json(c);
      return r;
    }
  }
  for (const Vector& x : search::propose_cone_counterexamples(M, H)) {
    const Rational value = quadratic_form(M, x);
    if (quadratic_form(H, x) <= 0 && value > 0) {
      r.status = Status::kRefuted;
      r.witness["x"] = json_exact(x);
      r.witness["xT_H_x"] = json_exact(quadratic_form(H, x));
      r.witness["xT_M_x"] = json_exact(value);
      r.witness["xT_M_x_approx"] = approx(value);
      return r;
    }
  }
  r.status = Status::kUnknown;
  r.witness["reason"] = "no multiplier tau passed the exact check and no counterexample was found";
  return r;
}


ObligationResult prove_sector_decrease(const std::string& id, const std::string& claim,
                                       const std::string& equation, const Matrix& D,
                                       const Matrix& S, const Matrix& Delta, const Matrix& R,
                                       const Rational& eps) {
  require_margin(eps);
  ObligationResult r = make(id, claim, equation);
  r.witness["eps"] = json_exact(eps);
  const Matrix Ds = symmetric_part(Delta);
  const Matrix M = symmetric_part(D) + (1 - eps) * symmetric_part(R);
  r = prove_cone_claim(std::move(r), M, cone_matrix(S, Ds),
                       "M - tau H <= 0 with M = D + (1 - eps) R, H = S^T S - Delta "
                       "(exact LDL^T of its negative)");
  if (r.status == Status::kRefuted) {
    // Re-check in the sector's own terms: (S x)^2 <= x^T Delta x and x^T M x > 0.
    const Vector x = [&] {
      Vector v;
      for (const auto& e : r.witness["x"]) v.push_back(exact_text(e.get<std::string>()));
      return v;
    }();
    if (!is_cone_counterexample(M, S, Ds, x))
      throw std::logic_error("proof kernel: sector counterexample does not re-check");
    r.witness["s"] = json_exact((S * x)[0]);
    r.witness["xT_Delta_x"] = json_exact(quadratic_form(Ds, x));
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Re-checking emitted obligations from their JSON with the kernel alone

std::vector<std::string> obligation_ids(const std::string& law) {
  if (law == "block_control")
    return {"block_control.k1_range",  "block_control.k2_range", "block_control.u0_positive",
            "block_control.saturated_reaching", "observer.g_range", "observer.flux_contraction",
            "observer.jury_19"};
  if (law == "pr_sector_continuous")
    return {"pr_continuous.P_positive_definite", "pr_continuous.Delta_psd_nonzero",
            "pr_continuous.R_psd",               "pr_continuous.gain_hypothesis",
            "pr_continuous.sector_decrease",     "pr_continuous.active_decrease"};
  if (law == "pr_sector_discrete")
    return {"pr_discrete.P_positive_definite", "pr_discrete.Delta_psd_nonzero", "pr_discrete.R_psd",
            "pr_discrete.S_Gamma_nonzero", "pr_discrete.sector_decrease", "pr_discrete.active_decrease"};
  return {};
}

namespace {

Vector vector_of(const nlohmann::json& j) {
  Vector v;
  for (const auto& e : j) v.push_back(exact_text(e.get<std::string>()));
  return v;
}

bool same_verdict(const ObligationResult& fresh, const nlohmann::json& o) {
  return o.at("status") == to_string(fresh.status) && o.at("witness") == fresh.witness &&
         o.at("claim") == fresh.claim;
}

bool recheck_cone(const ConeForms& f, const Rational& eps, const nlohmann::json& o) {
  const auto& w = o.at("witness");
  if (exact_text(w.at("eps").get<std::string>()) != eps) return false;
  if (o.at("status") == "proved") {
    const Rational tau = exact_text(w.at("tau").get<std::string>());
    return tau >= 0 && check_cone_certificate(f.M, f.H, tau).holds;
  }
  if (o.at("status") == "refuted") {
    const Vector x = vector_of(w.at("x"));
    return x.size() == f.M.rows() && quadratic_form(f.H, x) <= 0 && quadratic_form(f.M, x) > 0;
  }
  return false;
}

// The discrete law's decrease: a proved verdict's theta and tau must pass the exact cone check
// of Young's bound; a refuted one's state must refute exactly (or the law's coefficients be absent).
bool recheck_discrete_active(const DiscreteSectorCertificateInput& in, const nlohmann::json& o) {
  const auto& w = o.at("witness");
  if (!in.F || !in.kd_over_abs_sg) return o.at("status") == "refuted" && w.contains("violated");
  const DiscreteActiveParts p = discrete_active_parts(in);
  if (exact_text(w.at("eps").get<std::string>()) != in.eps) return false;
  if (o.at("status") == "proved") {
    const Rational theta = exact_text(w.at("theta").get<std::string>());
    const Rational tau = exact_text(w.at("tau").get<std::string>());
    if (!(theta > 0 && tau >= 0)) return false;
    const ConeForms f = discrete_active_forms(p, theta);
    return check_cone_certificate(f.M, f.H, tau).holds;
  }
  return o.at("status") == "refuted" && is_discrete_active_counterexample(p, vector_of(w.at("x")));
}

template <typename Check>
bool guarded(Check check) {
  try {
    return check();
  } catch (const std::exception&) {
    return false;  // malformed JSON, wrong dimensions, unreadable numbers: not re-checked
  }
}

// The matrix obligations of both sector laws: LAW.P_positive_definite, LAW.Delta_psd_nonzero and
// LAW.R_psd, with P and R under their names in the claims. nullopt for any other id.
std::optional<bool> recheck_sector_matrices(const std::string& law, const std::string& id, const nlohmann::json& o,
                                            const std::pair<const char*, const Matrix&>& P, const Matrix& Delta,
                                            const std::pair<const char*, const Matrix&>& R) {
  if (id == law + ".P_positive_definite") return same_verdict(prove_positive_definite(id, P.first, "", P.second), o);
  if (id == law + ".Delta_psd_nonzero") return same_verdict(prove_sector_matrix(id, "", Delta), o);
  if (id == law + ".R_psd") return same_verdict(prove_positive_semidefinite(id, R.first, "", R.second), o);
  return std::nullopt;
}

}  // namespace

bool recheck(const BlockControlCertificateInput& in, const nlohmann::json& obligation) {
  return guarded([&] {
    for (const ObligationResult& fresh : prove_block_control(in))  // no search involved
      if (obligation.at("id") == fresh.id)
        return same_verdict(fresh, obligation) && obligation.at("equation") == fresh.equation;
    return false;
  });
}

bool recheck(const ContinuousSectorCertificateInput& in, const nlohmann::json& o) {
  return guarded([&] {
    validate(in);
    const std::string id = o.at("id");
    if (const auto v = recheck_sector_matrices("pr_continuous", id, o, {"P", in.P}, in.Delta, {"R", in.R})) return *v;
    if (id == "pr_continuous.sector_decrease")
      return recheck_cone(continuous_sector_forms(in), in.eps, o);
    if (id == "pr_continuous.active_decrease") {
      if (o.at("witness").contains("violated")) return !in.G && deployed_SB(in) == 0;
      Matrix G;
      return recheck_cone(active_forms(in, G), in.eps, o);
    }
    if (id == "pr_continuous.gain_hypothesis") {
      const GainForms f = gain_forms(in);
      const auto& w = o.at("witness");
      if (o.at("status") == "proved") {
        const Rational K0 = exact_text(w.at("K0").get<std::string>());
        return in.K > f.SB / 2 && K0 > 0 && K0 < in.K &&
               check_positive_definite(K0 * f.W + f.N, "K0 W + N").holds;
      }
      if (o.at("status") != "refuted") return false;
      if (!(in.K > f.SB / 2)) return true;
      if (!w.contains("inequality_40_at_K0_equal_K")) return false;
      const Vector x = vector_of(w.at("inequality_40_at_K0_equal_K").at("x"));
      return x.size() == in.A.rows() &&
             check_positive_semidefinite(symmetric_part(in.Q), "Q").holds &&
             quadratic_form(in.K * f.W + f.N, x) <= 0;
    }
    return false;
  });
}

bool recheck(const DiscreteSectorCertificateInput& in, const nlohmann::json& o) {
  return guarded([&] {
    validate(in);
    const std::string id = o.at("id");
    if (id == "pr_discrete.sector_decrease")
      return recheck_cone(discrete_sector_forms(in), in.eps, o);
    if (const auto v = recheck_sector_matrices("pr_discrete", id, o, {"P_d", in.P}, in.Delta, {"R_d", in.R})) return *v;
    if (id == "pr_discrete.S_Gamma_nonzero")
      return o.at("status") == ((in.S * in.Gamma)(0, 0) != 0 ? "proved" : "refuted");
    if (id == "pr_discrete.active_decrease") return recheck_discrete_active(in, o);
    return false;
  });
}

}  // namespace imsmc::proofs
