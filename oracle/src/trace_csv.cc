// CSV traces for `imsmc check`: strict shape checks with the line named.
#include "imsmc/oracle/trace_csv.hpp"

#include <algorithm>
#include <fstream>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle {
namespace {

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != ' ' && c != '\t') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

}  // namespace

std::size_t Trace::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw InputError("missing_column", path, "no column \"" + name + "\"");
  return static_cast<std::size_t>(it - columns.begin());
}

std::string Trace::field(std::size_t row, std::size_t col) const {
  return path + ":" + std::to_string(line_of_row[row]) + ":" + columns[col];
}

Trace read_trace_csv(const std::string& path, const std::vector<std::string>& required) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("io_error", path, "cannot open trace for reading");
  Trace t;
  t.path = path;
  std::string line;
  std::size_t line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    std::vector<std::string> cells = split_row(line);
    if (!have_header) {
      t.columns = std::move(cells);
      for (std::size_t i = 0; i < t.columns.size(); ++i) {
        if (t.columns[i].empty()) {
          throw InputError("empty_cell", path + ":" + std::to_string(line_number),
                           "header has an empty column name at position " + std::to_string(i + 1));
        }
        if (std::find(t.columns.begin(), t.columns.begin() + static_cast<long>(i), t.columns[i]) !=
            t.columns.begin() + static_cast<long>(i)) {
          throw InputError("duplicate_column", path + ":" + std::to_string(line_number),
                           "column \"" + t.columns[i] + "\" appears twice in the header");
        }
      }
      for (const std::string& name : required) {
        if (std::find(t.columns.begin(), t.columns.end(), name) == t.columns.end()) {
          std::string expected;
          for (const std::string& r : required) expected += (expected.empty() ? "" : ",") + r;
          throw InputError("missing_column", path + ":" + std::to_string(line_number),
                           "header lacks column \"" + name + "\" (expected: " + expected + ")");
        }
      }
      have_header = true;
      continue;
    }
    if (cells.size() != t.columns.size()) {
      throw InputError("ragged_row", path + ":" + std::to_string(line_number),
                       "row has " + std::to_string(cells.size()) + " cells, the header has " +
                           std::to_string(t.columns.size()));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].empty()) {
        throw InputError("empty_cell", path + ":" + std::to_string(line_number) + ":" + t.columns[i],
                         "empty cell");
      }
    }
    t.rows.push_back(std::move(cells));
    t.line_of_row.push_back(line_number);
  }
  if (in.bad()) throw InputError("io_error", path, "read failed");
  if (!have_header) throw InputError("empty_trace", path, "the trace is empty (no header row)");
  if (t.rows.empty()) throw InputError("empty_trace", path, "the trace has a header but no data rows");
  return t;
}

template <typename F>
F trace_value(const Trace& trace, std::size_t row, std::size_t col) {
  return reference::parse_scalar<F>(trace.rows[row][col], trace.field(row, col));
}

template float trace_value<float>(const Trace&, std::size_t, std::size_t);
template double trace_value<double>(const Trace&, std::size_t, std::size_t);

}  // namespace imsmc::oracle
