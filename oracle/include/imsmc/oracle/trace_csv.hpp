// Traces of external controllers for `imsmc check` (issue 7): CSV with a header row, one row per
// sample. Cells are hex floats or decimals; each is taken as a value of the declared scalar
// (decimals rounded to nearest), then read exactly.
#ifndef IMSMC_ORACLE_TRACE_CSV_HPP
#define IMSMC_ORACLE_TRACE_CSV_HPP

#include <cstddef>
#include <string>
#include <vector>

namespace imsmc::oracle {

/// A parsed CSV trace: header names and raw cell text; `line_of_row[r]` is the 1-based line
/// number of data row r in the file (for messages).
struct Trace {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line_of_row;

  /// Index of a column; `required` columns are checked at load time, so this cannot fail for them.
  std::size_t column(const std::string& name) const;
  /// Field name used in errors and reports: "<path>:<line>:<column>".
  std::string field(std::size_t row, std::size_t col) const;
};

/// Reads and checks a trace: a header naming every `required` column (others are ignored and
/// reported), at least one data row, every row as long as the header, no empty cell.
/// Blank lines and lines starting with '#' are skipped. CRLF line ends are accepted.
/// @throws InputError with code "io_error", "empty_trace", "missing_column", "duplicate_column",
///         "ragged_row" or "empty_cell", naming the file and line.
Trace read_trace_csv(const std::string& path, const std::vector<std::string>& required);

/// The cell as a value of scalar F (float or double): hex floats exactly, decimals rounded once.
/// @throws InputError("not_a_number", "<path>:<line>:<column>", ...)
template <typename F>
F trace_value(const Trace& trace, std::size_t row, std::size_t col);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_TRACE_CSV_HPP
