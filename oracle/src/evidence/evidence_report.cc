// report.md and report.html of the evidence bundle: the prose of docs/report/report.md
// (report_template.hpp) around the tables of one ReportContent (evidence_report.hpp).
#include "evidence_report.hpp"

#include <cctype>
#include <sstream>

#include "evidence/embedded_docs.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle::evidence {
namespace {

// Embedded, so the report is one self-contained file: borders, right-aligned numbers, the
// verdict in colour, figures scaled down to the page and opened at full size when clicked.
const char* const kCss = R"(body { font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; max-width: 1250px;
  margin: 0 auto; padding: 1em 2em; line-height: 1.45; color: #1a1a1a; }
h1 { border-bottom: 2px solid #333333; }
h2 { border-bottom: 1px solid #bbb; margin-top: 2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #999999; padding: 0.25em 0.6em; vertical-align: top; }
th { background: #e4e8ee; text-align: left; }
tr:nth-child(even) td { background: #f6f7f9; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.pass { color: #0a6b0a; font-weight: bold; }
td.fail { color: #b00000; font-weight: bold; }
tr:target td, h2:target, h3:target { background: #fff3b0; }
code { background: #f0f0f0; padding: 0 0.2em; font-size: 0.95em; }
nav.toc { border: 1px solid #ccc; background: #fafafa; padding: 0.3em 1.5em 0.6em 0.5em; display: inline-block; }
p.toc-title { font-weight: bold; margin: 0.3em 1em; }
div.figures { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; max-width: 100%; }
figure img { max-width: 100%; width: 600px; height: auto; border: 1px solid #ccc; }
figcaption { font-size: 0.85em; color: #444444; }
)";

bool is_number_cell(const std::string& c) {
  std::size_t i = 0, digits = 0;
  if (i < c.size() && (c[i] == '-' || c[i] == '+')) ++i;
  for (; i < c.size() && std::isdigit(static_cast<unsigned char>(c[i])); ++i) ++digits;
  if (i < c.size() && c[i] == '.') {
    for (++i; i < c.size() && std::isdigit(static_cast<unsigned char>(c[i])); ++i) ++digits;
  }
  if (digits == 0) return false;
  if (i < c.size() && (c[i] == 'e' || c[i] == 'E')) {
    ++i;
    if (i < c.size() && (c[i] == '-' || c[i] == '+')) ++i;
    std::size_t exponent = 0;
    for (; i < c.size() && std::isdigit(static_cast<unsigned char>(c[i])); ++i) ++exponent;
    if (exponent == 0) return false;
  }
  if (i < c.size() && c[i] == '%') ++i;
  return i == c.size();
}

std::string cell_class(const std::string& c) {
  if (c == "PASS") return " class=\"pass\"";
  if (c == "FAIL") return " class=\"fail\"";
  return is_number_cell(c) ? " class=\"num\"" : "";
}

// The figures of every scenario, in the order of c.figures (any image a scenario wrote).
Block figures_block(const ReportContent& c) {
  Block b;
  for (const auto& [name, files] : c.figures) {
    if (files.empty()) continue;
    b.markdown += "### Figures of " + name + "\n\n";
    b.html += "<h3>Figures of " + html_escape(name) + "</h3>\n<div class=\"figures\">\n";
    for (const std::string& f : files) {
      const std::string file = f.substr(f.rfind('/') + 1);
      b.markdown += "![" + f + "](" + f + ")\n";
      b.html += "<figure><a href=\"" + html_escape(f) + "\"><img src=\"" + html_escape(f) + "\" alt=\"" +
                html_escape(name + ": " + file) + "\"></a><figcaption><a href=\"" + html_escape(f) + "\">" +
                html_escape(file) + "</a> (click for full size)</figcaption></figure>\n";
    }
    b.markdown += "\n";
    b.html += "</div>\n";
  }
  return b;
}

ReportInputs inputs_of(const ReportContent& c) {
  ReportInputs in;
  in.values = c.values;
  in.bundle_root = c.root;
  in.values["tool_version"] = tool_version();
  in.values["seed"] = std::to_string(c.seed);
  in.values["cases"] = std::to_string(c.cases);
  in.values["digits"] = std::to_string(kDefaultDigits);
  in.values["git_commit"] = build_source_commit();
  in.values["git_tree"] = build_source_tree();
  in.values["build_type"] = build_type();
  in.values["compiler"] = version_info()["compiler"].get<std::string>();
  in.blocks = {{"verdict", c.verdict.block()},     {"designs", c.designs.block()},
               {"certificates", c.certificates.block()}, {"obligations", c.obligations.block()},
               {"campaign", c.campaign.block()},   {"boundary", c.boundary.block()},
               {"scenarios", c.scenarios.block()},
               {"figures", figures_block(c)},      {"requirements", c.requirements},
               {"coverage", c.coverage},           {"pil", c.pil}};
  return in;
}

}  // namespace

std::string fmt_double(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string Table::markdown() const {
  const auto cell = [](std::string text) {
    for (auto at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
    return text;
  };
  std::string md = "|";
  for (const auto& h : head) md += " " + cell(h) + " |";
  md += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& r : rows) {
    md += "|";
    for (const auto& c : r) md += " " + cell(c) + " |";
    md += "\n";
  }
  return md;
}

std::string Table::html() const {
  std::string h = "<table>\n<tr>";
  for (const auto& c : head) h += "<th>" + html_escape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& r : rows) {
    std::string key;
    for (std::size_t i = 0; i < key_columns && i < r.size(); ++i) key += "-" + r[i];
    h += key.empty() ? "<tr>" : "<tr id=\"" + slug(anchor_prefix + key) + "\">";
    for (const auto& c : r) h += "<td" + cell_class(c) + ">" + html_escape(c) + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string field_or(const Json& j, const char* key) {
  if (!j.contains(key)) return "-";
  const Json& v = j[key];
  if (v.is_string()) {
    // Decimal strings at 50 digits: shown with 7 significant digits (the record has them all).
    if (const auto q = reference::parse_exact(v.get<std::string>())) {
      return reference::to_decimal(reference::from_rational<double>(*q), 7);
    }
    return v.get<std::string>();
  }
  return v.dump();
}

std::string report_markdown(const ReportContent& c) {
  return render_markdown(embedded_report_template(), inputs_of(c));
}

std::string report_html(const ReportContent& c) {
  return std::string("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n") +
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n" +
         "<title>imsmc evidence bundle</title>\n<style>\n" + kCss + "</style></head><body>\n" +
         render_html_body(embedded_report_template(), inputs_of(c)) + "</body></html>\n";
}

}  // namespace imsmc::oracle::evidence
