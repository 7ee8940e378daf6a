// The evidence bundle (docs/cli.md, "evidence"): designs, deployment gains, certificates, the
// differential campaign, the scenarios, a report and a manifest, written into a directory that
// appears whole or not at all.
#ifndef IMSMC_ORACLE_EVIDENCE_EVIDENCE_BUNDLE_HPP
#define IMSMC_ORACLE_EVIDENCE_EVIDENCE_BUNDLE_HPP

#include <cstdint>
#include <string>

namespace imsmc::oracle {

/// What to build: DIR, the campaign's seed and size (0: the default, 200000 cases per core).
struct EvidenceRequest {
  std::string out_dir;
  std::uint64_t seed = 1;
  std::uint64_t cases = 0;
  bool force = false;  ///< replace an existing DIR imsmc did not write
  std::string junit_path;  ///< JUnit XML of the test suite: each requirement's result (empty: not_run)
  std::string coverage_dir;  ///< scripts/coverage's output: coverage.json joins the bundle (empty: none)
  std::string pil_dir;  ///< scripts/pil's output: pil-report.json joins the bundle (empty: none)
};

/// What the bundle found.
struct EvidenceOutcome {
  std::size_t files = 0;        ///< files in the bundle, the manifest included
  bool any_mismatch = false;    ///< the campaign found a mismatch
  bool all_rechecked = true;    ///< every certificate re-checked by the kernel
  std::size_t failed_target_runs = 0;  ///< --pil runs with a mismatch or an uncaught fault injection
  /// The report's overall verdict: no mismatch, every certificate re-checked, exactly the
  /// expected obligations refuted, no failed requirement (--junit), no failed target run.
  bool report_pass = false;
};

/// Builds the bundle in a staging directory and renames it into place; progress lines on
/// stderr. Same request, same bytes (except manifest.json's "created").
/// @throws InputError for a bad DIR (refused before any work).
EvidenceOutcome write_evidence_bundle(const EvidenceRequest& request);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_EVIDENCE_BUNDLE_HPP
