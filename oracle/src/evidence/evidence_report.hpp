// Private to the evidence room: the report's tables and texts, and the writers of report.md
// and report.html from the same content.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_EVIDENCE_REPORT_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_EVIDENCE_REPORT_HPP

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle::evidence {

/// A number with 4 significant digits, for report cells.
std::string fmt_double(double v);
std::string html_escape(const std::string& text);
/// A design-record field for a report cell: decimal strings shown with 7 significant digits.
std::string field_or(const Json& j, const char* key);

/// A table rendered as Markdown and HTML from the same cells.
struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  std::string markdown() const;
  std::string html() const;
};

/// Everything the report shows, computed by the run that writes it.
struct ReportContent {
  std::uint64_t seed = 0, cases = 0;
  Table designs, certificates, campaign, scenarios;
  std::vector<std::pair<std::string, std::vector<std::string>>> figures;  ///< scenario -> PNG paths
  std::string requirements_markdown, requirements_html;  ///< the requirement results (traceability.hpp)
  std::string coverage_markdown, coverage_html;  ///< structural coverage (coverage_section.hpp), or empty
  std::string pil_markdown, pil_html;  ///< target-in-the-loop runs (pil_section.hpp), or empty
};

std::string report_markdown(const ReportContent& c);
std::string report_html(const ReportContent& c);

}  // namespace imsmc::oracle::evidence

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_EVIDENCE_REPORT_HPP
