// Fuzz target `spec`: the bytes of a spec file as `imsmc design` reads them — parse_json_exact,
// read_spec<MpDyn> (validation with named fields), then the design record and the deployment
// gains of a valid spec (not in the libFuzzer build, IMSMC_FUZZ_PARSERS_ONLY, which links the
// parsers alone; there the design is fuzzed through the eval op "design").
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::fuzz::spec_target {

namespace {

using imsmc::oracle::Json;
constexpr const char* kTarget = "spec";

}  // namespace

IMSMC_FUZZ_TARGET(kTarget) {
  // The CLI's default precision, set as `imsmc design` does before reading the spec.
  const std::string text = imsmc::fuzz::text_input_at_default_digits(data, size);
  Json spec;
  const bool valid = imsmc::fuzz::expect_success_or_input_error(kTarget, [&] {
    spec = imsmc::oracle::parse_json_exact(text);
    (void)imsmc::oracle::read_spec<imsmc::reference::MpDyn>(spec);
  });
  if (!valid) return 0;
#ifndef IMSMC_FUZZ_PARSERS_ONLY
  // A validated spec may still fail numerically (exit 3); anything else must be an InputError.
  imsmc::fuzz::expect_success_or_input_error(
      kTarget,
      [&] {
        imsmc::fuzz::require_dumpable(kTarget, imsmc::oracle::design_record(spec, ""), "the design record");
        const auto records = imsmc::oracle::deploy(spec, "").records;
        imsmc::fuzz::require_dumpable(kTarget, imsmc::oracle::gains_json(records, "double", "0"),
                                      "the gains JSON");
      },
      /*numerical_ok=*/true);
#endif
  return 0;
}

}  // namespace imsmc::fuzz::spec_target
