// `imsmc evidence --pil DIR`: the target-in-the-loop runs of scripts/pil (DIR/pil-report.json,
// docs/target.md) as a section of the bundle.
#ifndef IMSMC_ORACLE_EVIDENCE_PIL_SECTION_HPP
#define IMSMC_ORACLE_EVIDENCE_PIL_SECTION_HPP

#include <cstddef>
#include <string>

#include "imsmc/oracle/evidence/tool_output_section.hpp"

namespace imsmc::oracle {

/// The "target-in-the-loop" table of the report: one row per run (core, target, scalar,
/// fp_contract) with its verdict, instructions per step and sizes, and whether its fault
/// injection was caught. Empty without --pil.
class PilSection : public ToolOutputSection {
 public:
  /// Reads and validates DIR/pil-report.json ("" gives the empty section): every run names a
  /// known core, target ("cortex-m4" float, "cortex-m7" double), scalar and fp_contract; its
  /// counts are non-negative integers with match + boundary + mismatch = rows_judged and
  /// min <= median <= max instructions per step; a fault injection counts as caught only with
  /// a mismatch. The verdict of a run is re-derived from its counts, never taken from `ok`.
  /// @throws InputError naming DIR, or the file and the JSON field (e.g. runs[3].mismatch).
  static PilSection load(const std::string& dir);

  /// Runs whose re-derived verdict is not a pass (a mismatch, or a fault injection not caught).
  std::size_t failed_runs() const noexcept { return failed_; }

 private:
  std::size_t failed_ = 0;
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_PIL_SECTION_HPP
