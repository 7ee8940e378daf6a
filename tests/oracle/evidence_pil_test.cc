// `imsmc evidence --pil DIR` (docs/target.md): a handmade pil-report.json is copied into the
// bundle byte for byte and hashed in the manifest; its runs appear in the report table as
// written, with the verdict re-derived from the counts (a mismatch, or a fault injection whose
// trace did not mismatch, fails the run and the command exits 1, whatever the file's "ok" and
// "caught" say); a malformed or inconsistent run is exit 2 naming the field, before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "imsmc/oracle/evidence/pil_section.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/evidence_bundle.hpp"
#include "support/input_errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

// One run in the layout scripts/pil writes (docs/target.md), with the fields given.
std::string run(const std::string& core, const std::string& target, const std::string& scalar, int match,
                int boundary, int mismatch, int fault_mismatch, const std::string& caught = "true") {
  return "{\"core\": \"" + core + "\", \"target\": \"" + target + "\", \"board\": \"b\", \"scalar\": \"" + scalar +
         "\", \"fp_contract\": \"fast\", \"samples\": 300, \"rows_judged\": " +
         std::to_string(match + boundary + mismatch) + ", \"match\": " + std::to_string(match) +
         ", \"boundary\": " + std::to_string(boundary) + ", \"mismatch\": " + std::to_string(mismatch) +
         ", \"ok\": true, \"insns_per_step\": {\"min\": 90, \"median\": 95, \"max\": 120}, \"text_bytes\": 12000, "
         "\"data_bytes\": 100, \"bss_bytes\": 9000, \"step_text_bytes\": 600, \"stack_bytes\": 48, "
         "\"stack_excludes\": [], \"trace\": \"t.csv\", \"fault_injection\": {\"gain\": \"G\", \"relative_error\": "
         "\"2^-12\", \"fp_contract\": \"off\", \"mismatch\": " + std::to_string(fault_mismatch) +
         ", \"rows\": 300, \"caught\": " + caught + "}}";
}

std::string report_of(const std::vector<std::string>& runs) {
  std::string text = "{\"tool\": \"scripts/pil\", \"ok\": true, \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) text += (i ? ",\n" : "\n") + runs[i];
  return text + "]}\n";
}

std::string pil_dir_with(const std::string& tag, const std::string& text) {
  const std::string dir = test::make_temp_dir(tag);
  test::write_text(dir + "/pil-report.json", text);
  return dir;
}

TEST(EvidencePil, TableRowsAreTheHandmadeRunsWithVerdictsFromTheCounts) {
  const std::string text = report_of({run("pr_sector_discrete", "cortex-m4", "float", 298, 2, 0, 17),
                                      run("block_control", "cortex-m7", "double", 490, 0, 10, 500),
                                      run("motor_discrete", "cortex-m7", "double", 499, 0, 0, 0, "true")});
  const std::string dir = pil_dir_with("pil-section", text);
  const PilSection s = PilSection::load(dir);
  EXPECT_EQ(s.text(), text);
  EXPECT_EQ(s.failed_runs(), 2u);  // block_control mismatches; motor_discrete's fault trace did not
  const std::string md = s.markdown();
  EXPECT_NE(md.find("| pr_sector_discrete | cortex-m4 | float | fast | 298 | 2 | 0 | 90 / 95 / 120 | 12000 | 100 | 48 "
                    "| caught | pass |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| block_control | cortex-m7 | double | fast | 490 | 0 | 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 48 | NOT caught | FAIL |"), std::string::npos) << md;
  EXPECT_NE(s.html().find("<td>motor_discrete</td>"), std::string::npos);
  EXPECT_TRUE(PilSection::load("").empty());
  fs::remove_all(dir);
}

TEST(EvidencePil, BadReportsAreInputErrorsNamingTheField) {
  const std::string good = run("pr_sector_discrete", "cortex-m4", "float", 300, 0, 0, 5);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string r = good;
    r.replace(r.find(from), from.size(), to);
    return report_of({good, r});
  };
  const test::BadInput cases[] = {
      {"{\"runs\": ", "invalid_json", ""},
      {"{\"tool\": 1}", "missing_field", "runs"},
      {"{\"runs\": []}", "wrong_type", "runs"},
      {replaced("\"pr_sector_discrete\"", "\"pid\""), "invalid_value", "runs[1].core"},
      {replaced("\"cortex-m4\"", "\"cortex-m0\""), "invalid_value", "runs[1].target"},
      {replaced("\"float\"", "\"double\""), "invalid_value", "runs[1].scalar"},  // the M4 runs float
      {replaced("\"match\": 300", "\"match\": 299"), "inconsistent", "runs[1].rows_judged"},
      {replaced("\"mismatch\": 0", "\"mismatch\": -1"), "wrong_type", "runs[1].mismatch"},
      {replaced("\"median\": 95", "\"median\": 200"), "inconsistent", "runs[1].insns_per_step"},
      {replaced("\"stack_bytes\": 48", "\"stack_bytes\": \"48\""), "wrong_type", "runs[1].stack_bytes"},
      {replaced("\"fault_injection\": {", "\"fault_injection\": {\"x\": 1, "), "", ""},  // extra members are fine
  };
  for (const test::BadInput& b : cases) {
    const std::string dir = pil_dir_with("pil-bad", b.text);
    if (b.code.empty()) {
      EXPECT_NO_THROW((void)PilSection::load(dir)) << b.text;
    } else {
      test::expect_input_error([&] { (void)PilSection::load(dir); }, b, dir + "/pil-report.json");
    }
    fs::remove_all(dir);
  }
}

// Through the binary: a bad --pil is exit 2 before any work; a good one joins the bundle, and a
// failed run makes the command exit 1 with the bundle written.
TEST(EvidencePil, BundleCarriesTheReportAndAFailedRunIsExitOne) {
  const test::NoFigures no_figures;  // the PIL section is what this test reads
  const std::string dir = test::make_temp_dir("evidence-pil-cli");
  const std::string bundle = dir + "/bundle";
  auto r = test::run_imsmc({"evidence", "--out", bundle, "--cases", "200", "--pil", dir + "/missing"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(Json::parse(r.out)["error"]["field"], "--pil");
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(bundle));
  EXPECT_EQ(test::run_imsmc({"evidence", "--out", bundle, "--pil", ""}).exit_code, 2);

  const std::string passing = report_of({run("flux_load_observer", "cortex-m4", "float", 500, 0, 0, 12)});
  test::write_text(dir + "/pil-report.json", passing);
  r = test::run_imsmc({"evidence", "--out", bundle, "--cases", "200", "--seed", "3", "--pil", dir});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(Json::parse(r.out)["target_runs_failed"], 0);
  test::expect_bundled(bundle, "pil-report.json", passing);
  EXPECT_NE(test::read_text(bundle + "/report.md").find("## Target-in-the-loop"), std::string::npos);
  EXPECT_EQ(test::run_imsmc({"evidence", "--verify", bundle}).exit_code, 0);

  test::write_text(dir + "/pil-report.json", report_of({run("flux_load_observer", "cortex-m4", "float", 499, 0, 1, 12)}));
  r = test::run_imsmc({"evidence", "--out", bundle, "--cases", "200", "--seed", "3", "--pil", dir});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(Json::parse(r.out)["target_runs_failed"], 1);
  EXPECT_NE(r.err.find("a target-in-the-loop run failed"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::oracle
