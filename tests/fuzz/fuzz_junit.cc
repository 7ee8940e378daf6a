// Fuzz target `junit`: the bytes of a JUnit file as `imsmc evidence --junit` reads them
// (parse_junit: the strict XML reader and the test-case outcomes).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/evidence/traceability.hpp"

namespace imsmc::fuzz::junit_target {

constexpr const char* kTarget = "junit";

IMSMC_FUZZ_TARGET(kTarget) {
  return imsmc::fuzz::run_text_target(kTarget, data, size, [](const std::string& text) {
    const auto results = imsmc::oracle::parse_junit(text, "junit.xml");
    imsmc::oracle::Json names = imsmc::oracle::Json::array();
    for (const auto& [name, outcome] : results.outcomes) names.push_back({name, static_cast<int>(outcome)});
    imsmc::fuzz::require_dumpable(kTarget, names, "the test cases");
  });
}

}  // namespace imsmc::fuzz::junit_target
