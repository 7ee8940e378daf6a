// Exact JSON reading: a SAX handler that keeps float lexemes as text.
#include "imsmc/oracle/json_io.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

class ExactDomBuilder {
 public:
  explicit ExactDomBuilder(Json& root) : root_(root) {}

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
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    std::string what = ex.what();
    const auto colon = what.rfind(": ");
    throw InputError("invalid_json", "",
                     "malformed JSON at byte " + std::to_string(position) + ": " +
                         (colon == std::string::npos ? what : what.substr(colon + 2)));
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
  Json& root_;
  std::vector<Json*> stack_;
  std::string pending_key_;
};

std::string shape_message(const Json& j) {
  return std::string("got ") + j.type_name();
}

}  // namespace

Json parse_json_exact(std::string_view text) {
  Json root;
  ExactDomBuilder builder(root);
  Json::sax_parse(text, &builder);
  return root;
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("io_error", path, "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError("io_error", path, "read failed");
  return parse_json_exact(buffer.str());
}

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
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
  std::size_t cols = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const Json& row = j[i];
    const std::string row_field = field + "[" + std::to_string(i) + "]";
    if (!row.is_array() || row.empty()) {
      throw InputError("wrong_type", row_field, "expected a non-empty array (a matrix row), " + shape_message(row));
    }
    if (i == 0) cols = row.size();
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
  throw InputError("out_of_range", field, "expected 0 or 1, got " + j.dump());
}

#define IMSMC_JSON_IO_INSTANTIATE(T)                                         \
  template T read_scalar<T>(const Json&, const std::string&);               \
  template reference::Mat<T> read_matrix<T>(const Json&, const std::string&); \
  template reference::Vec<T> read_vector<T>(const Json&, const std::string&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_JSON_IO_INSTANTIATE)
IMSMC_JSON_IO_INSTANTIATE(float)

}  // namespace imsmc::oracle
