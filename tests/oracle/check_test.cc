// `imsmc check` on traces recorded from the production cores in closed loop on the discrete
// design model (the software-in-the-loop use case): a faithful trace passes, a corrupted sample
// is reported with its k and both values, and malformed traces exit 2 naming the line.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "discrete_law_trace.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

struct CheckFiles : test::TempDir {
  CheckFiles() : TempDir("check") {}
};

// Closed loop on Paper1DiscretePlant with the production discrete law, from x0 = (-3.14, 0).
template <typename F>
std::string discrete_trace(int steps, int corrupt_k = -1) {
  reference::ScopedDigits d(50);
  const auto records = deploy(parse_json_exact(kPaper1DiscreteSpec), "").records;
  production::PrSectorDiscrete<F, 2> law(discrete_sector_gains<F, 2>(records[0]));
  const test::Paper1DiscretePlant plant;
  std::ostringstream csv;
  csv << "k,x1,x2,u\n";
  double x1 = -3.14, x2 = 0;
  for (int k = 0; k < steps; ++k) {
    const std::array<F, 2> x{static_cast<F>(x1), static_cast<F>(x2)};
    F u = law.step(x).u;
    if (k == corrupt_k) u = std::nextafter(u, F(1e9)) * F(1.001);
    csv << k << "," << reference::to_hex(x[0]) << "," << reference::to_hex(x[1]) << "," << reference::to_hex(u) << "\n";
    const auto next = plant.next(x[0], x[1], u);
    x1 = next[0], x2 = next[1];
  }
  return csv.str();
}

TEST(Check, FaithfulProductionTracePasses) {
  CheckFiles f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  for (const char* scalar : {"double", "float"}) {
    const std::string trace = f.put(std::string("t_") + scalar + ".csv",
                                    std::string(scalar) == "float" ? discrete_trace<float>(300) : discrete_trace<double>(300));
    const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--scalar", scalar,
                                    "--report", f.dir + "/report.json"});
    EXPECT_EQ(r.exit_code, 0) << scalar << "\n" << r.out << r.err;
    const Json report = Json::parse(test::read_text(f.dir + "/report.json"));
    EXPECT_EQ(report["rows"], 300);
    EXPECT_EQ(report["mismatch"], 0);
  }
}

TEST(Check, CorruptedSampleIsReportedWithItsIndex) {
  CheckFiles f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  const std::string trace = f.put("t.csv", discrete_trace<double>(50, /*corrupt_k=*/0));
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_GE(report["mismatch"].get<int>(), 1);
  EXPECT_EQ(report["first_mismatch"]["k"], 0);
  EXPECT_EQ(report["first_mismatch"]["field"], "u");
  EXPECT_TRUE(report["first_mismatch"].contains("tolerance"));
  EXPECT_EQ(report["first_mismatch"]["external"].get<std::string>().substr(0, 2), "0x");
}

TEST(Check, MalformedTracesExit2NamingTheLine) {
  CheckFiles f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  struct Case {
    const char* csv;
    const char* code;
    const char* where;
  } cases[] = {{"", "empty_trace", ""},
               {"k,x1,u\n0,1,2\n", "missing_column", ":1"},
               {"k,x1,x2,u\n0,1,2,3\n1,1,2\n", "ragged_row", ":3"},
               {"k,x1,x2,u\n0,1,zz,3\n", "not_a_number", ":2:x2"}};
  int i = 0;
  for (const Case& c : cases) {
    const std::string trace = f.put("bad" + std::to_string(i++) + ".csv", c.csv);
    const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--report", f.dir + "/r.json"});
    EXPECT_EQ(r.exit_code, 2) << c.csv;
    const Json out = Json::parse(r.out);
    EXPECT_EQ(out["error"]["code"], c.code) << c.csv;
    EXPECT_NE(out["error"]["field"].get<std::string>().find(c.where), std::string::npos) << out.dump();
    EXPECT_FALSE(std::filesystem::exists(f.dir + "/r.json")) << "no report on invalid input";
  }
}

