// Trace CSV loading for `imsmc check`: every malformed shape is an InputError naming the line.
#include <gtest/gtest.h>

#include <filesystem>

#include "imsmc/oracle/io/trace_csv.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"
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

// Reads every row (the errors of a trace surface while it is streamed).
std::vector<TraceRow> read_all(const std::string& path, const std::vector<std::string>& required) {
  TraceReader reader(path);
  reader.require(required);
  std::vector<TraceRow> rows;
  TraceRow row;
  while (reader.next(row)) rows.push_back(row);
  return rows;
}

std::pair<std::string, std::string> error_of(const std::string& path) {
  try {
    read_all(path, {"k", "x1", "x2", "u"});
  } catch (const InputError& e) {
    return {e.code(), e.field()};
  }
  return {"(none)", ""};
}

TEST(TraceCsv, ReadsHexAndDecimalCellsAsTheDeclaredScalar) {
  Fixture f;
  const std::string p = f.write("# comment\nk,x1,x2,u,extra\r\n0,0x1.8p+1,0.1,-1e-3,7\n\n1, 2 ,3,4,5\n");
  TraceReader reader(p);
  const auto rows = read_all(p, {"k", "x1", "x2", "u"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 3u);
  EXPECT_EQ(rows[1].line, 5u);
  EXPECT_EQ(rows[1].k, 1u);
  EXPECT_EQ(cell_value<double>(reader, rows[0], reader.column("x1")), 3.0);
  // Decimals are rounded once to the declared scalar: 0.1 as a float is not 0.1 as a double.
  EXPECT_TRUE(test::bit_equal(cell_value<float>(reader, rows[0], reader.column("x2")), 0.1f));
  EXPECT_TRUE(test::bit_equal(cell_value<double>(reader, rows[0], reader.column("x2")), 0.1));
  EXPECT_TRUE(test::bit_equal(cell_value<double>(reader, rows[0], reader.column("u")), -1e-3));
  EXPECT_EQ(cell_value<double>(reader, rows[1], reader.column("x1")), 2.0);
  EXPECT_EQ(reader.ignored_columns({"k", "x1", "x2", "u"}), std::vector<std::string>{"extra"});
}

// The fast parser (std::from_chars) and the exact one (parse_scalar) agree bit for bit on the
// spellings both accept, and the exact one still decides the others.
TEST(TraceCsv, FastAndExactParsersAgree) {
  Fixture f;
  const std::vector<std::string> cells = {"0.1",     "-0",      "+2.5",        "1e-310",   "0x1.fffffep+127",
                                          "3.4028235677973366e38", ".5", "5.", "-0x1p-1074", "123456789012345678901234567890",
                                          "0X1.8P+1", "1E+5",   "0x.8",       "7.000000000000000000000000001"};
  std::string csv = "k,v\n";
  for (std::size_t i = 0; i < cells.size(); ++i) csv += std::to_string(i) + "," + cells[i] + "\n";
  const std::string p = f.write(csv);
  TraceReader reader(p);
  const auto rows = read_all(p, {"k", "v"});
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_TRUE(test::bit_equal(cell_value<double>(reader, rows[i], 1), reference::parse_scalar<double>(cells[i], "v")))
        << cells[i];
    float exact = 0;
    try {
      exact = reference::parse_scalar<float>(cells[i], "v");
    } catch (const InputError&) {
      EXPECT_THROW((void)cell_value<float>(reader, rows[i], 1), InputError) << cells[i];
      continue;
    }
    EXPECT_TRUE(test::bit_equal(cell_value<float>(reader, rows[i], 1), exact)) << cells[i];
  }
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
  EXPECT_EQ(error_of(f.write("k,x1,x2,u\n0,1,2,3,4\n")).first, "ragged_row");
  EXPECT_EQ(error_of(f.write("k,x1,x2,u\n0,1,,3\n")).first, "empty_cell");
  EXPECT_EQ(error_of(f.write("k,x1,x1,u\n0,1,2,3\n")).first, "duplicate_column");
  EXPECT_EQ(error_of(f.write("k,x1,x2,u\n0,1\r,2,3\n")).first, "invalid_character");
  EXPECT_EQ(error_of(f.dir + "/absent.csv").first, "io_error");
  const std::string p = f.write("k,x1,x2,u\n0,1,abc,3\n");
  TraceReader reader(p);
  const auto rows = read_all(p, {"k", "x1", "x2", "u"});
  try {
    (void)cell_value<double>(reader, rows[0], reader.column("x2"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), "not_a_number");
    EXPECT_NE(e.field().find(":2:x2"), std::string::npos) << e.field();
  }
}

