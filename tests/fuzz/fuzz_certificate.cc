// Fuzz target `certificate`: the bytes of a certificate as `imsmc prove --recheck` reads them —
// parse_json_exact, the certificate reader and the kernel's re-check
// (proofs::recheck_certificate, the whole of oracle::recheck_report).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/proofs/certificate_json.hpp"

namespace imsmc::fuzz::certificate_target {

constexpr const char* kTarget = "certificate";

IMSMC_FUZZ_TARGET(kTarget) {
  return imsmc::fuzz::run_text_target(kTarget, data, size, [](const std::string& text) {
    const auto report = imsmc::proofs::recheck_certificate(imsmc::oracle::parse_json_exact(text));
    const imsmc::oracle::Json answer{{"obligations", report.obligations},
                                     {"failed", report.failed},
                                     {"all_proved_consistent", report.all_proved_consistent},
                                     {"rechecked", report.ok()}};
    imsmc::fuzz::require_dumpable(kTarget, answer, "the recheck report");
  });
}

}  // namespace imsmc::fuzz::certificate_target
