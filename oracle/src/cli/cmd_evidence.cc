// `imsmc evidence --out DIR [--seed S] [--cases N] [--force] [--junit F] [--coverage C] [--pil P]`:
// the evidence bundle (docs/cli.md, "evidence"; built by oracle/src/evidence/evidence_bundle.cc).
#include <iostream>
#include <string>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/evidence/evidence_bundle.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {

int run_evidence(const EvidenceOptions& options) {
  const EvidenceOutcome outcome = write_evidence_bundle({options.out_dir, options.seed, options.cases, options.force,
                                                         options.junit_path, options.coverage_dir, options.pil_dir});
  Json summary{{"out", options.out_dir}, {"files", outcome.files}, {"mismatches", outcome.any_mismatch},
               {"certificates_rechecked", outcome.all_rechecked}};
  if (!options.pil_dir.empty()) summary["target_runs_failed"] = outcome.failed_target_runs;
  std::cout << summary.dump() << std::endl;
  const std::string verdict = !outcome.all_rechecked        ? "a certificate did not re-check (a defect of the tool)"
                              : outcome.any_mismatch         ? "the campaign found mismatches (exit 1)"
                              : outcome.failed_target_runs > 0 ? "a target-in-the-loop run failed (exit 1)"
                                                               : "no mismatch; every certificate re-checked";
  std::cerr << "imsmc evidence: bundle written to " << options.out_dir << " (" << outcome.files << " files); read "
            << options.out_dir << "/report.html (verdict " << (outcome.report_pass ? "PASS" : "FAIL") << "); "
            << verdict << "; check it later with imsmc evidence --verify "
            << options.out_dir << std::endl;
  // A certificate the kernel does not re-check is a defect of the tool, not of the design.
  if (!outcome.all_rechecked) return kExitInternal;
  return outcome.any_mismatch || outcome.failed_target_runs > 0 ? kExitViolation : kExitOk;
}

}  // namespace imsmc::oracle
