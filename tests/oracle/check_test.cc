// `imsmc check` on traces recorded from the production cores in closed loop on the discrete
// design model (the software-in-the-loop use case): a faithful trace passes, a corrupted sample
// is reported with its k and both values, and malformed traces exit 2 naming the line.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "imsmc/oracle/deployment.hpp"
#include "imsmc/oracle/json_io.hpp"
#include "imsmc/oracle/paper_specs.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

struct Files {
  std::string dir = test::make_temp_dir("check");
  ~Files() { std::filesystem::remove_all(dir); }
  std::string put(const std::string& name, const std::string& text) {
    test::write_text(dir + "/" + name, text);
    return dir + "/" + name;
  }
};

// Closed loop x+ = Phi x + Gamma u with the production discrete law, Phi/Gamma of
// [P1 (41)] (closed form, a_f = 0.1, b = 182.655, T = 0.01), from x0 = (-3.14, 0).
template <typename F>
std::string discrete_trace(int steps, int corrupt_k = -1) {
  reference::ScopedDigits d(50);
  const auto records = deployment_records(parse_json_exact(kPaper1DiscreteSpec), "");
  production::PrSectorDiscrete<F, 2> law(discrete_sector_gains<F, 2>(records[0]));
  const double a = 0.1, b = 182.655, T = 0.01, e = std::exp(-a * T);
  const double phi01 = (1 - e) / a, phi11 = e;
  const double g0 = b * (T - (1 - e) / a) / a, g1 = b * (1 - e) / a;
  std::ostringstream csv;
  csv << "k,x1,x2,u\n";
  double x1 = -3.14, x2 = 0;
  for (int k = 0; k < steps; ++k) {
    const std::array<F, 2> x{static_cast<F>(x1), static_cast<F>(x2)};
    F u = law.step(x).u;
    if (k == corrupt_k) u = std::nextafter(u, F(1e9)) * F(1.001);
    csv << k << "," << reference::to_hex(x[0]) << "," << reference::to_hex(x[1]) << "," << reference::to_hex(u) << "\n";
    const double nx1 = x[0] + phi01 * x[1] + g0 * u, nx2 = phi11 * x[1] + g1 * u;
    x1 = nx1, x2 = nx2;
  }
  return csv.str();
}

TEST(Check, FaithfulProductionTracePasses) {
  Files f;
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
  Files f;
  const std::string spec = f.put("spec.json", kPaper1DiscreteSpec);
  const std::string trace = f.put("t.csv", discrete_trace<double>(50, /*corrupt_k=*/0));
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_GE(report["mismatch"].get<int>(), 1);
  EXPECT_EQ(report["first_mismatch"]["k"], "0");
  EXPECT_EQ(report["first_mismatch"]["field"], "u");
  EXPECT_TRUE(report["first_mismatch"].contains("tolerance"));
  EXPECT_EQ(report["first_mismatch"]["external"].get<std::string>().substr(0, 2), "0x");
}

TEST(Check, MalformedTracesExit2NamingTheLine) {
  Files f;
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

}  // namespace
}  // namespace imsmc::oracle
