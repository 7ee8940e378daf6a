// Exact JSON reading: a SAX handler that keeps float lexemes as text.
#include "imsmc/oracle/io/json_io.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

class ExactDomBuilder {
 public:
  ExactDomBuilder(Json& root, std::string_view text) : root_(root), text_(text) {}

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool v) { return put(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
  // The lexeme, not the double: read later at the working precision.
  bool number_float(Json::number_float_t, const Json::string_t& lexeme) { return put(Json(lexeme)); }
  bool string(Json::string_t& v) { return put(Json(v)); }
  bool binary(Json::binary_t&) { return put(Json(nullptr)); }
  bool start_object(std::size_t) {
    Json* obj = place(Json::object());
    stack_.push_back(obj);
    return true;
  }
  bool key(Json::string_t& k) {
    Json& obj = *stack_.back();
    if (obj.contains(k)) {
      throw InputError("duplicate_key", k,
                       "key appears twice in the same object");
    }
    pending_key_ = k;
    obj[k] = nullptr;  // keeps the insertion order for messages
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    Json* arr = place(Json::array());
    stack_.push_back(arr);
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& ex) {
    throw InputError("invalid_json", path_of_stack(), malformed_json_message(text_, position, last_token, ex.what()));
  }

 private:
  bool put(Json v) {
    place(std::move(v));
    return true;
  }
  Json* place(Json v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    Json& slot = top[pending_key_];
    slot = std::move(v);
    return &slot;
  }
  // The JSON path of the value being parsed ("motor.Rs", "Q[1]"), for error fields.
  std::string path_of_stack() const {
    std::string path;
    for (std::size_t depth = 0; depth < stack_.size(); ++depth) {
      const Json& node = *stack_[depth];
      if (node.is_array()) {
        path += "[" + std::to_string(node.size()) + "]";
      } else if (depth + 1 < stack_.size() || !pending_key_.empty()) {
        const std::string key = depth + 1 < stack_.size() ? key_of_child(node, stack_[depth + 1]) : pending_key_;
        path += (path.empty() ? "" : ".") + key;
      }
    }
    return sanitize_text(path);
  }
  static std::string key_of_child(const Json& object, const Json* child) {
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (&*it == child) return it.key();
    }
    return "?";
  }
  Json& root_;
  std::string_view text_;
  std::vector<Json*> stack_;
  std::string pending_key_;
};

std::string shape_message(const Json& j) {
  return std::string("got ") + j.type_name();
}

// Line and column (1-based) of a byte offset, for messages.
std::string line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

// What nlohmann's lexer says ("syntax error while parsing value - invalid literal; last read:
// '...'") in the user's terms: where, what was expected, and the text that was read.
std::string malformed_json_message(std::string_view text, std::size_t position, const std::string& last_token,
                                   const std::string& library_message) {
  std::string reason = "malformed JSON";
  const auto dash = library_message.find(" - ");
  const auto semicolon = library_message.find("; last read");
  if (dash != std::string::npos) {
    reason = library_message.substr(dash + 3, semicolon == std::string::npos ? std::string::npos : semicolon - dash - 3);
  } else if (library_message.find("unexpected end of input") != std::string::npos) {
    reason = "unexpected end of input (the text is truncated or empty)";
  }
  std::string message = "malformed JSON at " + line_and_column(text, position > 0 ? position - 1 : 0) + ": " + reason;
  if (!last_token.empty()) {
    std::string shown = last_token.size() > 40 ? last_token.substr(last_token.size() - 40) : last_token;
    message += " near \"" + sanitize_text(shown) + "\"";
  }
  // The lexer stops at the first letter of a bare NaN or Infinity: look at the text there.
  const std::size_t from = position > 4 ? position - 4 : 0;
  const std::string_view here = text.substr(std::min(from, text.size()), 12);
  for (const char* word : {"NaN", "nan", "Infinity", "inf", "Inf"}) {
    if (here.find(word) != std::string_view::npos) {
      message += " (JSON has no NaN or Infinity: every number must be finite)";
      break;
    }
  }
  return message;
}

Json parse_json_exact(std::string_view text) {
  if (text.size() > kMaxJsonTextBytes) {
    throw InputError("too_large", "", "JSON text of " + std::to_string(text.size()) + " bytes exceeds the limit of " +
                                          std::to_string(kMaxJsonTextBytes) + " bytes");
  }
  if (const auto bad = first_invalid_utf8(text)) {
    throw InputError("invalid_utf8", "",
                     "invalid UTF-8 byte 0x" + hex_byte(static_cast<unsigned char>(text[*bad])) + " at " +
                         line_and_column(text, *bad) + " (JSON text must be UTF-8)");
  }
  Json root;
  ExactDomBuilder builder(root, text);
  Json::sax_parse(text, &builder);
  return root;
}

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  if (path.empty()) throw InputError("usage", "(path)", "empty file name");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError("io_error", path, "is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("io_error", path, "cannot open file for reading (missing or not readable)");
  std::string content;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    content.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (content.size() > max_bytes) {
      throw InputError("too_large", path, "file exceeds the limit of " + std::to_string(max_bytes) + " bytes");
    }
  }
  if (in.bad()) throw InputError("io_error", path, "read failed");
  return content;
}

