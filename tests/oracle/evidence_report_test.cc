// The evidence report's numbers come from the run: the findings, the boundary share, the
// obligations and the tolerance rules in report.md are compared with the bundle's own
// summary.json, trace.csv, certificates and campaign/diff.json, read here independently; the
// manifest records the source's git commit (compared with git itself), build and seeds. And the
// template renderer's contract: an unknown placeholder is an error, the Markdown subset's HTML.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "evidence/report_template.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"
#include "support/shared_evidence_bundle.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A Markdown table cell as the report writes it: '|' escaped.
std::string md_cell(std::string text) {
  for (auto at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
  return text;
}

// The column `name` of a CSV file.
std::vector<std::string> csv_column(const std::string& path, const std::string& name) {
  std::istringstream in(test::read_text(path));
  std::string line;
  std::getline(in, line);
  std::size_t index = 0, at = 0;
  for (std::stringstream head(line); std::getline(head, line, ','); ++at) {
    if (line == name) index = at;
  }
  std::vector<std::string> column;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= index && std::getline(row, cell, ','); ++i) {
    }
    column.push_back(cell);
  }
  return column;
}

class EvidenceReport : public ::testing::Test {
 protected:
  // The shared bundle (support/shared_evidence_bundle.hpp; read only).
  static void SetUpTestSuite() {
    bundle_ = test::shared_evidence_bundle();
    md_ = test::read_text(bundle_ + "/report.md");
    html_ = test::read_text(bundle_ + "/report.html");
  }
  static Json bundle_json(const std::string& rel) { return read_json_file(bundle_ + "/" + rel); }
  static inline std::string bundle_, md_, html_;
};

TEST_F(EvidenceReport, VerdictComesFirstThenContentsAndNothingIsLeftUnfilled) {
  const auto verdict = md_.find("## Verdict"), designs = md_.find("## Designs");
  ASSERT_NE(verdict, std::string::npos);
  EXPECT_LT(verdict, designs);
  EXPECT_TRUE(contains(md_, "**Overall: PASS.**"));
  EXPECT_TRUE(contains(md_, "- [Verdict](#verdict)")) << "the table of contents";
  EXPECT_FALSE(contains(md_, "{{")) << "a placeholder was left";
  EXPECT_FALSE(contains(html_, "{{"));
  EXPECT_TRUE(contains(html_, "<h2 id=\"verdict\">Verdict</h2>"));
  EXPECT_TRUE(contains(html_, "<nav class=\"toc\""));
  EXPECT_TRUE(contains(html_, "<style>")) << "the style is embedded";
  EXPECT_FALSE(contains(html_, "<link ")) << "no external file";
  // The paper's own continuous configuration is the expected refutation, in both scalars.
  EXPECT_TRUE(contains(md_, "Expected to be refuted: paper1-continuous.float: pr_continuous.gain_hypothesis, "
                            "paper1-continuous.float: pr_continuous.active_decrease, "
                            "paper1-continuous.double: pr_continuous.gain_hypothesis, "
                            "paper1-continuous.double: pr_continuous.active_decrease."));
  // Every figure links to itself at full size.
  for (auto at = html_.find("<img src=\""); at != std::string::npos; at = html_.find("<img src=\"", at + 1)) {
    const std::string src = html_.substr(at + 10, html_.find('"', at + 10) - at - 10);
    EXPECT_TRUE(fs::exists(bundle_ + "/" + src)) << src;
    EXPECT_TRUE(contains(html_, "<a href=\"" + src + "\"><img src=\"" + src + "\"")) << src;
  }
}

