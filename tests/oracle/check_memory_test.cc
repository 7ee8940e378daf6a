// `imsmc check` streams its trace: a 10^6-row trace goes through the real binary in bounded
// memory (peak resident set of the child under 64 MiB; the whole trace file is ~60 MB, so any
// copy of it would exceed the bound), with the same verdict for 1 and 2 threads.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

// Peak resident set (bytes) of the largest child waited for so far.
long peak_child_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss * 1024L;  // Linux: kilobytes
}

TEST(CheckMemory, AMillionRowTraceIsCheckedInBoundedMemory) {
  const std::string dir = test::make_temp_dir("check_memory");
  const std::string spec = dir + "/spec.json";
  test::write_text(spec, kPaper1DiscreteSpec);
  // The production double law in closed loop on the design model (6) with ZOH (closed form,
  // a_f = 0.1, b = 182.655, T = 0.01), restarted every 300 samples: every row is faithful.
  reference::ScopedDigits digits(50);
  const auto records = deployment_records(parse_json_exact(kPaper1DiscreteSpec), "");
  production::PrSectorDiscrete<double, 2> law(discrete_sector_gains<double, 2>(records[0]));
  const double a = 0.1, b = 182.655, T = 0.01, e = std::exp(-a * T);
  const double phi01 = (1 - e) / a, phi11 = e, g0 = b * (T - (1 - e) / a) / a, g1 = b * (1 - e) / a;
  std::vector<std::string> cycle;  // the 300 rows of one trajectory, without k
  double x1 = -3.14, x2 = 0;
  for (int k = 0; k < 300; ++k) {
    const double u = law.step({x1, x2}).u;
    cycle.push_back("," + reference::to_hex(x1) + "," + reference::to_hex(x2) + "," + reference::to_hex(u) + "\n");
    const double n1 = x1 + phi01 * x2 + g0 * u, n2 = phi11 * x2 + g1 * u;
    x1 = n1, x2 = n2;
  }
  constexpr long kRows = 1000000;
  const std::string trace = dir + "/big.csv";
  {
    std::ofstream out(trace);
    out << "k,x1,x2,u\n";
    for (long k = 0; k < kRows; ++k) out << k << cycle[static_cast<std::size_t>(k % 300)];
  }
  ASSERT_GT(std::filesystem::file_size(trace), 50u << 20);
  Json reports[2];
  for (int threads : {1, 2}) {
    const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--threads", std::to_string(threads)});
    ASSERT_EQ(r.exit_code, 0) << r.out.substr(0, 2000) << r.err;
    reports[threads - 1] = Json::parse(r.out);
    EXPECT_EQ(reports[threads - 1]["rows"], kRows);
  }
  EXPECT_EQ(reports[0], reports[1]);
  EXPECT_LT(peak_child_rss_bytes(), 64L << 20);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::oracle
