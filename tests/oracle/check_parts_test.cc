// `imsmc check --threads N` on a trace file reads it in N parts cut at line ends (one per
// thread, docs/cli.md "check"). The report and the error of a malformed trace must not depend
// on N: here a 4 MB trace (parts of at least 1 MiB) with comments, blank lines, CRLF rows and
// mismatches at and around the seams, and malformed rows placed on each side of each seam.
// The expected report is the one-thread run's, which reads the file as one stream: an
// independent path through the reader.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "discrete_law_trace.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

constexpr std::size_t kRows = 70000;  // ~63 bytes a row: ~4.4 MB, so 2 and 3 threads cut it

struct Trace {
  std::vector<std::string> lines;  // lines[0] is the header
  std::string text() const {
    std::string out;
    for (const std::string& l : lines) out += l;
    return out;
  }
};

Trace faithful_trace() {
  const std::vector<std::string> cycle = test::discrete_law_cycle();
  Trace t;
  t.lines.push_back("k,x1,x2,u\n");
  for (std::size_t k = 0; k < kRows; ++k) {
    if (k % 997 == 0) t.lines.push_back("# restart of the trajectory every 300 samples\n");
    if (k % 1499 == 0) t.lines.push_back("\n");
    t.lines.push_back(std::to_string(k) + cycle[k % cycle.size()] + (k % 7 == 0 ? "\r\n" : "\n"));
  }
  return t;
}

// Index in t.lines of the first line of each part for `parts` parts: the data bytes split
// evenly, each seam moved to just after the next line end (the reader's rule).
std::vector<std::size_t> seam_lines(const Trace& t, unsigned parts) {
  const std::size_t begin = t.lines[0].size();
  std::size_t total = 0;
  for (const std::string& l : t.lines) total += l.size();
  std::vector<std::size_t> seams;
  for (unsigned p = 1; p < parts; ++p) {
    const std::size_t cut = begin + (total - begin) * p / parts - 1;
    std::size_t offset = 0, i = 0;
    while (offset + t.lines[i].size() <= cut) offset += t.lines[i++].size();
    seams.push_back(i + 1);  // the line holding byte `cut` ends the part before
  }
  return seams;
}

Json check(const std::string& spec, const std::string& trace, unsigned threads, int& exit_code) {
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--threads", std::to_string(threads)});
  exit_code = r.exit_code;
  return Json::parse(r.out);
}

// The data lines on each side of the seams of `parts` parts (the last of a part, the first of
// the next).
std::vector<std::size_t> lines_at_seams(const Trace& t, unsigned parts) {
  std::vector<std::size_t> near;
  for (std::size_t s : seam_lines(t, parts)) {
    for (std::size_t i = s - 1; i <= s; ++i) {
      if (t.lines[i].find(',') != std::string::npos) near.push_back(i);
    }
  }
  return near;
}

TEST(CheckParts, MismatchesAtTheSeamsGiveTheSameReportOnEveryThreadCount) {
  const std::string dir = test::make_temp_dir("check_parts");
  const std::string spec = dir + "/spec.json";
  test::write_text(spec, kPaper1DiscreteSpec);
  Trace t = faithful_trace();
  // u of a row replaced by 12 (the law's u is never exactly 12 here): a mismatch.
  std::vector<std::size_t> corrupt = lines_at_seams(t, 2);
  for (std::size_t i : lines_at_seams(t, 3)) corrupt.push_back(i);
  for (std::size_t i = 10; i < t.lines.size(); i += t.lines.size() / 40) corrupt.push_back(i);
  std::size_t corrupted = 0;
  for (std::size_t i : corrupt) {
    std::string& l = t.lines[i];
    const std::size_t comma = l.rfind(',');
    if (comma == std::string::npos) continue;
    l = l.substr(0, comma) + ",0x1.8p+3\n";
    ++corrupted;
  }
  const std::string trace = dir + "/t.csv";
  test::write_text(trace, t.text());
  int code1 = 0;
  const Json one = check(spec, trace, 1, code1);
  EXPECT_EQ(code1, 1) << one.dump().substr(0, 400);
  EXPECT_EQ(one["rows"], kRows);
  EXPECT_GT(corrupted, 40u);
  EXPECT_EQ(one["mismatch"], corrupted);
  for (unsigned threads : {2u, 3u, 4u}) {
    int code = 0;
    EXPECT_EQ(check(spec, trace, threads, code), one) << threads << " threads";
    EXPECT_EQ(code, code1);
  }
}

TEST(CheckParts, AMalformedRowAtASeamIsTheSameErrorOnEveryThreadCount) {
  const std::string dir = test::make_temp_dir("check_parts_errors");
  const std::string spec = dir + "/spec.json";
  test::write_text(spec, kPaper1DiscreteSpec);
  const Trace faithful = faithful_trace();
  struct Damage {
    const char* name;
    std::string (*apply)(const std::string& line, const std::string& previous_k);
  };
  const Damage damages[] = {
      {"k repeated", [](const std::string& l, const std::string& prev) { return prev + l.substr(l.find(',')); }},
      {"ragged", [](const std::string& l, const std::string&) { return l.substr(0, l.rfind(',')) + "\n"; }},
      {"not a number", [](const std::string& l, const std::string&) { return l.substr(0, l.rfind(',')) + ",zz\n"; }},
  };
  for (unsigned parts : {2u, 3u}) {
    for (std::size_t i : lines_at_seams(faithful, parts)) {
      std::size_t p = i - 1;
      while (faithful.lines[p].find(',') == std::string::npos) --p;  // the data row before
      const std::string previous_k = faithful.lines[p].substr(0, faithful.lines[p].find(','));
      for (const Damage& d : damages) {
        SCOPED_TRACE(std::string(d.name) + " at line " + std::to_string(i + 1));
        Trace t = faithful;
        t.lines[i] = d.apply(t.lines[i], previous_k);
        const std::string trace = dir + "/t.csv";
        test::write_text(trace, t.text());
        int code1 = 0, code = 0;
        const Json one = check(spec, trace, 1, code1);
        ASSERT_EQ(code1, 2) << one.dump();
        EXPECT_NE(one["error"]["field"].get<std::string>().find(":" + std::to_string(i + 1)), std::string::npos)
            << one.dump();
        EXPECT_EQ(check(spec, trace, parts, code), one) << parts << " threads";
        EXPECT_EQ(code, 2);
      }
    }
  }
}

}  // namespace
}  // namespace imsmc::oracle
