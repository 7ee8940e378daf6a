// Exact JSON input and decimal JSON output for the command-line contract.
//
// parse_json_exact keeps every JSON float as its original text (a JSON string in the DOM), so
// numbers are later read exactly at the working precision (reference/numeric_io.hpp) and never
// pass through double. Integers that fit 64 bits stay integers (exact). Duplicate keys are an
// error: silently keeping one of two values is a way of losing input.
#ifndef IMSMC_ORACLE_JSON_IO_HPP
#define IMSMC_ORACLE_JSON_IO_HPP

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle {

using Json = nlohmann::json;

/// The largest JSON text (a spec, a certificate, a summary, one eval line) read [bytes].
inline constexpr std::size_t kMaxJsonTextBytes = std::size_t{64} << 20;

/// Parses JSON text; floats become strings holding their lexeme.
/// @throws InputError("invalid_utf8", "", ...) when the text is not UTF-8 (byte, line, column);
///         InputError("invalid_json", path, message with line and column) on malformed text;
///         InputError("duplicate_key", path, ...) on a repeated key;
///         InputError("too_large", "", ...) above kMaxJsonTextBytes.
Json parse_json_exact(std::string_view text);

/// The message for a JSON syntax error: where (line, column), what, and the text read last
/// (escaped), without the library's internals.
std::string malformed_json_message(std::string_view text, std::size_t position, const std::string& last_token,
                                   const std::string& library_message);

/// Reads a whole input file (regular file, FIFO or /dev/stdin; not a directory).
/// @throws InputError("io_error", path, ...) when it cannot be read, ("too_large", ...) above max_bytes.
std::string read_input_file(const std::string& path, std::size_t max_bytes);

/// Reads a file and parses it with parse_json_exact; error fields name the file.
/// @throws InputError("io_error", path, ...) when the file cannot be read.
Json read_json_file(const std::string& path);

/// The member `key` of object `j`; `path` names `j` in messages ("" for the top level).
/// @throws InputError("missing_field", ...) or ("wrong_type", ...) when j is not an object.
const Json& require(const Json& j, const std::string& key, const std::string& path = {});
/// The member or nullptr when absent.
const Json* optional(const Json& j, const std::string& key, const std::string& path = {});
/// The member `key`, which must be a string. @throws InputError("missing_field"|"wrong_type", ...)
const std::string& require_string(const Json& j, const std::string& key, const std::string& path = {});
/// @throws InputError("wrong_type", path, ...) unless j is an object.
void require_object(const Json& j, const std::string& path);

/// Joins a JSON path: join_path("spec", "Q") == "spec.Q", join_path("", "Q") == "Q".
std::string join_path(const std::string& path, const std::string& key);

/// A scalar from a JSON number or a string holding a decimal/hex-float literal.
/// @throws InputError("wrong_type"|"not_a_number"|"out_of_range", field, ...)
template <typename T>
T read_scalar(const Json& j, const std::string& field);

/// The most rows, columns or vector entries a matrix or vector input may have.
inline constexpr std::size_t kMaxMatrixDimension = 16;

/// A matrix from an array of equal-length rows of scalars (at least 1 x 1, at most
/// kMaxMatrixDimension each way; "bad_dimension" otherwise).
template <typename T>
reference::Mat<T> read_matrix(const Json& j, const std::string& field);

/// A vector from a flat array of scalars (at least one element).
template <typename T>
reference::Vec<T> read_vector(const Json& j, const std::string& field);

/// A 0/1 flag given as 0, 1, false or true.
int read_flag(const Json& j, const std::string& field);

/// Decimal string at the scalar's working digits (reference outputs).
template <typename T>
Json write_scalar(const T& v) {
  return reference::to_decimal(v);
}
template <typename T>
Json write_matrix(const reference::Mat<T>& M) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(write_scalar(M(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}
/// A flat array (vectors and row vectors alike).
template <typename Derived>
Json write_vector(const Eigen::MatrixBase<Derived>& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(write_scalar(v(i)));
  return out;
}

/// Production output: {"hex": "0x1.8p+1", "decimal": "3.0000000e+00"}.
template <typename T>
Json write_production_scalar(const T& v) {
  return Json{{"hex", reference::to_hex(v)}, {"decimal", reference::to_decimal(v)}};
}

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_JSON_IO_HPP
