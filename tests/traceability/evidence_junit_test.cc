// `imsmc evidence --junit FILE`: traceability.json gives each requirement of
// docs/requirements.json the result its tests have in the JUnit file (expected values computed
// here from the handmade file with the documented rule), the report gains the table, a bundle
// without --junit differs from one with it only there, and a malformed JUnit file is exit 2
// naming the file before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "imsmc/oracle/evidence/traceability.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {
namespace {
namespace fs = std::filesystem;
using oracle::Json;

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

Json shipped_requirement_list() { return Json::parse(read_text(IMSMC_SOURCE_DIR "/docs/requirements.json"))["requirements"]; }

// The handmade verdicts: the tests of the first ten requirements pass, except one test of each
// of four requirements (one that no other requirement names): in the first it fails (a
// <failure> child), in the second it is skipped, in the third it is missing from the file, in
// the fourth it fails in CTest's style (status="fail"). `special` holds those four ids in order.
struct Handmade {
  std::string xml;
  std::set<std::string> passed, failed;  // every other test: absent or skipped
  std::vector<std::string> special;
};

std::string exclusive_test(const Json& requirement, const std::map<std::string, int>& uses) {
  for (const Json& t : requirement["tests"]) {
    if (uses.at(t) == 1) return t;
  }
  return "";
}

Handmade handmade_junit(const Json& requirements) {
  std::map<std::string, int> uses;
  for (const Json& r : requirements) {
    for (const Json& t : r["tests"]) ++uses[t];
  }
  Handmade h;
  std::map<std::string, int> kind;  // test -> 0 fail, 1 skipped, 2 missing, 3 status fail
  for (std::size_t i = 0; i < requirements.size() && h.special.size() < 4; ++i) {
    const std::string t = exclusive_test(requirements[i], uses);
    if (t.empty()) continue;
    kind[t] = static_cast<int>(h.special.size());
    h.special.push_back(requirements[i]["id"]);
  }
  h.xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- handmade -->\n<testsuite name=\"imsmc\">\n";
  std::set<std::string> written;
  for (std::size_t i = 0; i < requirements.size(); ++i) {
    const std::string id = requirements[i]["id"];
    const bool listed = i < 10 || std::count(h.special.begin(), h.special.end(), id) > 0;
    if (!listed) continue;
    for (const Json& test : requirements[i]["tests"]) {
      const std::string name = test;
      if (!written.insert(name).second) continue;
      const auto special = kind.find(name);
      std::string body = "<system-out>ok &#x41;&#65;</system-out>", status = "run";
      if (special == kind.end()) {
        h.passed.insert(name);
      } else if (special->second == 0) {
        body = "<failure message=\"expected &lt;1&gt;\"/>", status = "fail";
        h.failed.insert(name);
      } else if (special->second == 1) {
        body = "<skipped message=\"SKIP_RETURN_CODE=77\"/>", status = "notrun";
      } else if (special->second == 2) {
        continue;  // missing from the file
      } else {
        body = "<system-out><![CDATA[<boom> & more]]></system-out>", status = "fail";
        h.failed.insert(name);
      }
      h.xml += "  <testcase name=\"" + xml_escape(name) + "\" classname=\"x\" status=\"" + status + "\">" + body +
               "</testcase>\n";
    }
  }
  h.xml += "</testsuite>\n";
  return h;
}

// The documented rule, applied to the handmade verdicts.
std::string expected_result(const Json& requirement, const Handmade& h) {
  bool all_passed = true, any_failed = false;
  for (const Json& t : requirement["tests"]) {
    all_passed = all_passed && h.passed.count(t) != 0;
    any_failed = any_failed || h.failed.count(t) != 0;
  }
  return any_failed ? "fail" : all_passed ? "pass" : "not_run";
}

TEST(EvidenceJunit, HandmadeJunitDecidesEachRequirement) {
  const NoFigures no_figures;  // the traceability section is what this test reads
  const std::string dir = make_temp_dir("evidence-junit");
  const Json requirements = shipped_requirement_list();
  const Handmade h = handmade_junit(requirements);
  write_text(dir + "/junit.xml", h.xml);
  const auto r = run_imsmc({"evidence", "--cases", "50", "--seed", "1", "--junit", dir + "/junit.xml", "--out", dir + "/b"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Json trace = oracle::read_json_file(dir + "/b/traceability.json");
  ASSERT_EQ(trace["requirements"].size(), requirements.size());
  std::map<std::string, int> seen;
  std::map<std::string, std::string> result_of;
  for (std::size_t i = 0; i < requirements.size(); ++i) {
    const Json& got = trace["requirements"][i];
    EXPECT_EQ(got["id"], requirements[i]["id"]);
    EXPECT_EQ(got["tests"], requirements[i]["tests"]);
    EXPECT_EQ(got["obligations"], requirements[i]["obligations"]);
    const std::string expected = expected_result(requirements[i], h);
    EXPECT_EQ(got["result"], expected) << got["id"];
    ++seen[expected];
    result_of[got["id"]] = got["result"];
  }
  ASSERT_EQ(h.special.size(), 4u);
  EXPECT_EQ(result_of[h.special[0]], "fail") << "a <failure> child";
  EXPECT_EQ(result_of[h.special[1]], "not_run") << "a skipped test";
  EXPECT_EQ(result_of[h.special[2]], "not_run") << "a test missing from the file";
  EXPECT_EQ(result_of[h.special[3]], "fail") << "status=\"fail\"";
  EXPECT_GE(seen["pass"], 2);
  EXPECT_EQ(trace["counts"]["pass"], seen["pass"]);
  EXPECT_EQ(trace["counts"]["fail"], seen["fail"]);
  EXPECT_EQ(trace["junit"]["test_cases"], h.passed.size() + h.failed.size() + 1);  // + the skipped one
  // The report's table, in Markdown and HTML.
  const std::string md = read_text(dir + "/b/report.md");
  const std::string first = requirements[0]["id"], second = requirements[1]["id"];
  EXPECT_NE(md.find("## Requirement results"), std::string::npos);
  EXPECT_NE(md.find("| " + first + " | "), std::string::npos);
  EXPECT_NE(md.find(" | " + expected_result(requirements[0], h) + " |\n"), std::string::npos);
  EXPECT_NE(read_text(dir + "/b/report.html").find("<td>" + second + "</td>"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/b/docs/tool-qualification.md"));
  EXPECT_EQ(run_imsmc({"evidence", "--verify", dir + "/b"}).exit_code, 0) << "the new files are in the manifest";
  fs::remove_all(dir);
}

TEST(EvidenceJunit, WithoutJunitOnlyTheTraceabilityDiffers) {
  // Both bundles without figures: that the figures of equal inputs are equal bytes is
  // Evidence.BundleIsCompleteHashedAndReproducible's to show.
  const NoFigures no_figures;
  const std::string dir = make_temp_dir("evidence-junit");
  const Handmade h = handmade_junit(shipped_requirement_list());
  write_text(dir + "/junit.xml", h.xml);
  ASSERT_EQ(run_imsmc({"evidence", "--cases", "50", "--seed", "1", "--out", dir + "/plain"}).exit_code, 0);
  ASSERT_EQ(run_imsmc({"evidence", "--cases", "50", "--seed", "1", "--junit", dir + "/junit.xml", "--out", dir + "/j"})
                .exit_code,
            0);
  const Json plain = oracle::read_json_file(dir + "/plain/traceability.json");
  for (const Json& r : plain["requirements"]) EXPECT_EQ(r["result"], "not_run") << r["id"];
  EXPECT_TRUE(plain["junit"].is_null());
  const std::set<std::string> may_differ{"traceability.json", "report.md", "report.html", "manifest.json"};
  for (const auto& entry : fs::recursive_directory_iterator(dir + "/plain")) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), dir + "/plain").string();
    if (may_differ.count(rel) != 0) continue;
    EXPECT_EQ(read_text(entry.path().string()), read_text(dir + "/j/" + rel)) << rel;
  }
  // The reports agree from the designs up to the new section (the verdict before them counts
  // the requirement results).
  const std::string a = read_text(dir + "/plain/report.md"), b = read_text(dir + "/j/report.md");
  const auto middle = [](const std::string& report) {
    const std::size_t designs = report.find("\n## Designs"), section = report.find("\n## Requirement results");
    EXPECT_NE(designs, std::string::npos);
    EXPECT_NE(section, std::string::npos);
    return designs < section && section != std::string::npos ? report.substr(designs, section - designs) : "";
  };
  EXPECT_NE(middle(a), "");
  EXPECT_EQ(middle(a), middle(b));
  fs::remove_all(dir);
}

TEST(EvidenceJunit, MalformedJunitExits2NamingTheFileBeforeAnyWork) {
  const std::string dir = make_temp_dir("evidence-junit");
  const std::string ok_case = "<testsuite><testcase name=\"a\"/></testsuite>";
  const std::pair<std::string, std::string> cases[] = {
      {"", "empty_junit"},
      {"not xml at all", "malformed_junit"},
      {"<testsuite><testcase name=\"a\">", "malformed_junit"},
      {"<!DOCTYPE x [<!ENTITY a \"aaaa\">]><testsuite/>", "unsupported_xml"},
      {"<testsuite><testcase name=\"\xff\"/></testsuite>", "invalid_utf8"},
      {std::string("<testsuite><testcase name=\"a") + '\0' + "\"/></testsuite>", "invalid_character"},
      {"<testsuite><testcase name=\"a\"></testsuite></testcase>", "malformed_junit"},
      {"<testsuite><testcase name=\"&bomb;\"/></testsuite>", "bad_entity"},
      {"<testsuite><testcase name=\"&#0;\"/></testsuite>", "bad_entity"},
      {"<testsuite><testcase classname=\"x\"/></testsuite>", "missing_attribute"},
      {"<testsuite><testcase name=\"a\"/><testcase name=\"a\"/></testsuite>", "duplicate_test"},
      {"<testsuite><testcase name=\"a\" name=\"b\"/></testsuite>", "duplicate_attribute"},
      {"<html><body/></html>", "not_junit"},
      {"<testcase name=\"a\"/>", "not_junit"},
      {"<testsuites><testcase name=\"a\"/></testsuites>", "malformed_junit"},
      {"<testsuite>" + std::string(40 * 3, ' ') + std::string(40, '<') + "</testsuite>", "malformed_junit"},
      {ok_case + "<testsuite/>", "malformed_junit"},
  };
  std::string deep = "<testsuites>";
  for (int i = 0; i < 40; ++i) deep += "<testsuite>";
  for (int i = 0; i < 40; ++i) deep += "</testsuite>";
  deep += "</testsuites>";
  std::vector<std::pair<std::string, std::string>> all(std::begin(cases), std::end(cases));
  all.emplace_back(deep, "too_deep");
  all.emplace_back("<testsuite>" + std::string(oracle::kMaxJunitBytes, ' ') + "</testsuite>", "too_large");
  int index = 0;
  for (const auto& [xml, code] : all) {
    const std::string file = dir + "/junit-" + std::to_string(index++) + ".xml";
    write_text(file, xml);
    const auto r = run_imsmc({"evidence", "--cases", "50", "--junit", file, "--out", dir + "/out"});
    EXPECT_EQ(r.exit_code, 2) << code << ": " << r.out << r.err;
    const Json error = Json::parse(r.out)["error"];
    EXPECT_EQ(error["code"], code) << r.out;
    EXPECT_NE(error["field"].get<std::string>().find(file), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out")) << code;
  }
  // A missing file, a directory, an empty name, and --junit with --verify.
  for (const std::string& bad : {dir + "/absent.xml", dir}) {
    const auto r = run_imsmc({"evidence", "--junit", bad, "--out", dir + "/out"});
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_EQ(Json::parse(r.out)["error"]["code"], "io_error");
  }
  EXPECT_EQ(run_imsmc({"evidence", "--junit", "", "--out", dir + "/out"}).exit_code, 2);
  EXPECT_EQ(run_imsmc({"evidence", "--junit", dir + "/junit-0.xml", "--verify", dir}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

TEST(EvidenceJunit, ReaderOutcomesEntitiesAndPositions) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<testsuites>\n <testsuite name=\"s\">\n"
      "  <testcase name=\"a&amp;b &#x41;&#66;\"/>\n"
      "  <testcase name='f1'><failure/></testcase>\n"
      "  <testcase name=\"f2\"><error message=\"x\"/></testcase>\n"
      "  <testcase name=\"f3\" status=\"fail\"/>\n"
      "  <testcase name=\"s1\"><skipped/></testcase>\n"
      "  <testcase name=\"s2\" status=\"disabled\"/>\n"
      "  <testcase name=\"p2\" status=\"run\"><system-out>&lt;done&gt;</system-out></testcase>\n"
      " </testsuite>\n</testsuites>\n";
  const auto results = oracle::parse_junit(xml, "j.xml");
  using oracle::TestOutcome;
  const std::map<std::string, TestOutcome> expected{
      {"a&b AB", TestOutcome::kPassed}, {"f1", TestOutcome::kFailed},   {"f2", TestOutcome::kFailed},
      {"f3", TestOutcome::kFailed},     {"s1", TestOutcome::kNotRun},   {"s2", TestOutcome::kNotRun},
      {"p2", TestOutcome::kPassed}};
  EXPECT_EQ(results.outcomes, expected);
  // The position of a problem: line 3, column 13 is the "&" of "&nope;".
  try {
    oracle::parse_junit("<testsuite>\n<testcase name=\"x\"/>\n<testcase x=\"&nope;\"/></testsuite>", "j.xml");
    ADD_FAILURE() << "accepted an unknown entity";
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), "bad_entity");
    EXPECT_EQ(e.field(), "j.xml:3:14");
  }
}

// A JUnit file CTest writes itself (`ctest --output-junit`, as scripts/test does) is read.
TEST(EvidenceJunit, ReadsTheJunitFileCtestWrites) {
  const std::string dir = make_temp_dir("evidence-junit");
  const auto r = run_program(IMSMC_CTEST_COMMAND, {"--test-dir", IMSMC_BINARY_DIR, "-R", "^repo\\.layers$",
                                                   "--overwrite", "BuildName=imsmc", "--output-junit", dir + "/j.xml"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto results = oracle::read_junit_file(dir + "/j.xml");
  ASSERT_EQ(results.outcomes.size(), 1u);
  EXPECT_EQ(results.outcomes.at("repo.layers"), oracle::TestOutcome::kPassed);
  EXPECT_NE(read_text(dir + "/j.xml").find("<testsuite name=\"imsmc\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::test
