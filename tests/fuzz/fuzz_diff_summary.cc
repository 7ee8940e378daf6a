// Fuzz target `diff_summary`: the bytes of a campaign summary as `imsmc diff --merge` reads
// them — parse_summary_text, CampaignSummary::from_json, a merge and the summary written back.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/diff/diff.hpp"

namespace {

constexpr const char* kTarget = "diff_summary";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imsmc::fuzz::set_current_input(data, size);
  const std::string text(reinterpret_cast<const char*>(data), size);
  imsmc::fuzz::expect_success_or_input_error(kTarget, [&] {
    const auto summary =
        imsmc::oracle::CampaignSummary::from_json(imsmc::oracle::parse_summary_text(text, "summary.json"), "summary.json");
    imsmc::fuzz::require_dumpable(kTarget, summary.to_json(), "the summary");
    const auto merged = imsmc::oracle::merge_summaries({summary});
    imsmc::fuzz::require_dumpable(kTarget, merged.to_json(), "the merged summary");
  });
  return 0;
}
