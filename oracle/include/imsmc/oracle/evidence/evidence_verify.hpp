// `imsmc evidence --verify DIR`: an evidence bundle re-hashed against its own manifest.
#ifndef IMSMC_ORACLE_EVIDENCE_EVIDENCE_VERIFY_HPP
#define IMSMC_ORACLE_EVIDENCE_EVIDENCE_VERIFY_HPP

#include <string>

namespace imsmc::oracle {

/// Re-hashes the bundle in `dir` against its manifest.json: 0 intact, 1 a file changed, is
/// missing or is extra; @throws InputError when there is no readable manifest.
int run_evidence_verify(const std::string& dir);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_EVIDENCE_VERIFY_HPP
