// Private to the evidence room: the report's tables and texts, and the writers of report.md
// and report.html from the same content.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_EVIDENCE_REPORT_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_EVIDENCE_REPORT_HPP

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "report_template.hpp"

namespace imsmc::oracle::evidence {

/// A number with 4 significant digits, for report cells.
std::string fmt_double(double v);
std::string html_escape(const std::string& text);
/// A design-record field for a report cell: decimal strings shown with 7 significant digits.
std::string field_or(const Json& j, const char* key);

/// A table rendered as Markdown and HTML from the same cells. In HTML, numeric cells are right
/// aligned (class "num") and, with `key_columns` > 0, each row has the anchor
/// `anchor_prefix`-<its first key_columns cells>.
struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  std::string anchor_prefix;
  std::size_t key_columns = 0;
  std::string markdown() const;
  std::string html() const;
  Block block() const { return {markdown(), html()}; }
};

/// Everything the report shows, computed by the run that writes it.
struct ReportContent {
  std::uint64_t seed = 0, cases = 0;
  std::filesystem::path root;  ///< the bundle being written: its JSON files fill the prose
  Table verdict, designs, certificates, obligations, campaign, boundary, scenarios;
  std::vector<std::pair<std::string, std::vector<std::string>>> figures;  ///< scenario -> figure paths
  Block requirements;  ///< the requirement results (traceability.hpp)
  Block coverage;      ///< structural coverage (coverage_section.hpp), or empty
  Block pil;           ///< target-in-the-loop runs (pil_section.hpp), or empty
  std::map<std::string, std::string> values;  ///< the {{name}} values of the prose (report_template.hpp)
};

/// report.md and report.html: the prose of docs/report/report.md around the run's tables.
/// @throws std::logic_error when the prose names a value or block the run does not have.
std::string report_markdown(const ReportContent& c);
std::string report_html(const ReportContent& c);

}  // namespace imsmc::oracle::evidence

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_EVIDENCE_REPORT_HPP