// Item: the sample index is read and checked through the real binary.
TEST(Check, BadSampleIndicesExit2NamingTheCell) {
  CheckFiles f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  const std::string good = discrete_trace<double>(4);  // rows k = 0..3 on lines 2..5
  auto with_k = [&](int line, const std::string& k) {  // replaces the k cell of a line
    std::string t = good;
    std::size_t at = 0;
    for (int l = 1; l < line; ++l) at = t.find('\n', at) + 1;
    t.replace(at, t.find(',', at) - at, k);
    return t;
  };
  struct Case {
    std::string csv;
    const char* code;
    int line;
  } cases[] = {{with_k(3, "abc"), "not_an_index", 3},
               {with_k(3, "nan"), "not_an_index", 3},
               {with_k(3, "1.5"), "not_an_index", 3},
               {with_k(3, "-1"), "not_an_index", 3},
               {with_k(3, std::string("1\0", 2)), "invalid_character", 3},
               {with_k(3, "99999999999999999999"), "not_an_index", 3},
               {with_k(3, "0"), "index_not_increasing", 3},   // duplicate
               {with_k(3, "5"), "index_not_increasing", 4}};  // shuffled: 0, 5, 2
  for (const Case& c : cases) {
    const std::string trace = f.put("bad.csv", c.csv);
    const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace});
    EXPECT_EQ(r.exit_code, 2) << c.code << "\n" << r.out << r.err;
    const Json out = Json::parse(r.out);
    EXPECT_EQ(out["error"]["code"], c.code);
    EXPECT_EQ(out["error"]["field"], trace + ":" + std::to_string(c.line) + ":k");
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // Gaps are allowed: k = 0, 1, 7, 30.
  const std::string gapped = f.put("gapped.csv", with_k(5, "30").replace(good.find("\n2,") + 1, 1, "7"));
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", gapped});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(Json::parse(r.out)["rows"], 4);
}

TEST(Check, UndecodableAndHugeCellsExit2Cleanly) {
  CheckFiles f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  std::string csv = discrete_trace<double>(3);
  csv.insert(csv.find("\n1,") + 3, "\xFF");  // line 3, start of x1
  const std::string trace = f.put("ff.csv", csv);
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  const Json out = Json::parse(r.out);
  EXPECT_EQ(out["error"]["code"], "invalid_utf8");
  EXPECT_EQ(out["error"]["field"], trace + ":3:x1");
  EXPECT_NE(out["error"]["message"].get<std::string>().find("\\xFF"), std::string::npos) << r.out;

  std::string huge = discrete_trace<double>(3);
  huge.insert(huge.find("\n1,") + 3, std::string(5 << 20, '7'));
  const auto start = std::chrono::steady_clock::now();
  const auto h = test::run_imsmc({"check", "--spec", spec, "--trace", f.put("huge.csv", huge)});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(h.exit_code, 2) << h.out << h.err;
  EXPECT_EQ(Json::parse(h.out)["error"]["code"], "cell_too_long");
}

TEST(Check, ReadsTheTraceFromStdinAndWritesWellFormedJunit) {
  CheckFiles f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  // An ignored column whose name needs XML escaping ends up in the report only.
  std::istringstream lines(discrete_trace<double>(50));
  std::string csv;
  for (std::string line; std::getline(lines, line);) csv += line + (csv.empty() ? ",<n&\"'>\n" : ",x\n");
  const std::string junit = f.dir + "/j&.xml";
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", "-", "--junit", junit}, csv);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["trace"], "<stdin>");
  EXPECT_EQ(report["rows"], 50);
  EXPECT_EQ(report["ignored_columns"], Json::array({"<n&\"'>"}));
  const std::string xml = test::read_text(junit);
  EXPECT_NE(xml.find("tests=\"1\" failures=\"0\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("<stdin>"), std::string::npos) << "escaped: " << xml;
  EXPECT_NE(xml.find("&lt;stdin&gt;"), std::string::npos) << xml;
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout '" + junit + "'").c_str()), 0) << xml;
  }
  // A malformed trace on stdin names <stdin> and its line.
  const auto bad = test::run_imsmc({"check", "--spec", spec, "--trace", "-"}, "k,x1,x2,u\n0,1,2,3\n0,1,2,3\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(Json::parse(bad.out)["error"]["field"], "<stdin>:3:k");
}

}  // namespace
}  // namespace imsmc::oracle