TEST(TraceCsv, SampleIndexIsAStrictlyIncreasingInteger) {
  Fixture f;
  struct Case {
    std::vector<std::string> ks;  // the k cells of consecutive rows
    const char* code;
    const char* where;
  } cases[] = {{{"abc"}, "not_an_index", ":2:k"},
               {{"nan"}, "not_an_index", ":2:k"},
               {{"1.5"}, "not_an_index", ":2:k"},
               {{"-1"}, "not_an_index", ":2:k"},
               {{"1e3"}, "not_an_index", ":2:k"},
               {{"0x10"}, "not_an_index", ":2:k"},
               {{"1234567890123456789"}, "not_an_index", ":2:k"},
               {{std::string("1\0" "2", 3)}, "invalid_character", ":2:k"},
               {{"0", "0"}, "index_not_increasing", ":3:k"},
               {{"1", "0"}, "index_not_increasing", ":3:k"},
               {{"0", "2", "1"}, "index_not_increasing", ":4:k"}};
  for (const Case& c : cases) {
    std::string csv = "k,x1,x2,u\n";
    for (const std::string& k : c.ks) csv += k + ",1,2,3\n";
    const auto e = error_of(f.write(csv));
    EXPECT_EQ(e.first, c.code) << csv;
    EXPECT_NE(e.second.find(c.where), std::string::npos) << e.second << " for " << csv;
  }
  // Gaps and leading zeros are fine; the largest index accepted has 18 digits.
  const auto rows = read_all(f.write("k,x1,x2,u\n0,1,2,3\n007,1,2,3\n999999999999999999,1,2,3\n"), {"k"});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].k, 7u);
  EXPECT_EQ(rows[2].k, 999999999999999999u);
}

TEST(TraceCsv, UndecodableBytesAreRejectedAndShownEscaped) {
  Fixture f;
  try {
    read_all(f.write("k,x1,x2,u\n0,1,\xFF,3\n"), {"k"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), "invalid_utf8");
    EXPECT_NE(e.field().find(":2:x2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("\\xFF"), std::string::npos) << e.what();
  }
  // Valid UTF-8 is accepted in a column the check does not read.
  EXPECT_EQ(read_all(f.write("k,x1,x2,u,note\n0,1,2,3,\xCF\x89\n"), {"k"}).size(), 1u);
  EXPECT_EQ(printable("a\xFF\x01\xCF\x89"), "a\\xFF\\x01\xCF\x89");
  // A huge cell is refused at the cap, not read to its end.
  EXPECT_EQ(error_of(f.write("k,x1,x2,u\n0,1," + std::string(5 << 20, '1') + ",3\n")).first, "cell_too_long");
}

}  // namespace
}  // namespace imsmc::oracle

namespace imsmc::oracle {
namespace {

std::size_t open_descriptors() {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator("/proc/self/fd"),
                                                std::filesystem::directory_iterator()));
}

// A reader whose constructor threw (empty file, bad header) used to keep its FILE open: the
// fuzz harness, which checks thousands of traces in one process, ran out of descriptors.
TEST(TraceCsv, AReaderThatRejectsItsHeaderClosesTheFile) {
  Fixture f;
  const std::string empty = f.write(""), no_k = f.write("x1,x2\n1,2\n"), twice = f.write("k,k\n1,1\n");
  const std::size_t before = open_descriptors();
  for (int i = 0; i < 2000; ++i) {
    for (const std::string& path : {empty, no_k, twice}) EXPECT_THROW(TraceReader{path}, InputError);
  }
  EXPECT_EQ(open_descriptors(), before) << "every rejected trace is closed";
  EXPECT_NO_THROW(read_all(f.write("k,x1,x2,u\n0,1,2,3\n"), {"k", "x1", "x2", "u"})) << "and files still open";
}

}  // namespace
}  // namespace imsmc::oracle
