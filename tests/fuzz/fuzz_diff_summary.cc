// Fuzz target `diff_summary`: the bytes of a campaign summary as `imsmc diff --merge` reads
// them — parse_summary_text, CampaignSummary::from_json, a merge and the summary written back.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::fuzz::diff_summary_target {

constexpr const char* kTarget = "diff_summary";

IMSMC_FUZZ_TARGET(kTarget) {
  return imsmc::fuzz::run_text_target(kTarget, data, size, [](const std::string& text) {
    const auto summary =
        imsmc::oracle::CampaignSummary::from_json(imsmc::oracle::parse_summary_text(text, "summary.json"), "summary.json");
    imsmc::fuzz::require_dumpable(kTarget, summary.to_json(), "the summary");
    const auto merged = imsmc::oracle::merge_summaries({summary});
    imsmc::fuzz::require_dumpable(kTarget, merged.to_json(), "the merged summary");
  });
}

}  // namespace imsmc::fuzz::diff_summary_target
