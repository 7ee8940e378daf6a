// traceability.json and the "Requirement results" section of the evidence report: every
// requirement of docs/requirements.json with the outcome of its tests in a JUnit file
// (docs/tool-qualification.md), and docs/tool-qualification.md itself for the bundle.
#include "imsmc/oracle/evidence/traceability.hpp"

#include "evidence/embedded_docs.hpp"
#include "evidence_report.hpp"

namespace imsmc::oracle {
namespace {

const char* outcome_name(TestOutcome outcome) {
  switch (outcome) {
    case TestOutcome::kPassed: return "pass";
    case TestOutcome::kFailed: return "fail";
    case TestOutcome::kNotRun: break;
  }
  return "not_run";
}

// The Markdown of a sentence as HTML: escaped, `code` spans as <code>.
std::string sentence_html(const std::string& text) {
  std::string out;
  bool in_code = false;
  for (const char c : evidence::html_escape(text)) {
    if (c == '`') out += (in_code = !in_code) ? "<code>" : "</code>";
    else out += c;
  }
  return out;
}

// Markdown table cells must not break the row.
std::string markdown_cell(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
  return text;
}

struct Row {
  std::string id, source, tests, result;
};

// One requirement's entry of traceability.json; its table row goes to `rows`.
Json requirement_entry(const Json& requirement, const std::optional<JunitResults>& junit, std::vector<Row>& rows) {
  Json entry = Json::object();
  for (const char* key : {"id", "source", "text", "reference", "production", "tests", "obligations", "campaign_cores"}) {
    entry[key] = requirement.at(key);
  }
  Json test_results = Json::array();
  std::size_t passed = 0, failed = 0;
  for (const Json& test : requirement.at("tests")) {
    const std::string name = test.get<std::string>();
    TestOutcome outcome = TestOutcome::kNotRun;  // also: absent from the JUnit file
    if (junit) {
      const auto it = junit->outcomes.find(name);
      if (it != junit->outcomes.end()) outcome = it->second;
    }
    passed += outcome == TestOutcome::kPassed;
    failed += outcome == TestOutcome::kFailed;
    test_results.push_back({{"name", name}, {"result", outcome_name(outcome)}});
  }
  const std::size_t count = entry["tests"].size();
  const char* result = failed > 0 ? "fail" : passed == count && count > 0 ? "pass" : "not_run";
  entry["test_results"] = test_results;
  entry["result"] = result;
  rows.push_back({entry["id"], entry["source"],
                  std::to_string(passed) + " of " + std::to_string(count) + " passed" +
                      (failed > 0 ? ", " + std::to_string(failed) + " failed" : ""),
                  result});
  return entry;
}

std::string summary_sentence(const std::optional<JunitResults>& junit, const Json& counts) {
  const std::string tally = std::to_string(counts["pass"].get<std::size_t>()) + " pass, " +
                            std::to_string(counts["fail"].get<std::size_t>()) + " fail, " +
                            std::to_string(counts["not_run"].get<std::size_t>()) + " not run";
  if (!junit) {
    return "No JUnit file was given (`imsmc evidence --junit FILE`), so no requirement has a result: " + tally + ".";
  }
  return "Results from the JUnit file given to `--junit` (SHA-256 " + junit->sha256 + ", " +
         std::to_string(junit->outcomes.size()) + " test cases): " + tally +
         ". A requirement passes when all its tests passed, fails when one failed, and is not run otherwise.";
}

std::string markdown_section(const std::string& sentence, const std::vector<Row>& rows) {
  std::string md = "\n## Requirement results\n\n" + sentence +
                   " Requirements, their links and the per-test results: `traceability.json`; what a user "
                   "must still do: `docs/tool-qualification.md`.\n\n| requirement | source | tests | result |\n|---|---|---|---|\n";
  for (const Row& r : rows) {
    md += "| " + markdown_cell(r.id) + " | " + markdown_cell(r.source) + " | " + r.tests + " | " + r.result + " |\n";
  }
  return md;
}

std::string html_section(const std::string& sentence, const std::vector<Row>& rows) {
  std::string html = "<h2>Requirement results</h2>\n<p>" + sentence_html(sentence) +
                     "</p>\n<table>\n<tr><th>requirement</th><th>source</th><th>tests</th><th>result</th></tr>\n";
  for (const Row& r : rows) {
    html += "<tr><td>" + evidence::html_escape(r.id) + "</td><td>" + evidence::html_escape(r.source) + "</td><td>" + r.tests +
            "</td><td>" + r.result + "</td></tr>\n";
  }
  return html + "</table>\n";
}

}  // namespace

TraceabilityReport traceability_report(const std::optional<JunitResults>& junit) {
  const Json requirements = Json::parse(embedded_requirements_json());
  std::vector<Row> rows;
  Json entries = Json::array();
  Json counts = {{"pass", 0}, {"fail", 0}, {"not_run", 0}};
  for (const Json& requirement : requirements.at("requirements")) {
    entries.push_back(requirement_entry(requirement, junit, rows));
    const std::string result = entries.back()["result"];
    counts[result] = counts[result].get<std::size_t>() + 1;
  }
  Json junit_json = nullptr;
  if (junit) junit_json = {{"sha256", junit->sha256}, {"test_cases", junit->outcomes.size()}};
  const Json traceability{{"format", "imsmc traceability"}, {"junit", junit_json}, {"counts", counts},
                          {"requirements", entries}};
  const std::string sentence = summary_sentence(junit, counts);
  return TraceabilityReport{{{"traceability.json", traceability.dump(2) + "\n"},
                             {"docs/tool-qualification.md", embedded_tool_qualification_md()}},
                            markdown_section(sentence, rows),
                            html_section(sentence, rows)};
}

TraceabilityReport traceability_report_for(const std::string& junit_path) {
  if (junit_path.empty()) return traceability_report(std::nullopt);
  return traceability_report(read_junit_file(junit_path));
}

}  // namespace imsmc::oracle
