// CSV traces for `imsmc check`: a streaming reader with strict shape checks, the line named.
#include "imsmc/oracle/io/trace_csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <cmath>

#include <sys/stat.h>
#include <unistd.h>

#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

/// Not a line end, CR, blank or comma: a byte read_line appends to the cell as it is (a '#'
/// starts a comment only before a line's content, where this fast path is not taken).
bool is_plain_cell_byte(char c) { return c != '\n' && c != '\r' && c != ' ' && c != '\t' && c != ','; }

// A byte as \xHH (upper-case hex), the form trace messages have always shown.
std::string escaped_byte(unsigned char c) {
  static const char* digits = "0123456789ABCDEF";
  return std::string("\\x") + digits[c >> 4] + digits[c & 15];
}

std::string quoted(std::string_view cell) {
  return "\"" + printable(cell.substr(0, 64)) + (cell.size() > 64 ? "...\"" : "\"");
}

/// Correctly rounded std::from_chars for the literals parse_scalar accepts; nullopt-like false
/// when the text needs the exact parser (other spellings, overflow, errors).
template <typename F>
bool fast_parse(std::string_view s, F& out) {
  std::size_t pos = 0;
  const bool negative = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) pos = 1;
  auto fmt = std::chars_format::general;
  if (s.size() - pos >= 2 && s[pos] == '0' && (s[pos + 1] == 'x' || s[pos + 1] == 'X')) {
    pos += 2;
    fmt = std::chars_format::hex;
  }
  if (pos >= s.size() || !(std::isdigit(static_cast<unsigned char>(s[pos])) || s[pos] == '.')) return false;
  F v{};
  const auto [end, ec] = std::from_chars(s.data() + pos, s.data() + s.size(), v, fmt);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return false;
  out = negative ? -v : v;
  return true;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
    } else if (const std::size_t n = c >= 0x80 ? utf8_sequence_length(text, i) : 0; n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += escaped_byte(c);
      ++i;
    }
  }
  return out;
}

TraceReader::TraceReader(const std::string& path) : buffer_(new char[kBufferBytes]) {
  if (path == "-") {
    name_ = "<stdin>";
    file_ = std::unique_ptr<std::FILE, TraceFileCloser>(stdin, TraceFileCloser{false});
  } else {
    name_ = printable(path);
    file_ = std::unique_ptr<std::FILE, TraceFileCloser>(std::fopen(path.c_str(), "rb"), TraceFileCloser{true});
    if (file_ == nullptr) throw InputError("io_error", name_, "cannot open trace for reading");
  }
  if (!read_line(/*header=*/true)) throw InputError("empty_trace", name_, "the trace is empty (no header row)");
  header_line_ = line_;
  for (std::size_t i = 0; i < scratch_.spans.size(); ++i) {
    std::string column(scratch_.cell(i));
    if (column.empty()) fail("empty_cell", i, "header has an empty column name at position " + std::to_string(i + 1));
    if (std::find(columns_.begin(), columns_.end(), column) != columns_.end()) {
      fail("duplicate_column", i, "column \"" + column + "\" appears twice in the header");
    }
    columns_.push_back(std::move(column));
  }
  require({"k"});
  k_col_ = column("k");
  struct stat st {};
  if (fstat(fileno(file_.get()), &st) == 0 && S_ISREG(st.st_mode)) {
    const long pos = std::ftell(file_.get());
    if (pos >= 0) {
      seekable_ = true;
      data_begin_ = static_cast<std::uint64_t>(pos) - (buffer_end_ - buffer_pos_);
      data_end_ = static_cast<std::uint64_t>(st.st_size);
    }
  }
}

TraceReader::TraceReader(const TraceReader& whole, std::uint64_t begin, std::uint64_t end, std::size_t lines_before)
    : name_(whole.name_),
      file_(whole.file_.get(), TraceFileCloser{false}),
      buffer_(new char[kBufferBytes]),
      columns_(whole.columns_),
      header_line_(whole.header_line_),
      line_(whole.header_line_ + lines_before),
      k_col_(whole.k_col_),
      seekable_(true),
      part_(true),
      data_begin_(begin),
      data_end_(end),
      read_pos_(begin) {}

std::uint64_t TraceReader::next_line_start(std::uint64_t offset) const {
  char block[4096];
  while (offset < data_end_) {
    const ssize_t got = pread(fileno(file_.get()), block, sizeof block, static_cast<off_t>(offset));
    if (got <= 0) throw InputError("io_error", name_, "read failed");
    if (const void* nl = std::memchr(block, '\n', static_cast<std::size_t>(got)); nl != nullptr) {
      return offset + static_cast<std::uint64_t>(static_cast<const char*>(nl) - block) + 1;
    }
    offset += static_cast<std::uint64_t>(got);
  }
  return data_end_;
}

