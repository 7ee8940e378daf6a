// The certificates of `imsmc prove SPEC.json [--scalar float|double]`: exact-rational proof that
// the deployed design (the gains rounded once to the scalar, as `imsmc design --emit-gains` writes them)
// meets the papers' stability conditions. Exit 0 when every obligation is proved.
//
// What is deployed is what is checked: the production Gains (S, G, SB, Delta; S_d, Delta_d;
// k_i, u0, g, l1, l2, T/J, a) come from oracle/deployment.hpp. Quantities the firmware does not
// store but the theorems need (P, Phi, Gamma, R) are the reference's values rounded to the same
// scalar; the gap between the rounded and the exact Phi is covered by a rigorous bound rho.
// Margins eps of the sector claims: double 1e-6, float 1e-2 (proofs::margin_for_scalar; the
// Riccati identity holds only up to the rounding of the stored coefficients).
//
// Bounded work: every string of the spec (hence every exact number) is at most
// kMaxSpecLiteralChars long, and the dimension is checked before the reference designs.

#include "prove/prove_parts.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/proofs/deployed.hpp"
#include "imsmc/proofs/matrix_exp.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

using detail::kMaxSpecLiteralChars;
using detail::Proof;
using detail::spec_matrix;
using detail::spec_scalar;
using reference::MpDyn;
using Rational = proofs::Rational;

// The exact value of a reference matrix rounded once to F.
template <typename F>
proofs::Matrix deployed_matrix(const reference::Mat<MpDyn>& M) {
  proofs::Matrix out(static_cast<std::size_t>(M.rows()), static_cast<std::size_t>(M.cols()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) =
          reference::to_rational(reference::from_rational<F>(reference::to_rational(M(i, j))));
  return out;
}

template <typename Input>
Proof decide(const Input& in, std::vector<proofs::ObligationResult> (*prove)(const Input&)) {
  return {prove(in), proofs::inputs_to_json(in)};
}

template <typename F>
Proof prove_spec(const Json& spec, const Deployment& deployment, const DeployedGains<F>& deployed) {
  const Rational eps = proofs::margin_for_scalar(std::is_same_v<F, float> ? "float" : "double");
  if (deployment.law == Law::kBlockControl) {
    const auto& control = required(deployed.block_control, Core::kBlockControl);
    const auto& observer = required(deployed.flux_load_observer, Core::kFluxLoadObserver);
    const Json& motor = require(spec, "motor");
    const Rational Rr = spec_scalar(motor, "Rr"), Lr = spec_scalar(motor, "Lr"), T = spec_scalar(spec, "T");
    proofs::BlockControlCertificateInput in =
        proofs::block_control_input(control, observer, proofs::exact_alpha_T(Rr, Lr, T));
    in.Rr = Rr;
    in.Lr = Lr;
    in.T = T;
    return decide(in, &proofs::prove_block_control);
  }
  const Json& A = require(spec, "A");
  const Rational r = spec_scalar(spec, "r");
  const proofs::Matrix Q = spec_matrix(require(spec, "Q"));
  if (deployment.law == Law::kPrSectorContinuous) {
    const auto& design = std::get<reference::ContinuousSectorDesign<MpDyn>>(deployment.design);
    const auto& gains = required(deployed.pr_sector_continuous, Core::kPrSectorContinuous);
    return decide(proofs::continuous_sector_input(gains, spec_matrix(A), spec_matrix(require(spec, "B")), Q, r,
                                                  spec_scalar(spec, "K"), deployed_matrix<F>(design.P), eps),
                  &proofs::prove_continuous_sector);
  }
  const auto& design = std::get<reference::DiscreteSectorDesign<MpDyn>>(deployment.design);
  const auto& gains = required(deployed.pr_sector_discrete, Core::kPrSectorDiscrete);
  proofs::DiscreteSectorCertificateInput in;
  in.Phi = deployed_matrix<F>(design.Phi);
  in.Gamma = deployed_matrix<F>(design.Gamma);
  in.plant = proofs::DiscreteSectorCertificateInput::Plant{spec_matrix(A), spec_matrix(require(spec, "B")),
                                                           spec_scalar(spec, "Ts"), Q, r};
  // rho >= ||exp(A Ts) - Phi_deployed||_2 from the rigorous rational enclosure of exp(A Ts):
  // the same derivation the re-check repeats (paper 1 eq. (41)).
  in.Phi_gap_bound = proofs::phi_gap_bound(in.plant->A, in.plant->Ts, in.Phi);
  in.P = deployed_matrix<F>(design.P);
  in.S = proofs::Matrix(1, 2);
  in.Delta = proofs::Matrix(2, 2);
  for (std::size_t i = 0; i < 2; ++i) {
    in.S(0, i) = proofs::exact(gains.S_d[i], "gains.S_d");
    for (std::size_t j = 0; j < 2; ++j) in.Delta(i, j) = proofs::exact(gains.Delta_d[i][j], "gains.Delta_d");
  }
  // The deployed law's coefficients, for pr_discrete.active_decrease ([P1 (47)]).
  in.F = proofs::Matrix(1, 2);
  for (std::size_t i = 0; i < 2; ++i) (*in.F)(0, i) = proofs::exact(gains.F[i], "gains.F");
  in.kd_over_abs_sg = proofs::exact(gains.kd_over_abs_sg, "gains.kd_over_abs_sg");
  in.R = (1 - r) * Q;  // R_d = (1 - r) Q exactly (paper 1 sec. 5.1)
  in.eps = eps;
  return decide(in, &proofs::prove_discrete_sector);
}

// Checked before any validation or design work: a 100-state spec must not cost a Riccati solve
// to learn that only n = 2 is handled.
void require_supported_dimension(const Json& spec, Law law) {
  if (law == Law::kBlockControl) return;
  const Json* A = optional(spec, "A");
  if (A != nullptr && A->is_array() && A->size() != 2) {
    throw InputError("not_supported", "A",
                     "imsmc prove handles the paper's n = 2 sector designs so far, got n = " + std::to_string(A->size()));
  }
}

}  // namespace

