// A certificate is self-contained: besides the obligations it carries the exact inputs they
// were decided on (every deployed coefficient and every reference value, as "p/q" strings), so
// that a reviewer can re-check it with the kernel from the JSON alone, without the spec, the
// reference or the tool that produced it (`imsmc prove --recheck CERT.json`).
#ifndef IMSMC_PROOFS_CERTIFICATE_JSON_HPP
#define IMSMC_PROOFS_CERTIFICATE_JSON_HPP

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imsmc/proofs/obligations.hpp"

namespace imsmc::proofs {

/// The exact inputs as a JSON object {"kind": ..., field: "p/q" | [...] | [[...]]}; kind is
/// "block_control", "pr_sector_continuous" or "pr_sector_discrete" (the law names of the spec).
nlohmann::json inputs_to_json(const BlockControlCertificateInput& in);
nlohmann::json inputs_to_json(const ContinuousSectorCertificateInput& in);
nlohmann::json inputs_to_json(const DiscreteSectorCertificateInput& in);

/// Inverse of inputs_to_json. @throws InputError naming the field ("inputs.P", ...) when a
/// field is missing, not an exact number, or a matrix is ragged.
BlockControlCertificateInput block_control_inputs_from_json(const nlohmann::json& j);
ContinuousSectorCertificateInput continuous_sector_inputs_from_json(const nlohmann::json& j);
DiscreteSectorCertificateInput discrete_sector_inputs_from_json(const nlohmann::json& j);

/// Outcome of re-checking a whole certificate with the kernel.
struct RecheckReport {
  std::size_t obligations = 0;      ///< obligations in the certificate
  std::vector<std::string> failed;  ///< ids whose verdict and witness do not re-check
  bool all_proved_consistent = false;  ///< "all_proved" equals "every status is proved"
  bool ok() const { return failed.empty() && all_proved_consistent && obligations > 0; }
};

/// Re-checks every obligation of a certificate {"inputs", "obligations", "all_proved", ...}
/// against its own "inputs" with proofs::recheck. An "unknown" obligation never re-checks.
/// @throws InputError naming the field for a certificate without inputs or obligations.
RecheckReport recheck_certificate(const nlohmann::json& certificate);

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_CERTIFICATE_JSON_HPP
