// The name lists of `imsmc simulate --help` and `imsmc diff --help` (through the binary) equal
// the lists in docs/cli.md "Names" and the lists the library accepts at run time.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

using Names = std::vector<std::string>;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// The lines of the ```text block right after the line `<!-- names: TAG -->` of docs/cli.md.
Names docs_list(const std::string& tag) {
  std::istringstream doc(test::read_text(IMSMC_SOURCE_DIR "/docs/cli.md"));
  std::string line;
  while (std::getline(doc, line) && line != "<!-- names: " + tag + " -->") {
  }
  Names names;
  if (!std::getline(doc, line) || line != "```text") return names;  // marker missing or misplaced
  while (std::getline(doc, line) && line != "```") names.push_back(trim(line));
  return names;
}

// The indented names below the line ending in "HEADING:" of a help text.
Names help_list(const std::string& help, const std::string& heading) {
  std::istringstream text(help);
  std::string line;
  while (std::getline(text, line) && (line.size() < heading.size() + 1 ||
                                      line.compare(line.size() - heading.size() - 1, std::string::npos,
                                                   heading + ":") != 0)) {
  }
  Names names;
  while (std::getline(text, line)) {
    const std::string name = trim(line);
    // A name is one word, indented under the heading; the next option ends the list.
    if (name.empty() || name[0] == '-' || name.find(' ') != std::string::npos) break;
    names.push_back(name);
  }
  return names;
}

Names diff_cores() {
  Names names;
  for (const auto& b : make_bindings()) {
    if (std::find(names.begin(), names.end(), b->core()) == names.end()) names.push_back(b->core());
  }
  return names;
}

// `imsmc COMMAND --help` lists under HEADING the names the library knows, and docs/cli.md's
// "Names" block DOCS_NAME lists the same.
void expect_help_list(const std::string& command, const std::string& heading, const Names& library,
                      const std::string& docs_name) {
  const auto r = test::run_imsmc({command, "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Names help = help_list(r.out, heading);
  EXPECT_EQ(help, library) << r.out;
  EXPECT_EQ(help, docs_list(docs_name)) << "docs/cli.md \"Names\" differs from --help:\n" << r.out;
}

TEST(HelpLists, SimulateScenariosEqualDocsAndLibrary) {
  expect_help_list("simulate", "Built-in scenarios", builtin_scenario_names(), "simulate scenarios");
}

TEST(HelpLists, DiffCoresEqualDocsAndLibrary) {
  expect_help_list("diff", "Laws and cores", diff_cores(), "diff cores");
}

}  // namespace
}  // namespace imsmc::oracle
