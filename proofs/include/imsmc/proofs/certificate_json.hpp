// A certificate is self-contained: besides the obligations it carries the exact inputs they
// were decided on (every deployed coefficient and the exact spec values the derived ones come
// from, as "p/q" strings), so that a reviewer can re-check it with the kernel from the JSON
// alone, without the spec, the reference or the tool that produced it
// (`imsmc prove --recheck CERT.json`). Derived inputs (alpha T, R, S B, rho) are recomputed by
// the re-check from the primary ones, never trusted.
#ifndef IMSMC_PROOFS_CERTIFICATE_JSON_HPP
#define IMSMC_PROOFS_CERTIFICATE_JSON_HPP

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "imsmc/proofs/obligations.hpp"

namespace imsmc::proofs {

/// Bounds that keep a re-check's work small whatever the certificate holds: the length of any
/// string, the bit length of an exact number's numerator and denominator, matrix dimensions
/// and the number of obligations.
inline constexpr std::size_t kMaxCertificateStringChars = 2000;
inline constexpr unsigned kMaxLiteralBits = 8192;
inline constexpr std::size_t kMaxCertificateDimension = 4;
inline constexpr std::size_t kMaxObligations = 128;  // 48 for block control with --gains

/// exact_text with bounded work. @throws InputError("too_long", field, ...) for text over
/// max_chars characters or a value whose numerator/denominator exceeds kMaxLiteralBits bits,
/// InputError("not_a_number", field, ...) for anything that is not a literal.
Rational bounded_exact_text(std::string_view text, const std::string& field,
                            std::size_t max_chars = kMaxCertificateStringChars);

/// Every string anywhere in `j` (object keys included) has at most max_chars characters.
/// @throws InputError("too_long", path of the first offender, ...). `path` names `j`.
void require_short_strings(const nlohmann::json& j, const std::string& path, std::size_t max_chars);

/// The margin eps of the sector claims for a deployed scalar: float 1e-2, double 1e-6 (the
/// Riccati identity holds only up to the rounding of the stored coefficients, ~1e-5 resp.
/// ~1e-14 relative). @throws InputError("wrong_value", "scalar", ...) for any other name.
Rational margin_for_scalar(const std::string& scalar);

/// The exact inputs as a JSON object {"kind": ..., field: "p/q" | [...] | [[...]]}; kind is
/// "block_control", "pr_sector_continuous" or "pr_sector_discrete" (the law names of the spec).
/// Derived values are written only where a reader needs them (alpha_T, SB, Phi_gap_bound);
/// R is not written (R = (1 - r) Q).
nlohmann::json inputs_to_json(const BlockControlCertificateInput& in);
nlohmann::json inputs_to_json(const ContinuousSectorCertificateInput& in);
nlohmann::json inputs_to_json(const DiscreteSectorCertificateInput& in);

/// Inverse of inputs_to_json; R = (1 - r) Q is formed exactly, alpha_T and rho are read as
/// carried (recheck_certificate compares them with their re-derivation).
/// @throws InputError naming the field ("inputs.P", ...) when a field is missing, not an exact
/// number, too long, or a matrix is ragged or larger than kMaxCertificateDimension.
BlockControlCertificateInput block_control_inputs_from_json(const nlohmann::json& j);
ContinuousSectorCertificateInput continuous_sector_inputs_from_json(const nlohmann::json& j);
DiscreteSectorCertificateInput discrete_sector_inputs_from_json(const nlohmann::json& j);

/// An input the certificate carries that contradicts what it must be (a derived value that
/// does not re-derive, a deployed value the scalar cannot hold, a relabelled law).
struct InputProblem {
  std::string field;    ///< "inputs.SB", "law", ...
  std::string message;
};

/// Outcome of re-checking a whole certificate with the kernel.
struct RecheckReport {
  std::size_t obligations = 0;          ///< entries of the certificate's obligations array
  std::vector<std::string> failed;      ///< ids present once whose verdict does not re-check
  std::vector<std::string> missing;     ///< ids the law requires that are absent
  std::vector<std::string> duplicated;  ///< ids present more than once
  std::vector<std::string> unexpected;  ///< ids the law does not have
  std::vector<InputProblem> inputs;     ///< inputs that do not re-derive
  bool all_proved_consistent = false;   ///< "all_proved" == every required obligation proved
  bool ok() const {
    return failed.empty() && missing.empty() && duplicated.empty() && unexpected.empty() &&
           inputs.empty() && all_proved_consistent;
  }
};

/// Re-checks a certificate {"law", "scalar", "inputs", "obligations", "all_proved", ...}: the
/// complete obligation set of the law is derived from inputs.kind, every obligation must be
/// present exactly once and re-check against the inputs with proofs::recheck ("unknown" never
/// re-checks), derived inputs are recomputed from the primary ones, deployed values must be
/// exactly representable in `scalar`, eps must be the scalar's margin.
/// @throws InputError naming the field for a malformed certificate (missing or mistyped
/// fields, oversized literals or matrices, out-of-range primary inputs).
RecheckReport recheck_certificate(const nlohmann::json& certificate);

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_CERTIFICATE_JSON_HPP
