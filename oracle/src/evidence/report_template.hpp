// Private to the evidence room: the report's prose (docs/report/report.md, compiled in) rendered
// as report.md and as the body of report.html, with its placeholders filled from the run.
//
// Placeholders of the template:
//   {{name}}                 a value the run computed (ReportInputs::values)
//   {{path.json#/pointer}}   a member of a JSON file of the bundle, e.g.
//                            {{designs/paper1-continuous.json#/K_min}}; numbers (and decimal
//                            strings) with 4 significant digits, {{...|7}} with 7
//   {{block:name}}           alone on a line: a table or section (ReportInputs::blocks)
//   {{toc}}                  alone on a line: the table of contents (the ## and ### headings)
// Lines from <!-- to --> are notes for the template's authors and are dropped. A placeholder
// the run cannot fill is a defect of the tool: std::logic_error naming it.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_REPORT_TEMPLATE_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_REPORT_TEMPLATE_HPP

#include <filesystem>
#include <map>
#include <string>

namespace imsmc::oracle::evidence {

/// A generated part of the report in both renderings.
struct Block {
  std::string markdown, html;
};

struct ReportInputs {
  std::map<std::string, std::string> values;
  std::map<std::string, Block> blocks;
  std::filesystem::path bundle_root;  ///< where {{path.json#/pointer}} files are read
};

/// The anchor of a heading or a table row: lower case ASCII letters, digits, '-' and '_'.
std::string slug(const std::string& text);
/// Markdown inline markup (`code`, **bold**, [text](href)) of `text` as escaped HTML.
std::string inline_html(const std::string& text);

/// report.md: the template with every placeholder filled.
std::string render_markdown(const std::string& report_template, const ReportInputs& in);
/// The body of report.html: the same text as HTML (headings with ids, paragraphs, lists).
std::string render_html_body(const std::string& report_template, const ReportInputs& in);

}  // namespace imsmc::oracle::evidence

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_REPORT_TEMPLATE_HPP
