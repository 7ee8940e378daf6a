// `imsmc evidence --coverage DIR`: DIR/coverage.json (written by scripts/coverage) validated,
// copied into the bundle unchanged, and summarised as a table in report.md / report.html.
#include "imsmc/oracle/evidence/coverage_section.hpp"

#include "evidence_report.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"
#include "tool_output.hpp"

namespace imsmc::oracle {
namespace {

const char* const kKinds[] = {"line", "branch", "mcdc"};

const char* const kCoverageHeading = "Structural coverage of the production cores";
const char* const kCoverageNote =
    "Measured by scripts/coverage on the production unit tests: statements and branches with g++ --coverage "
    "(gcovr), MC/DC with clang 19 -fcoverage-mcdc (llvm-cov; decisions of two or more conditions). The "
    "figures, what is measured and the justified deviations: docs/coverage.md; the measured file: "
    "coverage.json.";

// A percentage as written in the file (JSON number; the exact parser hands floats over as their
// decimal text), checked to lie in [0, 100]; null only where `nullable` (a file with nothing of
// that kind, e.g. no decision of two or more conditions).
std::string percentage(const Json& object, const std::string& key, const std::string& path, bool nullable) {
  const std::string field = join_path(path, key);
  const Json& v = require(object, key, path);
  if (v.is_null() && nullable) return "n/a";
  if (!v.is_number() && !v.is_string()) {
    throw InputError("wrong_type", field,
                     std::string("expected a percentage (a number from 0 to 100") + (nullable ? " or null" : "") +
                         "), got " + v.type_name());
  }
  const double p = read_scalar<double>(v, field);
  if (!(p >= 0.0 && p <= 100.0)) {
    throw InputError("out_of_range", field, "expected a percentage from 0 to 100, got " + sanitize_text(v.dump(), 60));
  }
  return (v.is_string() ? v.get<std::string>() : v.dump()) + "%";
}

std::vector<std::string> row(const std::string& scope, const Json& figures, const std::string& path, bool nullable) {
  require_object(figures, path);
  std::vector<std::string> r{scope};
  for (const char* kind : kKinds) r.push_back(percentage(figures, kind, path, nullable));
  return r;
}

std::vector<std::vector<std::string>> validated_rows(const Json& doc) {
  require_object(doc, "");
  std::vector<std::vector<std::string>> rows{row("production (all measured files)", require(doc, "production"), "production", false)};
  const Json& files = require(doc, "files");
  require_object(files, "files");
  for (const auto& [path, figures] : files.items()) {
    rows.push_back(row(path, figures, "files." + sanitize_text(path, 200), true));
  }
  return rows;
}

evidence::Table coverage_table(const std::vector<std::vector<std::string>>& rows) {
  return evidence::Table{{"scope", "statements", "branches", "MC/DC"}, rows, "coverage", 1};
}

}  // namespace

CoverageSection CoverageSection::load(const std::string& dir) {
  CoverageSection section;
  if (dir.empty()) return section;
  std::vector<std::vector<std::string>> rows;
  section.text_ = evidence::read_tool_output(dir, "--coverage", "coverage.json", "scripts/coverage",
                                             [&](const Json& doc) { rows = validated_rows(doc); });
  evidence::render_tool_section(section.markdown_, section.html_, kCoverageHeading, coverage_table(rows),
                                kCoverageNote);
  return section;
}

}  // namespace imsmc::oracle
