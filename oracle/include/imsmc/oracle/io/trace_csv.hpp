// Traces of external controllers for `imsmc check`: CSV with a header row, one row per sample,
// read as a stream (one row at a time, constant memory). Cells are hex floats or decimals; each
// is taken as a value of the declared scalar (decimals rounded to nearest), then read exactly.
#ifndef IMSMC_ORACLE_TRACE_CSV_HPP
#define IMSMC_ORACLE_TRACE_CSV_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace imsmc::oracle {

/// Longest cell accepted (bytes, before blanks are dropped): a hex float or a 40-digit decimal
/// fits many times over; longer cells are rejected without reading the rest of the line.
inline constexpr std::size_t kMaxTraceCellBytes = 256;
/// Most header columns accepted.
inline constexpr std::size_t kMaxTraceColumns = 4096;
/// Most digits of the sample index `k` (k < 10^18).
inline constexpr std::size_t kMaxSampleIndexDigits = 18;

/// One data row: its sample index k, its 1-based line number and its cells (blanks around each
/// cell dropped).
struct TraceRow {
  std::uint64_t k = 0;
  std::size_t line = 0;
  std::string text;                                   ///< the cells, concatenated
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spans;  ///< (offset, length) of each cell in `text`
  std::string_view cell(std::size_t col) const { return std::string_view(text).substr(spans[col].first, spans[col].second); }
};

/// Closes a trace opened by name; standard input is left open.
struct TraceFileCloser {
  bool owned = false;
  void operator()(std::FILE* f) const {
    if (owned) std::fclose(f);
  }
};

/// A CSV trace opened for streaming. The constructor reads and checks the header; `next` yields
/// the data rows in file order, each checked:
///  - as many cells as the header, none empty, none longer than kMaxTraceCellBytes;
///  - every byte printable ASCII or part of valid UTF-8 (no control bytes, no NUL);
///  - `k` a non-negative decimal integer (digits only, at most kMaxSampleIndexDigits) strictly
///    larger than the previous row's (gaps allowed).
/// Blank lines and lines starting with '#' are skipped; blanks (space, tab) around a cell are
/// dropped, blanks inside it kept (a header cell "t [s]" names column "t [s]"); CRLF line ends
/// are accepted.
/// Errors are InputError naming "<file>:<line>" or "<file>:<line>:<column>", with codes
/// "io_error", "empty_trace", "missing_column", "duplicate_column", "ragged_row", "empty_cell",
/// "cell_too_long", "invalid_character", "invalid_utf8", "not_an_index", "index_not_increasing".
class TraceReader {
 public:
  /// `path` "-" reads standard input (named "<stdin>" in messages).
  explicit TraceReader(const std::string& path);
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  /// The file's name in messages and reports (printable: undecodable bytes escaped).
  const std::string& name() const { return name_; }
  const std::vector<std::string>& columns() const { return columns_; }
  bool has_column(const std::string& column) const;
  /// @throws InputError("missing_column", "<file>:<header line>", ...) naming every expected column.
  void require(const std::vector<std::string>& needed) const;
  /// Index of a column; @throws InputError("missing_column") if absent.
  std::size_t column(const std::string& column) const;
  /// Header columns not in `used`, in header order.
  std::vector<std::string> ignored_columns(const std::vector<std::string>& used) const;
  /// Field name of a cell in errors and reports: "<file>:<line>:<column>".
  std::string field(const TraceRow& row, std::size_t col) const;

  /// Reads the next data row into `row` (reusing its storage); false at the end of the trace.
  /// @throws InputError("empty_trace") at the end when the trace had no data row (not for a
  /// part reader: the whole trace's row count is its caller's to check).
  bool next(TraceRow& row);

  /// Parallel reading of a trace stored as a regular file (not a pipe). After the constructor
  /// has read the header, the data are the bytes [data_begin(), data_end()); a part reader
  /// reads the whole lines inside [begin, end) of them, numbering the lines from
  /// `lines_before` + 1 after the header's, with the same checks and messages as `next`, except
  /// that its first row's k is not compared (the caller compares it with the part before).
  /// It reads with pread on the same descriptor and must not outlive `whole`.
  TraceReader(const TraceReader& whole, std::uint64_t begin, std::uint64_t end, std::size_t lines_before);
  bool seekable() const { return seekable_; }
  std::uint64_t data_begin() const { return data_begin_; }
  std::uint64_t data_end() const { return data_end_; }
  /// The offset just after the first line end at or after `offset` (data_end() if none).
  std::uint64_t next_line_start(std::uint64_t offset) const;
  /// Line ends in [begin, end) (thread-safe).
  std::size_t count_line_ends(std::uint64_t begin, std::uint64_t end) const;
  /// Data rows read so far and the last one's k.
  std::uint64_t rows() const { return rows_; }
  std::uint64_t last_k() const { return last_k_; }
  /// @throws InputError("index_not_increasing") naming the row unless row.k > previous.
  void check_k_follows(std::uint64_t previous, const TraceRow& row) const;

 private:
  bool read_line(bool header);
  bool fill_buffer();
  void check_bytes(std::size_t col, std::string_view cell) const;
  [[noreturn]] void fail(const std::string& code, std::size_t col, const std::string& message) const;

  std::string name_;
  std::unique_ptr<std::FILE, TraceFileCloser> file_;  // a member: a throwing constructor closes it
  std::unique_ptr<char[]> buffer_;
  std::size_t buffer_pos_ = 0, buffer_end_ = 0;
  bool eof_ = false;
  std::vector<std::string> columns_;
  std::size_t header_line_ = 0, line_ = 0, k_col_ = 0;
  std::uint64_t rows_ = 0, last_k_ = 0;
  bool seekable_ = false, part_ = false;
  std::uint64_t data_begin_ = 0, data_end_ = 0, read_pos_ = 0;  // byte offsets in the file
  TraceRow scratch_;  // the line being read (header or data)
};

/// The cell as a value of scalar F (float or double): hex floats exactly, decimals rounded once.
/// @throws InputError("not_a_number", "<file>:<line>:<column>", ...) with the text escaped.
template <typename F>
F cell_value(const TraceReader& reader, const TraceRow& row, std::size_t col);

/// `text` with every byte that is not printable ASCII or part of valid UTF-8 written as \xHH
/// (control bytes too), so that it can be shown in a message or a JSON/XML report.
std::string printable(std::string_view text);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_TRACE_CSV_HPP
