// Trace CSV loading for `imsmc check`: every malformed shape is an InputError naming the line.
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/trace_csv.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/compare.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

struct Fixture {
  std::string dir = test::make_temp_dir("trace");
  ~Fixture() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& text) {
    const std::string p = dir + "/t" + std::to_string(n++) + ".csv";
    test::write_text(p, text);
    return p;
  }
  int n = 0;
};

std::pair<std::string, std::string> error_of(const std::string& path) {
  try {
    read_trace_csv(path, {"k", "x1", "x2", "u"});
  } catch (const InputError& e) {
    return {e.code(), e.field()};
  }
  return {"(none)", ""};
}

TEST(TraceCsv, ReadsHexAndDecimalCellsAsTheDeclaredScalar) {
  Fixture f;
  const std::string p = f.write("# comment\nk,x1,x2,u,extra\r\n0,0x1.8p+1,0.1,-1e-3,7\n\n1, 2 ,3,4,5\n");
  const Trace t = read_trace_csv(p, {"k", "x1", "x2", "u"});
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.line_of_row[0], 3u);
  EXPECT_EQ(t.line_of_row[1], 5u);
  EXPECT_EQ(trace_value<double>(t, 0, t.column("x1")), 3.0);
  // Decimals are rounded once to the declared scalar: 0.1 as a float is not 0.1 as a double.
  EXPECT_TRUE(test::bit_equal(trace_value<float>(t, 0, t.column("x2")), 0.1f));
  EXPECT_TRUE(test::bit_equal(trace_value<double>(t, 0, t.column("x2")), 0.1));
  EXPECT_EQ(trace_value<double>(t, 1, t.column("x1")), 2.0);
}

TEST(TraceCsv, MalformedTracesNameTheLine) {
  Fixture f;
  EXPECT_EQ(error_of(f.write("")).first, "empty_trace");
  EXPECT_EQ(error_of(f.write("k,x1,x2,u\n")).first, "empty_trace");
  const auto missing = error_of(f.write("k,x1,u\n0,1,2\n"));
  EXPECT_EQ(missing.first, "missing_column");
  EXPECT_NE(missing.second.find(":1"), std::string::npos);
  const auto ragged = error_of(f.write("k,x1,x2,u\n0,1,2,3\n1,2,3\n"));
  EXPECT_EQ(ragged.first, "ragged_row");
  EXPECT_NE(ragged.second.find(":3"), std::string::npos);
  EXPECT_EQ(error_of(f.write("k,x1,x2,u\n0,1,,3\n")).first, "empty_cell");
  EXPECT_EQ(error_of(f.write("k,x1,x1,u\n0,1,2,3\n")).first, "duplicate_column");
  EXPECT_EQ(error_of(f.dir + "/absent.csv").first, "io_error");
  const Trace t = read_trace_csv(f.write("k,x1,x2,u\n0,1,abc,3\n"), {"k", "x1", "x2", "u"});
  try {
    (void)trace_value<double>(t, 0, t.column("x2"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), "not_a_number");
    EXPECT_NE(e.field().find(":2:x2"), std::string::npos) << e.field();
  }
}

}  // namespace
}  // namespace imsmc::oracle