TEST_F(EvidenceReport, FindingsAreTheScenariosNumbers) {
  // Paper 1 discrete: the samples with sigma = 1, from the trace.
  const auto k = csv_column(bundle_ + "/scenarios/paper1-discrete/trace.csv", "k");
  const auto sigma = csv_column(bundle_ + "/scenarios/paper1-discrete/trace.csv", "sigma");
  ASSERT_EQ(k.size(), sigma.size());
  std::string ks;
  std::size_t active = 0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (std::stod(sigma[i]) == 0.0) continue;
    ks += (ks.empty() ? "" : ", ") + k[i];
    ++active;
  }
  const Json p1d = bundle_json("scenarios/paper1-discrete/summary.json");
  EXPECT_EQ(p1d["metrics"]["active_samples"], active);
  EXPECT_TRUE(contains(md_, "gives " + std::to_string(active) + " on")) << md_;
  EXPECT_TRUE(contains(md_, "(k = " + ks + ")")) << ks;
  const Json p2 = bundle_json("scenarios/paper2-full-state/summary.json");
  EXPECT_TRUE(contains(md_, "saturates for\n  " + p2["metrics"]["saturated_samples"].dump() + " of\n  " +
                                p2["metrics"]["samples"].dump() + " samples"));
  const Json p1c = bundle_json("scenarios/paper1-continuous/summary.json");
  EXPECT_TRUE(contains(md_, "gives\n  " + p1c["metrics"]["sigma_switches"].dump() + " sigma transitions"));
  const Json design = bundle_json("designs/paper1-continuous.json");
  EXPECT_TRUE(contains(md_, "K_ok = " + design["K_ok"].dump()));
}

TEST_F(EvidenceReport, BoundaryShareIsTheCampaignsAndComesFromTheEdgeDrawnCases) {
  const Json diff = bundle_json("campaign/diff.json");
  std::size_t checked = 0;
  for (const Json& r : diff["results"]) {
    const std::string core = r["core"], scalar = r["scalar"];
    const std::uint64_t b = r["boundary"], cases = r["match"].get<std::uint64_t>() + b + r["mismatch"].get<std::uint64_t>();
    char share[32];
    std::snprintf(share, sizeof share, "%.1f%%", 100.0 * static_cast<double>(b) / static_cast<double>(cases));
    EXPECT_TRUE(contains(md_, "| " + core + " | " + scalar + " | " + std::to_string(cases) + " | ")) << core;
    if (core != "pr_sector_discrete") continue;
    ++checked;
    EXPECT_TRUE(contains(md_, "| " + core + " | " + scalar + " | " + std::to_string(cases) + " | " + std::to_string(b) +
                                  " | " + share + " | " + std::to_string(cases / 3) + " | "))
        << core << " " << scalar << " " << share;
    // The explanation holds in this run: boundary samples are the edge-drawn cases within the
    // scalar's rounding sensitivity, 4 of the 5 offsets in float and 2 in double (binomial
    // spread of 100 edge-drawn cases: +-0.15 is more than three standard deviations).
    const double ratio = static_cast<double>(b) / static_cast<double>(cases / 3);
    if (scalar == "float") EXPECT_NEAR(ratio, 0.8, 0.15) << b;
    else EXPECT_NEAR(ratio, 0.4, 0.15) << b;
  }
  EXPECT_EQ(checked, 2u);
  // The tolerance rule of every output of each core's worst sample is in its campaign row.
  for (const Json& r : diff["results"]) {
    std::string row;
    std::istringstream lines(md_);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("| " + r["core"].get<std::string>() + " | " + r["scalar"].get<std::string>() + " | ", 0) == 0) {
        row = line;
        break;
      }
    }
    ASSERT_FALSE(row.empty()) << r["core"];
    const Json& worst = r["worst_input"];
    if (!worst.is_object() || !worst.contains("outputs")) continue;  // a trajectory's detail nests them
    for (const auto& [name, check] : worst["outputs"].items()) {
      EXPECT_TRUE(contains(row, name)) << name;
      EXPECT_TRUE(contains(row, md_cell(check["tolerance_basis"].get<std::string>()))) << name << " in " << row;
    }
  }
}

TEST_F(EvidenceReport, EveryObligationOfEveryCertificateIsListed) {
  for (const char* config : {"paper1-continuous", "paper1-discrete", "paper2-block-control"}) {
    for (const char* scalar : {"float", "double"}) {
      const Json cert = bundle_json(std::string("certificates/") + config + "." + scalar + ".json");
      for (const Json& o : cert["obligations"]) {
        const std::string row = std::string("| ") + config + " | " + scalar + " | " + md_cell(o["id"]) + " | ";
        EXPECT_TRUE(contains(md_, row + md_cell(o.value("equation", std::string("-"))) + " | " +
                                      o["status"].get<std::string>() + " | "))
            << row;
      }
    }
  }
}

