// Fuzz target `certificate`: the bytes of a certificate as `imsmc prove --recheck` reads them —
// parse_json_exact, the certificate reader and the kernel's re-check
// (proofs::recheck_certificate, the whole of oracle::recheck_report).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/proofs/certificate_json.hpp"

namespace {

constexpr const char* kTarget = "certificate";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imsmc::fuzz::set_current_input(data, size);
  const std::string text(reinterpret_cast<const char*>(data), size);
  imsmc::fuzz::expect_success_or_input_error(kTarget, [&] {
    const auto report = imsmc::proofs::recheck_certificate(imsmc::oracle::parse_json_exact(text));
    const imsmc::oracle::Json answer{{"obligations", report.obligations},
                                     {"failed", report.failed},
                                     {"all_proved_consistent", report.all_proved_consistent},
                                     {"rechecked", report.ok()}};
    imsmc::fuzz::require_dumpable(kTarget, answer, "the recheck report");
  });
  return 0;
}
