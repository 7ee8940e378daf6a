// docs/requirements.json: every requirement has a test, and every link names something that
// exists: CTest tests of this build (`ctest --show-only=json-v1`), symbols declared in the source
// tree (the rule of requirements_check.hpp), obligations of the certificates `imsmc prove` writes
// for the shipped specs, and the cores `imsmc diff --help` lists. A deliberately broken copy is
// rejected naming each broken link.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "requirements_check.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {
namespace {
namespace fs = std::filesystem;
using oracle::Json;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// The cores listed under "Laws and cores:" of `imsmc diff --help`.
std::set<std::string> diff_cores() {
  const auto r = run_imsmc({"diff", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream help(r.out);
  std::string line;
  while (std::getline(help, line) && line.find("Laws and cores:") == std::string::npos) {
  }
  std::set<std::string> cores;
  while (std::getline(help, line)) {
    const std::string name = trim(line);
    if (name.empty() || name[0] == '-' || name.find(' ') != std::string::npos) break;
    cores.insert(name);
  }
  return cores;
}

// Obligation ids of the certificates of every shipped spec, at both deployed scalars.
std::set<std::string> shipped_obligations() {
  std::set<std::string> ids;
  for (const auto& spec : fs::directory_iterator(IMSMC_SOURCE_DIR "/oracle/specs")) {
    if (spec.path().extension() != ".json") continue;
    for (const char* scalar : {"float", "double"}) {
      const auto r = run_imsmc({"prove", spec.path().string(), "--scalar", scalar});
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << spec.path() << r.err;  // 1: a refuted obligation
      const Json certificate = Json::parse(r.out);
      for (const Json& o : certificate.at("obligations")) ids.insert(o.at("id").get<std::string>());
    }
  }
  return ids;
}

const LinkTargets& targets() {
  static const LinkTargets t = [] {
    LinkTargets t;
    const auto r = run_program(IMSMC_CTEST_COMMAND, {"--test-dir", IMSMC_BINARY_DIR, "--show-only=json-v1"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    add_ctest_names(Json::parse(r.out), t);
    t.obligations = shipped_obligations();
    t.cores = diff_cores();
    t.equation_tags = equation_heading_tags(read_text(IMSMC_SOURCE_DIR "/docs/equations.md"));
    return t;
  }();
  return t;
}

const std::vector<SourceFile>& sources() {
  static const std::vector<SourceFile> s = load_sources(IMSMC_SOURCE_DIR);
  return s;
}

Json shipped_requirements() { return Json::parse(read_text(IMSMC_SOURCE_DIR "/docs/requirements.json")); }

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

bool mentions(const std::vector<std::string>& problems, const std::string& needle) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const std::string& p) { return p.find(needle) != std::string::npos; });
}

TEST(Traceability, EveryRequirementHasATestAndEveryLinkResolves) {
  ASSERT_GT(targets().tests.size(), 100u);
  ASSERT_FALSE(targets().obligations.empty());
  ASSERT_EQ(targets().cores.size(), 9u);
  const Json doc = shipped_requirements();
  const auto problems = check_requirements(doc, targets(), sources());
  EXPECT_TRUE(problems.empty()) << "docs/requirements.json:\n" << joined(problems);
  EXPECT_GE(doc.at("requirements").size(), 50u);
}

TEST(Traceability, ABrokenRequirementsFileIsRejected) {
  Json doc = shipped_requirements();
  Json& reqs = doc["requirements"];
  reqs[0]["tests"] = Json::array();                                         // no test at all
  reqs[1]["tests"].push_back("Nobody.WroteThisTest");                       // a missing test
  reqs[2]["reference"].push_back("imsmc::reference::no_such_function");     // a dangling symbol
  reqs[3]["production"].push_back("imsmc::production::BlockControl::fly");  // a dangling member
  reqs[4]["obligations"].push_back("pr_continuous.imaginary");              // not in any certificate
  reqs[5]["campaign_cores"].push_back("closed_loop/teleport");              // not a diff core
  reqs[7]["id"] = reqs[6]["id"];                                            // an id used twice
  const std::string id0 = reqs[0]["id"], id1 = reqs[1]["id"], id2 = reqs[2]["id"], id3 = reqs[3]["id"];
  const std::string id4 = reqs[4]["id"], id5 = reqs[5]["id"], id6 = reqs[6]["id"];
  const auto problems = check_requirements(doc, targets(), sources());
  EXPECT_TRUE(mentions(problems, id0 + ": no test")) << joined(problems);
  EXPECT_TRUE(mentions(problems, id1 + ": test \"Nobody.WroteThisTest\" is not a CTest test")) << joined(problems);
  EXPECT_TRUE(mentions(problems, id2 + ": reference symbol \"imsmc::reference::no_such_function\"")) << joined(problems);
  EXPECT_TRUE(mentions(problems, id3 + ": production symbol \"imsmc::production::BlockControl::fly\"")) << joined(problems);
  EXPECT_TRUE(mentions(problems, id4 + ": obligation \"pr_continuous.imaginary\"")) << joined(problems);
  EXPECT_TRUE(mentions(problems, id5 + ": campaign core \"closed_loop/teleport\"")) << joined(problems);
  EXPECT_TRUE(mentions(problems, id6 + ": the id is used twice")) << joined(problems);
  EXPECT_EQ(problems.size(), 7u) << joined(problems);

  // An erratum no requirement cites is reported, unless not_covered gives a reason.
  Json uncited = shipped_requirements();
  auto& list = uncited["requirements"];
  list.erase(std::remove_if(list.begin(), list.end(), [](const Json& r) { return r["id"] == "REQ-P2-ERRATA-6"; }),
             list.end());
  EXPECT_TRUE(mentions(check_requirements(uncited, targets(), sources()), "[P2 errata 6] is cited by no requirement"));
}

TEST(Traceability, OnlyADeclarationResolvesASymbol) {
  const std::vector<SourceFile> tree{
      {"reference/include/imsmc/reference/a.hpp",
       {"namespace imsmc::reference {", "template <typename T>", "Zoh<T> zoh(const Mat<T>& A);", "struct Zoh {",
        "  T phi() const;", "};", "inline constexpr int kLimit = 3;", "}"}},
      {"oracle/src/io/b.cc", {"namespace imsmc::oracle {", "void f() {", "  return helper(1);", "  x = value;", "}", "}"}},
  };
  EXPECT_TRUE(symbol_declared(tree, "imsmc::reference::zoh"));
  EXPECT_TRUE(symbol_declared(tree, "imsmc::reference::Zoh"));
  EXPECT_TRUE(symbol_declared(tree, "imsmc::reference::Zoh::phi"));
  EXPECT_TRUE(symbol_declared(tree, "imsmc::reference::kLimit"));
  EXPECT_TRUE(symbol_declared(tree, "imsmc::oracle::f"));
  EXPECT_FALSE(symbol_declared(tree, "imsmc::oracle::helper")) << "a call is not a declaration";
  EXPECT_FALSE(symbol_declared(tree, "imsmc::oracle::value")) << "an assignment is not a declaration";
  EXPECT_FALSE(symbol_declared(tree, "imsmc::production::zoh")) << "declared in another layer";
  EXPECT_FALSE(symbol_declared(tree, "imsmc::reference::Zoh::psi"));
  EXPECT_FALSE(symbol_declared(tree, "reference::zoh")) << "not qualified from imsmc";
  // The real tree: a comment mention is not a declaration (load_sources cuts comments off).
  EXPECT_TRUE(symbol_declared(sources(), "imsmc::reference::care"));
  EXPECT_FALSE(symbol_declared(sources(), "imsmc::reference::PrSectorDiscrete"));
}

}  // namespace
}  // namespace imsmc::test
