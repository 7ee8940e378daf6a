// `imsmc prove SPEC --gains GAINS.json`: the certificate of the coefficients a user actually
// deploys. The stability obligations are decided on the given values (prove_given: the file's
// records in place of the tool's own rounding), and each coefficient gets the
// consistency obligation deployed.<core>.<field> against the exact value the spec implies
// (proofs/deployed_gains.hpp): closed forms with a rigorous exp enclosure for paper 2, the
// reference's design at working precision for paper 1's Riccati-derived coefficients.
#include <optional>

#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/proofs/deployed_gains.hpp"
#include "imsmc/reference/errors.hpp"
#include "prove/prove_parts.hpp"

namespace imsmc::oracle {
namespace {

using proofs::DeployedCoefficient;
using proofs::Rational;

// Relative half-width of the enclosure of a reference value (paper 1's S, G, SB, F, ...): the
// reference runs at kDefaultDigits (about 166 bits); 2^-130 leaves 36 bits for its rounding
// errors and is still 2^-77 of a double's ulp. An assumption about the reference, stated in
// proofs/docs/deployed_gains.md, not a proof.
constexpr int kReferenceGuardBits = 130;

proofs::BlockControlSpecValues block_control_spec_values(const Json& spec) {
  const Json& motor = require(spec, "motor");
  using detail::spec_scalar;
  return {spec_scalar(motor, "Rs"), spec_scalar(motor, "Ls"), spec_scalar(motor, "M"), spec_scalar(motor, "Rr"),
          spec_scalar(motor, "Lr"), spec_scalar(motor, "np"), spec_scalar(motor, "J"), spec_scalar(spec, "T"),
          spec_scalar(spec, "k1"),  spec_scalar(spec, "k2"),  spec_scalar(spec, "u0"), spec_scalar(spec, "g"),
          spec_scalar(spec, "l1"),  spec_scalar(spec, "l2")};
}

// Sector coefficients with a closed form in the spec's values, exact: Delta = Delta_d = r Q
// ([P1 (30)], [P1 (47)]) and alpha (0 for a discrete law without hysteresis). The others come
// from the Riccati solutions.
std::optional<std::vector<Rational>> closed_form_sector_values(const Json& spec, const std::string& field) {
  if (field == "alpha")
    return std::vector<Rational>{optional(spec, "alpha") ? detail::spec_scalar(spec, "alpha") : Rational(0)};
  if (field != "Delta" && field != "Delta_d") return std::nullopt;
  const Rational r = detail::spec_scalar(spec, "r");
  const proofs::Matrix Q = detail::spec_matrix(require(spec, "Q"));
  std::vector<Rational> out;
  for (std::size_t i = 0; i < Q.rows(); ++i)
    for (std::size_t j = 0; j < Q.cols(); ++j) out.push_back(r * Q(i, j));
  return out;
}

const GainField& field_of(const std::vector<GainsRecord>& records, Core core, const std::string& name) {
  for (const GainsRecord& r : records)
    if (r.core == core) return r.field(name);
  throw InputError("missing_field", std::string("gains.") + core_name(core), "the gains file lacks this core");
}

proofs::DeployedGainsInput deployed_input(const Json& spec, Law law, const std::vector<GainsRecord>& expected,
                                          const std::vector<GainsRecord>& given, const std::string& gains_sha256,
                                          const std::string& scalar) {
  proofs::DeployedGainsInput in{gains_sha256, scalar, {}, std::nullopt};
  if (law == Law::kBlockControl) {
    in.block_control_spec = block_control_spec_values(spec);
    in.coefficients = proofs::block_control_exact_coefficients(*in.block_control_spec);
    // The proofs name the cores of their coefficients (the proofs layer knows no oracle Core).
    for (DeployedCoefficient& c : in.coefficients) {
      const std::optional<Core> core = core_from_name(c.core);
      if (!core) throw NumericalError("prove --gains: the obligations name no core \"" + c.core + "\"");
      c.given = field_of(given, *core, c.field).exact;
    }
    return in;
  }
  const Rational guard = Rational(1) / Rational(proofs::BigInt(1) << kReferenceGuardBits);
  for (const GainsRecord& r : expected) {
    for (const GainField& f : r.fields) {
      DeployedCoefficient c{core_name(r.core), f.name, field_of(given, r.core, f.name).exact, {}};
      if (const auto values = closed_form_sector_values(spec, f.name)) {
        for (const Rational& v : *values) c.exact.push_back(proofs::Interval::point(v));
      } else {
        for (const Rational& v : f.exact) {
          const Rational half_width = abs(v) * guard;
          c.exact.push_back({v - half_width, v + half_width});
        }
      }
      in.coefficients.push_back(std::move(c));
    }
  }
  return in;
}

}  // namespace

GainsFile read_gains_file(const std::string& path) {
  try {
    const std::string text = read_input_file(path, kMaxJsonTextBytes);
    return {parse_json_exact(text), sha256_hex(text)};  // the hash of the very bytes parsed
  } catch (const InputError& e) {
    const bool whole_file = e.field().empty() || e.code() == "io_error";
    throw InputError(e.code(), whole_file ? "gains" : "gains." + e.field(), sanitize_text(path, 300) + ": " + e.message());
  }
}

Json prove_gains_certificate(const Json& spec, const std::string& spec_sha256, const Json& gains,
                             const std::string& gains_sha256, const std::string& scalar) {
  const Deployment deployment = detail::validated_deployment(spec, spec_sha256);
  const Law law = deployment.law;
  const std::vector<GainsRecord>& expected = deployment.records;
  const std::vector<GainsRecord> given = detail::read_given_gains(gains, expected, scalar);
  const detail::Proof proof = detail::prove_given(spec, deployment, given, scalar);
  const proofs::DeployedGainsInput deployed = deployed_input(spec, law, expected, given, gains_sha256, scalar);
  std::vector<proofs::ObligationResult> results = proof.results;
  for (auto& r : proofs::prove_deployed(deployed.coefficients, scalar)) results.push_back(std::move(r));
  Json section = proofs::deployed_to_json(deployed);
  if (const Json* file_spec = optional(gains, "spec_sha256", "gains")) {
    section["file_spec_sha256"] = *file_spec;  // what the file claims; informational
    section["file_spec_sha256_matches"] = *file_spec == spec_sha256;
  }
  Json certificate{{"spec_sha256", spec_sha256},
                   {"scalar", scalar},
                   {"law", law_name(law)},
                   {"obligations", Json::array()},
                   {"all_proved", proofs::all_proved(results)},
                   {"inputs", proof.inputs},
                   {"gains", section}};
  for (const auto& r : results) certificate["obligations"].push_back(proofs::to_json(r));
  return certificate;
}

}  // namespace imsmc::oracle