TEST_F(EvidenceReport, ManifestRecordsTheSourceTheBuildAndTheSeeds) {
  const Json m = bundle_json("manifest.json");
  const auto git = test::run_program("/usr/bin/git", {"-C", IMSMC_SOURCE_DIR, "rev-parse", "--show-toplevel", "HEAD"});
  std::string expected = "unknown";
  std::istringstream lines(git.out);
  std::string top, head;
  std::getline(lines, top);
  std::getline(lines, head);
  if (git.exit_code == 0 && fs::equivalent(top, IMSMC_SOURCE_DIR)) expected = head;
  EXPECT_EQ(m["source"]["git_commit"], expected) << "built from this checkout's HEAD (rebuild after a commit)";
  EXPECT_TRUE(m["source"]["git_tree"] == "clean" || m["source"]["git_tree"] == "modified" ||
              (expected == "unknown" && m["source"]["git_tree"] == "unknown"));
  EXPECT_FALSE(m["build_type"].get<std::string>().empty());
  for (const char* lib : {"compiler", "eigen", "boost", "mpfr", "gmp", "nlohmann_json", "openssl"}) {
    EXPECT_TRUE(m["versions"].contains(lib)) << lib;
  }
  EXPECT_EQ(m["seeds"]["campaign"], 5);
  EXPECT_TRUE(m["seeds"]["scenarios"].contains("paper2-observer"));
  EXPECT_TRUE(contains(md_, "built from git commit `" + expected + "`"));
}

TEST(ReportTemplate, AnUnknownPlaceholderIsAnErrorNotAnEmptyString) {
  evidence::ReportInputs in;
  in.values["known"] = "1";
  EXPECT_EQ(evidence::render_markdown("a {{known}} b\n", in), "a 1 b\n");
  EXPECT_THROW(evidence::render_markdown("a {{unknown}}\n", in), std::logic_error);
  EXPECT_THROW(evidence::render_markdown("{{block:none}}\n", in), std::logic_error);
  EXPECT_THROW(evidence::render_markdown("{{missing.json#/x}}\n", in), std::logic_error);
  EXPECT_THROW(evidence::render_markdown("a {{known\n", in), std::logic_error);
}

TEST(ReportTemplate, MarkdownSubsetAsHtmlWithAnchorsAndContents) {
  evidence::ReportInputs in;
  in.blocks["t"] = {"| x |\n", "<table></table>\n"};
  const std::string tmpl =
      "<!--\nauthors' note\n-->\n# Title\n\n{{toc}}\n\n## First part\n\nOne `code` and **bold**,\na [link](#first-part) "
      "& <angle>.\n\n- item one\n  continued\n- item two\n\n{{block:t}}\n\n### Sub\n\n## First part\n";
  const std::string html = evidence::render_html_body(tmpl, in);
  EXPECT_FALSE(contains(html, "authors' note"));
  EXPECT_TRUE(contains(html, "<h1>Title</h1>"));
  EXPECT_TRUE(contains(html, "<h2 id=\"first-part\">First part</h2>"));
  EXPECT_TRUE(contains(html, "<h2 id=\"first-part-1\">First part</h2>")) << "a repeated heading gets its own anchor";
  EXPECT_TRUE(contains(html, "<h3 id=\"sub\">Sub</h3>"));
  EXPECT_TRUE(contains(html, "<p>One <code>code</code> and <strong>bold</strong>, a <a href=\"#first-part\">link</a> "
                             "&amp; &lt;angle&gt;.</p>"));
  EXPECT_TRUE(contains(html, "<ul>\n<li>item one continued</li>\n<li>item two</li>\n</ul>"));
  EXPECT_TRUE(contains(html, "<table></table>"));
  EXPECT_TRUE(contains(html, "<li><a href=\"#first-part\">First part</a><ol><li><a href=\"#sub\">Sub</a></li></ol>"));
  EXPECT_LT(html.find("<nav class=\"toc\""), html.find("<h2 id=\"first-part\">"));
  const std::string md = evidence::render_markdown(tmpl, in);
  EXPECT_TRUE(contains(md, "- [First part](#first-part)\n  - [Sub](#sub)\n- [First part](#first-part-1)\n"));
  EXPECT_TRUE(contains(md, "| x |\n"));
}

}  // namespace
}  // namespace imsmc::oracle
