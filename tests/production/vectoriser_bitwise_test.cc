// The benchmark times the production cores built with extra flags (IMSMC_TIMED_PRODUCTION_OPTIONS:
// -fno-tree-slp-vectorize under GCC, docs/benchmarks.md), while every test checks them built
// with the project's flags. What lets those timings stand for the tested code: the flags change
// no bit of any output. GCC's vectoriser never reassociates without -ffast-math and lane-wise
// SSE2 arithmetic rounds as the scalar code does, so the copies' running hashes must be equal.
// This is evidence about these call sites, not a proof for every inlining context. Under clang,
// and in builds without the vectoriser (-O0, -O1), the copies are the same code.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"

namespace imsmc::production::test {
namespace {

std::vector<std::string> hash_lines(const char* exe) {
  const auto result = imsmc::test::run_program(exe, {});
  EXPECT_EQ(result.exit_code, 0) << exe << ": " << result.err;
  std::vector<std::string> lines;
  std::istringstream in(result.out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The first line (case, samples so far, running hash) where two copies differ, or "".
std::string first_difference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] != b[i]) return "'" + a[i] + "' vs '" + b[i] + "'";
  }
  return a.size() == b.size() ? std::string() : "different line counts";
}

TEST(VectoriserBitwise, BenchFlagsChangeNoOutputBit) {
  const auto project = hash_lines(IMSMC_TWIN_PROJECT_FLAGS);
  const auto bench = hash_lines(IMSMC_TWIN_BENCH_FLAGS);
  ASSERT_EQ(project.size(), 240u);  // (2 x 20000 + 2 x 100000) samples / 1000 per line
  EXPECT_EQ(first_difference(project, bench), "") << "first block whose running hash differs (project vs bench flags)";
}

/// Control: a flag that does change results (-ffast-math: reassociation, finiteness tests
/// folded away) must show up as a difference; if it did not, the test above would prove
/// nothing. Unoptimised builds are skipped: there -ffast-math need not change any instruction
/// (clang -O0 does not), and neither does the vectoriser flag.
TEST(VectoriserBitwise, FastMathControlChangesBits) {
#ifndef __OPTIMIZE__
  GTEST_SKIP() << "unoptimised build: -ffast-math need not change the code";
#endif
  const auto project = hash_lines(IMSMC_TWIN_PROJECT_FLAGS);
  const auto fast_math = hash_lines(IMSMC_TWIN_FAST_MATH);
  ASSERT_EQ(project.size(), fast_math.size());
  EXPECT_NE(first_difference(project, fast_math), "");
}

}  // namespace
}  // namespace imsmc::production::test
