// Certificates of deployed designs (proofs/README.md) as a library call, shared by `imsmc prove` and the
// evidence bundle.
#ifndef IMSMC_ORACLE_PROVE_HPP
#define IMSMC_ORACLE_PROVE_HPP

#include <string>

#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {

/// The certificate {"spec_sha256", "scalar", "law", "obligations", "all_proved", "inputs"} of a
/// validated spec whose gains are rounded once to `scalar` ("float" or "double"). The caller
/// sets the working precision (reference::ScopedDigits). @throws InputError naming the field
/// for an invalid spec or a design the prover does not handle (n != 2 sector designs).
Json prove_certificate(const Json& spec, const std::string& spec_sha256, const std::string& scalar);

/// A gains file as parsed, with the SHA-256 of the bytes read.
struct GainsFile {
  Json json;
  std::string sha256;
};

/// Reads and parses a gains file once. @throws InputError with the field "gains" (unreadable,
/// too large, invalid UTF-8) or "gains.<JSON path>" (malformed JSON).
GainsFile read_gains_file(const std::string& path);

/// The certificate of the coefficients of a gains file (the `imsmc design --emit-gains`
/// format, possibly edited): every stability obligation decided on the given values, and one
/// consistency obligation deployed.<core>.<field> per coefficient (proofs/deployed_gains.hpp).
/// Adds to prove_certificate's members "gains": {"sha256", "scalar", "spec"?, "coefficients",
/// "file_spec_sha256"?, "file_spec_sha256_matches"?}. The caller sets the working precision.
/// @throws InputError naming the field ("gains.block_control.c1", ...) for a gains file that
/// does not describe the spec's cores and coefficients, or a value `scalar` does not hold.
Json prove_gains_certificate(const Json& spec, const std::string& spec_sha256, const Json& gains,
                             const std::string& gains_sha256, const std::string& scalar);

/// The kernel's re-check of a certificate from its own inputs (proofs::recheck_certificate):
/// {"obligations", "failed", "all_proved_consistent", "rechecked"}. With `gains_sha256` (of a
/// gains file given to --recheck), also "gains_sha256_matches": the certificate must be of
/// that file. @throws InputError naming the field for a malformed certificate.
Json recheck_report(const Json& certificate, const std::string& gains_sha256 = {});

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_PROVE_HPP
