// `imsmc evidence --pil DIR`: the target-in-the-loop runs of scripts/pil (DIR/pil-report.json,
// docs/target.md) as a section of the bundle.
#ifndef IMSMC_ORACLE_EVIDENCE_PIL_SECTION_HPP
#define IMSMC_ORACLE_EVIDENCE_PIL_SECTION_HPP

#include <string>
#include <vector>

namespace imsmc::oracle {

/// The "target-in-the-loop" table of the report: one row per run (core, target, scalar,
/// fp_contract) with its verdict, instructions per step and sizes, and whether its fault
/// injection was caught. Empty without --pil: then it adds no text.
class PilSection {
 public:
  /// Reads and validates DIR/pil-report.json ("" gives the empty section): every run names a
  /// known core, target ("cortex-m4" float, "cortex-m7" double), scalar and fp_contract; its
  /// counts are non-negative integers with match + boundary + mismatch = rows_judged and
  /// min <= median <= max instructions per step; a fault injection counts as caught only with
  /// a mismatch. The verdict of a run is re-derived from its counts, never taken from `ok`.
  /// @throws InputError naming DIR, or the file and the JSON field (e.g. runs[3].mismatch).
  static PilSection load(const std::string& dir);

  bool empty() const noexcept { return text_.empty(); }
  /// The bytes of pil-report.json, unchanged (the bundle's copy).
  const std::string& text() const noexcept { return text_; }
  /// Runs whose re-derived verdict is not a pass (a mismatch, or a fault injection not caught).
  std::size_t failed_runs() const noexcept { return failed_; }
  std::string markdown() const;
  std::string html() const;

 private:
  std::string text_;
  std::vector<std::vector<std::string>> rows_;
  std::size_t failed_ = 0;
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_PIL_SECTION_HPP
