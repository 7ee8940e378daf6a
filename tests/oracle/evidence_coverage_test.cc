// `imsmc evidence --coverage DIR` (docs/coverage.md): a handmade coverage.json is copied into the
// bundle byte for byte, listed and hashed in the manifest, and its figures appear in the report
// table as written; a missing DIR or file, malformed JSON, a missing, mistyped or out-of-range
// member is exit 2 naming the field, before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "imsmc/oracle/evidence/coverage_section.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/evidence_bundle.hpp"
#include "support/input_errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

// Figures chosen by hand: an integer, one- and two-decimal values, and a file without MC/DC.
const char* const kHandmade =
    "{\"production\": {\"line\": 97.5, \"branch\": 88, \"mcdc\": 100},\n"
    " \"files\": {\"production/include/imsmc/production/a.hpp\": {\"line\": 100, \"branch\": 75.25, \"mcdc\": null},\n"
    "           \"production/src/b.cc\": {\"line\": 0, \"branch\": 12.5, \"mcdc\": 50}}}\n";

std::string coverage_dir_with(const std::string& tag, const std::string& text) {
  const std::string dir = test::make_temp_dir(tag);
  test::write_text(dir + "/coverage.json", text);
  return dir;
}

TEST(EvidenceCoverage, TableRowsAreTheHandmadeFigures) {
  const std::string dir = coverage_dir_with("coverage-section", kHandmade);
  const CoverageSection s = CoverageSection::load(dir);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.text(), kHandmade);
  const std::string md = s.markdown();
  EXPECT_NE(md.find("| scope | statements | branches | MC/DC |"), std::string::npos) << md;
  EXPECT_NE(md.find("| production (all measured files) | 97.5% | 88% | 100% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| production/include/imsmc/production/a.hpp | 100% | 75.25% | n/a |"), std::string::npos) << md;
  EXPECT_NE(md.find("| production/src/b.cc | 0% | 12.5% | 50% |"), std::string::npos) << md;
  const std::string html = s.html();
  EXPECT_NE(html.find("<td>production/src/b.cc</td><td class=\"num\">0%</td><td class=\"num\">12.5%</td><td class=\"num\">50%</td>"), std::string::npos) << html;
  EXPECT_TRUE(CoverageSection::load("").empty());
  EXPECT_EQ(CoverageSection::load("").markdown(), "");
  fs::remove_all(dir);
}

// Each bad file: the error code and the field the message must name.
TEST(EvidenceCoverage, BadFilesAreInputErrorsNamingTheField) {
  const test::BadInput cases[] = {
      {"{\"production\": ", "invalid_json", ""},
      {"[1, 2]", "wrong_type", "(top level)"},
      {"{\"files\": {}}", "missing_field", "production"},
      {"{\"production\": {\"line\": 1, \"branch\": 2}, \"files\": {}}", "missing_field", "production.mcdc"},
      {"{\"production\": {\"line\": 1, \"branch\": 2, \"mcdc\": null}, \"files\": {}}", "wrong_type", "production.mcdc"},
      {"{\"production\": {\"line\": 1, \"branch\": 2, \"mcdc\": 100.5}, \"files\": {}}", "out_of_range", "production.mcdc"},
      {"{\"production\": {\"line\": -1, \"branch\": 2, \"mcdc\": 3}, \"files\": {}}", "out_of_range", "production.line"},
      {"{\"production\": {\"line\": 1, \"branch\": true, \"mcdc\": 3}, \"files\": {}}", "wrong_type", "production.branch"},
      {"{\"production\": {\"line\": 1, \"branch\": 2, \"mcdc\": 3}}", "missing_field", "files"},
      {"{\"production\": {\"line\": 1, \"branch\": 2, \"mcdc\": 3}, \"files\": {\"x.hpp\": {\"line\": 1, \"branch\": 2}}}",
       "missing_field", "files.x.hpp.mcdc"},
  };
  for (const test::BadInput& b : cases) {
    const std::string dir = coverage_dir_with("coverage-bad", b.text);
    test::expect_input_error([&] { (void)CoverageSection::load(dir); }, b, dir + "/coverage.json");
    fs::remove_all(dir);
  }
}

// Through the binary: exit 2, the JSON error on stdout, one line on stderr, no bundle.
TEST(EvidenceCoverage, CliRefusesABadDirectoryBeforeAnyWork) {
  const std::string dir = test::make_temp_dir("evidence-coverage-cli");
  const std::string bundle = dir + "/bundle";
  const auto expect_refused = [&](const std::vector<std::string>& extra, const std::string& code, const std::string& field) {
    std::vector<std::string> args{"evidence", "--out", bundle, "--cases", "200"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_imsmc(args);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    const Json err = Json::parse(r.out)["error"];
    EXPECT_EQ(err["code"], code) << r.out;
    EXPECT_EQ(err["field"], field) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(bundle));
  };
  expect_refused({"--coverage", dir + "/missing"}, "io_error", "--coverage");
  fs::create_directories(dir + "/empty");
  expect_refused({"--coverage", dir + "/empty"}, "io_error", dir + "/empty/coverage.json");
  fs::create_directories(dir + "/bad");
  test::write_text(dir + "/bad/coverage.json", "{\"production\": {\"line\": 1, \"branch\": 2, \"mcdc\": 300}, \"files\": {}}");
  expect_refused({"--coverage", dir + "/bad"}, "out_of_range", "production.mcdc");
  expect_refused({"--coverage", ""}, "usage", "--coverage");
  fs::remove_all(dir);
}

// A whole (small) bundle: coverage.json copied unchanged, in the manifest with its SHA-256, the
// table in report.md and report.html, and --verify finds the bundle intact.
TEST(EvidenceCoverage, BundleCarriesTheFileAndTheTable) {
  const test::NoFigures no_figures;  // the coverage section is what this test reads
  const std::string cov = coverage_dir_with("evidence-coverage", kHandmade);
  const std::string bundle = cov + "/bundle";
  const auto r = test::run_imsmc({"evidence", "--out", bundle, "--cases", "200", "--seed", "3", "--coverage", cov});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  test::expect_bundled(bundle, "coverage.json", kHandmade);
  const std::string md = test::read_text(bundle + "/report.md");
  EXPECT_NE(md.find("| production (all measured files) | 97.5% | 88% | 100% |"), std::string::npos);
  EXPECT_NE(test::read_text(bundle + "/report.html").find("<td class=\"num\">75.25%</td>"), std::string::npos);
  EXPECT_EQ(test::run_imsmc({"evidence", "--verify", bundle}).exit_code, 0);
  fs::remove_all(cov);
}

}  // namespace
}  // namespace imsmc::oracle