namespace detail {

proofs::Matrix spec_matrix(const Json& j) {
  proofs::Matrix out(j.size(), j.at(0).size());
  for (std::size_t i = 0; i < j.size(); ++i)
    for (std::size_t k = 0; k < j[i].size(); ++k) {
      const Json& v = j[i][k];
      out(i, k) = v.is_string() ? proofs::bounded_exact_text(v.get<std::string>(), "spec", kMaxSpecLiteralChars)
                                : Rational(v.get<std::int64_t>());
    }
  return out;
}

Rational spec_scalar(const Json& spec, const char* key) {
  const Json& v = require(spec, key);
  return v.is_string() ? proofs::bounded_exact_text(v.get<std::string>(), key, kMaxSpecLiteralChars)
                       : Rational(v.get<std::int64_t>());
}

Deployment validated_deployment(const Json& spec, const std::string& spec_sha256) {
  proofs::require_short_strings(spec, "", kMaxSpecLiteralChars);
  require_supported_dimension(spec, read_law(spec));
  return deploy(spec, spec_sha256);  // the full validation with named fields, then the one design
}

Proof prove_deployed(const Json& spec, const Deployment& deployment, const std::string& scalar) {
  return scalar == "float" ? prove_spec<float>(spec, deployment, deployment.gains<float>())
                           : prove_spec<double>(spec, deployment, deployment.gains<double>());
}

Proof prove_given(const Json& spec, const Deployment& deployment, const std::vector<GainsRecord>& given,
                  const std::string& scalar) {
  return scalar == "float" ? prove_spec<float>(spec, deployment, deployed_gains<float>(given))
                           : prove_spec<double>(spec, deployment, deployed_gains<double>(given));
}

}  // namespace detail

Json prove_certificate(const Json& spec, const std::string& spec_sha256, const std::string& scalar) {
  const Deployment deployment = detail::validated_deployment(spec, spec_sha256);
  const Law law = deployment.law;
  const detail::Proof proof = detail::prove_deployed(spec, deployment, scalar);
  Json certificate{{"spec_sha256", spec_sha256},
                   {"scalar", scalar},
                   {"law", law_name(law)},
                   {"obligations", Json::array()},
                   {"all_proved", proofs::all_proved(proof.results)},
                   {"inputs", proof.inputs}};
  for (const auto& r : proof.results) certificate["obligations"].push_back(proofs::to_json(r));
  return certificate;
}

// The kernel alone re-decides every obligation from the certificate's own exact inputs; nothing
// of the spec, the reference or the search is used.
Json recheck_report(const Json& certificate, const std::string& gains_sha256) {
  const proofs::RecheckReport report = proofs::recheck_certificate(certificate);
  Json inputs = Json::array();
  for (const proofs::InputProblem& p : report.inputs) inputs.push_back({{"field", p.field}, {"message", p.message}});
  Json out{{"obligations", report.obligations},
          {"failed", report.failed},
          {"missing", report.missing},
          {"duplicated", report.duplicated},
          {"unexpected", report.unexpected},
          {"inputs_rejected", inputs},
          {"all_proved", certificate.at("all_proved")},
          {"all_proved_consistent", report.all_proved_consistent},
          {"rechecked", report.ok()}};
  if (gains_sha256.empty()) return out;
  const Json* carried = certificate.contains("gains") ? optional(certificate["gains"], "sha256", "gains") : nullptr;
  out["gains_sha256_matches"] = carried != nullptr && *carried == gains_sha256;
  out["rechecked"] = report.ok() && out["gains_sha256_matches"].get<bool>();
  return out;
}

}  // namespace imsmc::oracle