Json read_json_file(const std::string& path) {
  const std::string text = read_input_file(path, kMaxJsonTextBytes);
  try {
    return parse_json_exact(text);
  } catch (const InputError& e) {
    // The field stays the JSON path inside the file; the message names the file.
    throw InputError(e.code(), e.field(), sanitize_text(path, 300) + ": " + e.message());
  }
}

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

const std::string& require_string(const Json& j, const std::string& key, const std::string& path) {
  const Json& v = require(j, key, path);
  if (!v.is_string()) throw InputError("wrong_type", join_path(path, key), "expected a string, " + shape_message(v));
  return v.get_ref<const std::string&>();
}

void require_object(const Json& j, const std::string& path) {
  if (!j.is_object()) {
    throw InputError("wrong_type", path.empty() ? "(top level)" : path, "expected a JSON object, " + shape_message(j));
  }
}

const Json* optional(const Json& j, const std::string& key, const std::string& path) {
  if (!j.is_object()) {
    throw InputError("wrong_type", path.empty() ? "(top level)" : path,
                     "expected a JSON object, " + shape_message(j));
  }
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

const Json& require(const Json& j, const std::string& key, const std::string& path) {
  const Json* v = optional(j, key, path);
  if (v == nullptr) throw InputError("missing_field", join_path(path, key), "required field is missing");
  return *v;
}

template <typename T>
T read_scalar(const Json& j, const std::string& field) {
  if (j.is_string()) return reference::parse_scalar<T>(j.get_ref<const std::string&>(), field);
  // is_number_integer() is also true for unsigned values: test unsigned first.
  if (j.is_number_unsigned()) {
    return reference::from_rational<T>(reference::Rational(j.get<std::uint64_t>()), field);
  }
  if (j.is_number_integer()) {
    return reference::from_rational<T>(reference::Rational(j.get<std::int64_t>()), field);
  }
  throw InputError("wrong_type", field, "expected a number or a numeric string, " + shape_message(j));
}

template <typename T>
reference::Mat<T> read_matrix(const Json& j, const std::string& field) {
  if (!j.is_array() || j.empty()) {
    throw InputError("wrong_type", field, "expected a non-empty array of rows, " + shape_message(j));
  }
  const std::size_t rows = j.size();
  if (rows > kMaxMatrixDimension) {
    throw InputError("bad_dimension", field, std::to_string(rows) + " rows exceed the limit of " +
                                                 std::to_string(kMaxMatrixDimension));
  }
  std::size_t cols = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const Json& row = j[i];
    const std::string row_field = field + "[" + std::to_string(i) + "]";
    if (!row.is_array() || row.empty()) {
      throw InputError("wrong_type", row_field, "expected a non-empty array (a matrix row), " + shape_message(row));
    }
    if (i == 0) cols = row.size();
    if (cols > kMaxMatrixDimension) {
      throw InputError("bad_dimension", row_field, std::to_string(cols) + " columns exceed the limit of " +
                                                       std::to_string(kMaxMatrixDimension));
    }
    if (row.size() != cols) {
      throw InputError("bad_dimension", row_field,
                       "ragged matrix: row has " + std::to_string(row.size()) + " entries, row 0 has " +
                           std::to_string(cols));
    }
  }
  reference::Mat<T> M(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < cols; ++k) {
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = read_scalar<T>(
          j[i][k], field + "[" + std::to_string(i) + "][" + std::to_string(k) + "]");
    }
  }
  return M;
}

template <typename T>
reference::Vec<T> read_vector(const Json& j, const std::string& field) {
  if (!j.is_array() || j.empty()) {
    throw InputError("wrong_type", field, "expected a non-empty array of numbers, " + shape_message(j));
  }
  if (j.size() > kMaxMatrixDimension) {
    throw InputError("bad_dimension", field, std::to_string(j.size()) + " entries exceed the limit of " +
                                                 std::to_string(kMaxMatrixDimension));
  }
  reference::Vec<T> v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    v(static_cast<Eigen::Index>(i)) = read_scalar<T>(j[i], field + "[" + std::to_string(i) + "]");
  }
  return v;
}

int read_flag(const Json& j, const std::string& field) {
  if (j.is_boolean()) return j.get<bool>() ? 1 : 0;
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v <= 1) return static_cast<int>(v);
  } else if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (v == 0 || v == 1) return static_cast<int>(v);
  }
  throw InputError("out_of_range", field, std::string("expected 0 or 1, got a ") + j.type_name());
}

#define IMSMC_JSON_IO_INSTANTIATE(T)                                         \
  template T read_scalar<T>(const Json&, const std::string&);               \
  template reference::Mat<T> read_matrix<T>(const Json&, const std::string&); \
  template reference::Vec<T> read_vector<T>(const Json&, const std::string&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_JSON_IO_INSTANTIATE)
IMSMC_JSON_IO_INSTANTIATE(float)

}  // namespace imsmc::oracle