std::size_t TraceReader::count_line_ends(std::uint64_t begin, std::uint64_t end) const {
  std::size_t count = 0;
  std::vector<char> block(kBufferBytes);  // its own buffer: called from several threads at once
  while (begin < end) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(kBufferBytes, end - begin));
    const ssize_t got = pread(fileno(file_.get()), block.data(), want, static_cast<off_t>(begin));
    if (got <= 0) throw InputError("io_error", name_, "read failed");
    count += static_cast<std::size_t>(std::count(block.data(), block.data() + got, '\n'));
    begin += static_cast<std::uint64_t>(got);
  }
  return count;
}

bool TraceReader::has_column(const std::string& column) const {
  return std::find(columns_.begin(), columns_.end(), column) != columns_.end();
}

void TraceReader::require(const std::vector<std::string>& needed) const {
  for (const std::string& c : needed) {
    if (has_column(c)) continue;
    std::string expected;
    for (const std::string& r : needed) expected += (expected.empty() ? "" : ",") + r;
    throw InputError("missing_column", name_ + ":" + std::to_string(header_line_),
                     "header lacks column \"" + c + "\" (expected: " + expected + ")");
  }
}

std::size_t TraceReader::column(const std::string& column) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  if (it == columns_.end()) require({column});
  return static_cast<std::size_t>(it - columns_.begin());
}

std::vector<std::string> TraceReader::ignored_columns(const std::vector<std::string>& used) const {
  std::vector<std::string> ignored;
  for (const std::string& c : columns_) {
    if (std::find(used.begin(), used.end(), c) == used.end()) ignored.push_back(c);
  }
  return ignored;
}

std::string TraceReader::field(const TraceRow& row, std::size_t col) const {
  return name_ + ":" + std::to_string(row.line) + ":" + columns_[col];
}

void TraceReader::fail(const std::string& code, std::size_t col, const std::string& message) const {
  std::string where = name_ + ":" + std::to_string(line_);
  if (col < columns_.size()) where += ":" + columns_[col];
  throw InputError(code, where, message);
}

// Checks the bytes of one cell: printable ASCII or valid UTF-8, no control byte.
void TraceReader::check_bytes(std::size_t col, std::string_view cell) const {
  for (std::size_t j = 0; j < cell.size();) {
    const auto c = static_cast<unsigned char>(cell[j]);
    if (c >= 0x20 && c < 0x7F) {
      ++j;
    } else if (c < 0x80 || c == 0x7F) {
      fail("invalid_character", col, "control byte 0" + escaped_byte(c).substr(1) + " in cell " + quoted(cell));
    } else if (const std::size_t n = utf8_sequence_length(cell, j); n > 0) {
      j += n;
    } else {
      fail("invalid_utf8", col, "byte 0" + escaped_byte(c).substr(1) + " is not valid UTF-8 in cell " + quoted(cell));
    }
  }
}

bool TraceReader::fill_buffer() {
  if (eof_) return false;
  buffer_pos_ = 0;
  if (part_) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(kBufferBytes, data_end_ - read_pos_));
    const ssize_t got = want == 0 ? 0 : pread(fileno(file_.get()), buffer_.get(), want, static_cast<off_t>(read_pos_));
    if (got < 0) throw InputError("io_error", name_, "read failed");
    buffer_end_ = static_cast<std::size_t>(got);
    read_pos_ += buffer_end_;
    eof_ = got == 0;
    return got > 0;
  }
  buffer_end_ = std::fread(buffer_.get(), 1, kBufferBytes, file_.get());
  if (buffer_end_ > 0) return true;
  if (std::ferror(file_.get())) throw InputError("io_error", name_, "read failed");
  eof_ = true;
  return false;
}

