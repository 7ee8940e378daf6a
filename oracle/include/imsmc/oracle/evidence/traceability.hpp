// Requirements traceability in the evidence bundle: the requirements of docs/requirements.json
// (compiled in), each with the result of its tests read from a JUnit file (`imsmc evidence
// --junit FILE`, e.g. the junit.xml that scripts/test writes), and docs/tool-qualification.md.
#ifndef IMSMC_ORACLE_EVIDENCE_TRACEABILITY_HPP
#define IMSMC_ORACLE_EVIDENCE_TRACEABILITY_HPP

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {

/// The largest JUnit file `--junit` reads (the suite's junit.xml is about 100 KB).
inline constexpr std::size_t kMaxJunitBytes = std::size_t{16} << 20;
/// The most test cases, and the deepest element nesting, of one JUnit file.
inline constexpr std::size_t kMaxJunitTestCases = 100000;
inline constexpr std::size_t kMaxJunitDepth = 32;

/// What a JUnit file says of one test case.
enum class TestOutcome { kPassed, kFailed, kNotRun };

/// The test cases of a JUnit document, by name.
struct JunitResults {
  std::map<std::string, TestOutcome> outcomes;
  std::string sha256;  ///< of the file's bytes
};

/// Reads a JUnit XML text (root `testsuites` or `testsuite`; `testcase` elements with a
/// `name`; a `failure` or `error` child, or CTest's status="fail", is a failure; a `skipped`
/// child, or status "notrun" or "disabled", is not run; anything else passed). Only
/// well-formed UTF-8 XML without DOCTYPE is accepted, within the limits above.
/// @throws InputError naming `source:LINE:COLUMN` and the problem.
JunitResults parse_junit(const std::string& text, const std::string& source);

/// parse_junit of the file at `path`, read with the kMaxJunitBytes limit.
JunitResults read_junit_file(const std::string& path);

/// The bundle's traceability: files to write and the report's section.
struct TraceabilityReport {
  std::vector<std::pair<std::string, std::string>> files;  ///< (path in the bundle, content)
  std::string markdown;                                    ///< "## Requirement results" section
  std::string html;
};

/// The requirements with their results: a requirement passes when every one of its tests
/// passed, fails when one of them failed, and is not run otherwise (a test absent from the
/// JUnit file or skipped). Without JUnit results every requirement is not run.
TraceabilityReport traceability_report(const std::optional<JunitResults>& junit);

/// Reads `--junit FILE` (empty: none) and builds the report; @throws InputError for a bad file.
TraceabilityReport traceability_report_for(const std::string& junit_path);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVIDENCE_TRACEABILITY_HPP
