// `imsmc evidence --coverage DIR`: the structural coverage of the production cores that
// scripts/coverage measured (DIR/coverage.json, docs/coverage.md) as part of the bundle.
#ifndef IMSMC_ORACLE_EVIDENCE_COVERAGE_SECTION_HPP
#define IMSMC_ORACLE_EVIDENCE_COVERAGE_SECTION_HPP

#include <string>

#include "imsmc/oracle/evidence/tool_output_section.hpp"

namespace imsmc::oracle {

/// The coverage table of the report: one row for the production total, one per file, each with
/// the statement (line), branch and MC/DC percentages as written in coverage.json ("n/a" where a
/// file has nothing of that kind; rows: scope, line, branch, mcdc). Empty without --coverage.
class CoverageSection : public ToolOutputSection {
 public:
  /// Reads and validates DIR/coverage.json ("" gives the empty section).
  /// @throws InputError naming DIR or the file and the JSON field: ("io_error", ...) for a
  ///         missing DIR or file, ("invalid_json", ...) for malformed text, ("missing_field",
  ///         ...), ("wrong_type", ...) or ("out_of_range", ...) for a member that is absent, not
  ///         an object / number, or a percentage outside [0, 100].
  static CoverageSection load(const std::string& dir);
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_COVERAGE_SECTION_HPP
