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

/// The kernel's re-check of a certificate from its own inputs (proofs::recheck_certificate):
/// {"obligations", "failed", "all_proved_consistent", "rechecked"}.
/// @throws InputError naming the field for a malformed certificate.
Json recheck_report(const Json& certificate);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_PROVE_HPP