// Reads one non-blank, non-comment line into scratch_ as cells (blanks around a cell dropped,
// blanks inside kept, a CR before the line end dropped). A long cell is rejected as soon as it passes the cap, without reading the
// rest of the line, and a row is cut off as soon as it has more cells than the header.
bool TraceReader::read_line(bool header) {
  const std::size_t max_cells = header ? kMaxTraceColumns : columns_.size();
  TraceRow& r = scratch_;
  for (;;) {
    r.text.clear();
    r.spans.clear();
    std::size_t cell_start = 0, raw_cell_bytes = 0;
    bool any = false, comment = false, content = false, pending_cr = false;
    std::string pending_blanks;  // blanks inside a cell, kept when a non-blank follows
    // Counts n more raw bytes of the current cell, refusing the cell past the cap.
    auto count_cell_bytes = [&](std::size_t n) {
      if ((raw_cell_bytes += n) > kMaxTraceCellBytes) {
        ++line_;
        fail("cell_too_long", header ? columns_.size() : r.spans.size(),
             "cell longer than " + std::to_string(kMaxTraceCellBytes) + " bytes");
      }
    };
    // Appends n content bytes to the cell, after the blanks inside it that they follow.
    auto append_cell_bytes = [&](const char* bytes, std::size_t n) {
      count_cell_bytes(n);
      r.text += pending_blanks;
      pending_blanks.clear();
      r.text.append(bytes, n);
    };
    for (;;) {
      if (buffer_pos_ == buffer_end_ && !fill_buffer()) break;
      if (content && !comment && !pending_cr) {
        // Inside a cell: a run of bytes none of the cases below treats specially is taken in
        // one append (the same checks, once per run instead of once per byte).
        std::size_t end = buffer_pos_;
        while (end < buffer_end_ && is_plain_cell_byte(buffer_[end])) ++end;
        if (end > buffer_pos_) {
          any = true;
          append_cell_bytes(buffer_.get() + buffer_pos_, end - buffer_pos_);
          buffer_pos_ = end;
          continue;
        }
      }
      const char c = buffer_[buffer_pos_++];
      any = true;
      if (c == '\n') break;
      if (comment) continue;
      if (c == '\r') {
        pending_cr = true;
        continue;
      }
      if (c == ' ' || c == '\t') {
        count_cell_bytes(1);
        if (r.text.size() > cell_start) pending_blanks += c;  // kept only if the cell goes on
        continue;
      }
      if (!content && c == '#') {
        comment = true;
        continue;
      }
      content = true;
      if (pending_cr) r.text += '\r', pending_cr = false;  // a CR inside a line is a control byte
      if (c == ',') {
        pending_blanks.clear();
        r.spans.emplace_back(static_cast<std::uint32_t>(cell_start),
                             static_cast<std::uint32_t>(r.text.size() - cell_start));
        cell_start = r.text.size();
        raw_cell_bytes = 0;
        if (r.spans.size() >= max_cells) {
          ++line_;
          fail("ragged_row", columns_.size(),
               header ? "header has more than " + std::to_string(max_cells) + " columns"
                      : "row has more cells than the header's " + std::to_string(max_cells));
        }
        continue;
      }
      append_cell_bytes(&c, 1);
    }
    if (!any) return false;
    ++line_;
    if (comment || !content) continue;
    r.spans.emplace_back(static_cast<std::uint32_t>(cell_start), static_cast<std::uint32_t>(r.text.size() - cell_start));
    r.line = line_;
    for (std::size_t i = 0; i < r.spans.size(); ++i) check_bytes(header ? columns_.size() : i, r.cell(i));
    return true;
  }
}

bool TraceReader::next(TraceRow& row) {
  if (!read_line(/*header=*/false)) {
    if (rows_ == 0 && !part_) throw InputError("empty_trace", name_, "the trace has a header but no data rows");
    return false;
  }
  TraceRow& r = scratch_;
  if (r.spans.size() != columns_.size()) {
    fail("ragged_row", columns_.size(),
         "row has " + std::to_string(r.spans.size()) + " cells, the header has " + std::to_string(columns_.size()));
  }
  for (std::size_t i = 0; i < r.spans.size(); ++i) {
    const std::string_view cell = r.cell(i);
    if (cell.empty()) fail("empty_cell", i, "empty cell");
  }
  const std::string_view k = r.cell(k_col_);
  if (k.size() > kMaxSampleIndexDigits ||
      !std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    fail("not_an_index", k_col_,
         "k must be a non-negative decimal integer of at most " + std::to_string(kMaxSampleIndexDigits) +
             " digits, got " + quoted(k));
  }
  std::from_chars(k.data(), k.data() + k.size(), r.k);
  r.line = line_;
  if (rows_ > 0) check_k_follows(last_k_, r);
  last_k_ = r.k;
  ++rows_;
  std::swap(row, r);
  return true;
}

void TraceReader::check_k_follows(std::uint64_t previous, const TraceRow& row) const {
  if (row.k > previous) return;
  throw InputError("index_not_increasing", field(row, k_col_),
                   "k = " + std::to_string(row.k) + " does not increase on the previous row's k = " +
                       std::to_string(previous));
}

template <typename F>
F cell_value(const TraceReader& reader, const TraceRow& row, std::size_t col) {
  const std::string_view text = row.cell(col);
  F v{};
  if (fast_parse(text, v)) return v;
  if (!std::all_of(text.begin(), text.end(), [](char c) { return c > 0x20 && c < 0x7F; })) {
    throw InputError("not_a_number", reader.field(row, col),
                     "expected a finite decimal or hex-float literal, got " + quoted(text));
  }
  return reference::parse_scalar<F>(text, reader.field(row, col));
}

template float cell_value<float>(const TraceReader&, const TraceRow&, std::size_t);
template double cell_value<double>(const TraceReader&, const TraceRow&, std::size_t);

}  // namespace imsmc::oracle
