// `imsmc check` streams its trace: a 10^6-row trace goes through the real binary in bounded
// memory (peak resident set of the child under 64 MiB; the whole trace file is ~60 MB, so any
// copy of it would exceed the bound), with the same verdict for 1 and 2 threads.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include "discrete_law_trace.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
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
  const std::vector<std::string> cycle = test::discrete_law_cycle();
  constexpr long kRows = 1000000;
  const std::string trace = dir + "/big.csv";
  {
    std::ofstream out(trace);
    out << "k,x1,x2,u\n";
    for (long k = 0; k < kRows; ++k) out << k << cycle[static_cast<std::size_t>(k % 300)] << "\n";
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
