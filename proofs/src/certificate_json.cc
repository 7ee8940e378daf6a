// Exact JSON form of the certificate inputs; see certificate_json.hpp. The whole-certificate
// re-check is in certificate_recheck.cc.
#include "imsmc/proofs/certificate_json.hpp"

#include <initializer_list>
#include <optional>
#include <utility>

#include "imsmc/reference/errors.hpp"

namespace imsmc::proofs {
namespace {

using Json = nlohmann::json;

const Json& field_of(const Json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) {
    throw InputError("missing_field", "inputs." + key, "the certificate's inputs have no " + key);
  }
  return j.at(key);
}

Rational rational_of(const Json& j, const std::string& key) {
  const Json& v = field_of(j, key);
  if (!v.is_string()) throw InputError("not_a_number", "inputs." + key, "expected an exact \"p/q\" string");
  return bounded_exact_text(v.get<std::string>(), "inputs." + key);
}

std::optional<Rational> optional_rational_of(const Json& j, const std::string& key) {
  if (!j.contains(key)) return std::nullopt;
  return rational_of(j, key);
}

Matrix matrix_of(const Json& j, const std::string& key) {
  const Json& v = field_of(j, key);
  const std::string field = "inputs." + key;
  if (!v.is_array() || v.empty()) throw InputError("not_a_matrix", field, "expected an array of rows");
  if (v.size() > kMaxCertificateDimension)
    throw InputError("too_large", field, "at most " + std::to_string(kMaxCertificateDimension) + " rows");
  const std::size_t cols = v[0].is_array() ? v[0].size() : 0;
  if (cols == 0 || cols > kMaxCertificateDimension)
    throw InputError("not_a_matrix", field,
                     "expected rows of 1 to " + std::to_string(kMaxCertificateDimension) + " entries");
  Matrix M(v.size(), cols);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string row_field = field + "[" + std::to_string(i) + "]";
    if (!v[i].is_array() || v[i].size() != cols)
      throw InputError("ragged_matrix", row_field, "every row needs " + std::to_string(cols) + " entries");
    for (std::size_t k = 0; k < cols; ++k) {
      const std::string entry = row_field + "[" + std::to_string(k) + "]";
      if (!v[i][k].is_string()) throw InputError("not_a_number", entry, "expected an exact \"p/q\" string");
      M(i, k) = bounded_exact_text(v[i][k].get<std::string>(), entry);
    }
  }
  return M;
}

// The keys of j read into the members of `in` in the order listed (the first bad one is the one
// reported): required rationals, optional rationals and required matrices.
template <typename In>
using Fields = std::initializer_list<std::pair<const char*, Rational In::*>>;
template <typename In>
using OptionalFields = std::initializer_list<std::pair<const char*, std::optional<Rational> In::*>>;
template <typename In>
using MatrixFields = std::initializer_list<std::pair<const char*, Matrix In::*>>;

template <typename In>
void read_rationals(const Json& j, In& in, Fields<In> fields) {
  for (const auto& [key, member] : fields) in.*member = rational_of(j, key);
}

template <typename In>
void read_optional_rationals(const Json& j, In& in, OptionalFields<In> fields) {
  for (const auto& [key, member] : fields) in.*member = optional_rational_of(j, key);
}

template <typename In>
void read_matrices(const Json& j, In& in, MatrixFields<In> fields) {
  for (const auto& [key, member] : fields) in.*member = matrix_of(j, key);
}

void expect_kind(const Json& j, const char* kind) {
  if (field_of(j, "kind") != kind) {
    throw InputError("wrong_kind", "inputs.kind", std::string("expected ") + kind);
  }
}

unsigned bits_of(const BigInt& v) {
  if (v == 0) return 0;
  const BigInt magnitude = v < 0 ? BigInt(-v) : v;
  return static_cast<unsigned>(boost::multiprecision::msb(magnitude)) + 1;
}

}  // namespace

Rational bounded_exact_text(std::string_view text, const std::string& field, std::size_t max_chars) {
  if (text.size() > max_chars) {
    throw InputError("too_long", field,
                     "an exact number of " + std::to_string(text.size()) + " characters (at most " +
                         std::to_string(max_chars) + ")");
  }
  // An exponent ("1e99999") can make a short literal huge: bound the value's size too.
  const Rational value = exact_text(text, field);
  if (bits_of(boost::multiprecision::numerator(value)) > kMaxLiteralBits ||
      bits_of(boost::multiprecision::denominator(value)) > kMaxLiteralBits) {
    throw InputError("too_long", field,
                     "numerator or denominator over " + std::to_string(kMaxLiteralBits) + " bits");
  }
  return value;
}

void require_short_strings(const Json& j, const std::string& path, std::size_t max_chars) {
  auto too_long = [&](const std::string& where, std::size_t size) {
    throw InputError("too_long", where.empty() ? "(top level)" : where,
                     "a string of " + std::to_string(size) + " characters (at most " +
                         std::to_string(max_chars) + ")");
  };
  if (j.is_string()) {
    const std::size_t size = j.get_ref<const std::string&>().size();
    if (size > max_chars) too_long(path, size);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      require_short_strings(j[i], path + "[" + std::to_string(i) + "]", max_chars);
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      const std::string where = path.empty() ? key : path + "." + key;
      if (key.size() > max_chars) too_long(path, key.size());
      require_short_strings(value, where, max_chars);
    }
  }
}

Rational margin_for_scalar(const std::string& scalar) {
  if (scalar == "float") return Rational(1, 100);
  if (scalar == "double") return Rational(1, 1000000);
  throw InputError("wrong_value", "scalar", "expected \"float\" or \"double\"");
}

Json inputs_to_json(const BlockControlCertificateInput& in) {
  Json j{{"kind", "block_control"},  {"k1", json_exact(in.k1)},         {"k2", json_exact(in.k2)},
         {"u0", json_exact(in.u0)},   {"g", json_exact(in.g)},           {"l1", json_exact(in.l1)},
         {"l2", json_exact(in.l2)},   {"T_over_J", json_exact(in.T_over_J)},
         {"alpha_T", json_exact(in.alpha_T)}};
  if (in.a) j["a"] = json_exact(*in.a);
  if (in.Rr) j["Rr"] = json_exact(*in.Rr);
  if (in.Lr) j["Lr"] = json_exact(*in.Lr);
  if (in.T) j["T"] = json_exact(*in.T);
  if (in.sigma_over_T) j["sigma_over_T"] = json_exact(*in.sigma_over_T);
  return j;
}

Json inputs_to_json(const ContinuousSectorCertificateInput& in) {
  Json j{{"kind", "pr_sector_continuous"},
         {"A", json_exact(in.A)},         {"B", json_exact(in.B)},         {"Q", json_exact(in.Q)},
         {"r", json_exact(in.r)},         {"alpha", json_exact(in.alpha)}, {"K", json_exact(in.K)},
         {"P", json_exact(in.P)},         {"S", json_exact(in.S)},         {"Delta", json_exact(in.Delta)},
         {"eps", json_exact(in.eps)}};
  if (in.SB) j["SB"] = json_exact(*in.SB);
  if (in.G) j["G"] = json_exact(*in.G);
  return j;
}

Json inputs_to_json(const DiscreteSectorCertificateInput& in) {
  Json j{{"kind", "pr_sector_discrete"},
         {"Phi", json_exact(in.Phi)},    {"Gamma", json_exact(in.Gamma)},
         {"Phi_gap_bound", json_exact(in.Phi_gap_bound)},
         {"P", json_exact(in.P)},        {"S", json_exact(in.S)},
         {"Delta", json_exact(in.Delta)}, {"eps", json_exact(in.eps)}};
  if (in.F) j["F"] = json_exact(*in.F);
  if (in.kd_over_abs_sg) j["kd_over_abs_sg"] = json_exact(*in.kd_over_abs_sg);
  if (in.plant) {
    j["A"] = json_exact(in.plant->A);
    j["B"] = json_exact(in.plant->B);
    j["Ts"] = json_exact(in.plant->Ts);
    j["Q"] = json_exact(in.plant->Q);
    j["r"] = json_exact(in.plant->r);
  } else {
    j["R"] = json_exact(in.R);  // without Q and r the re-check cannot form R and rejects it
  }
  return j;
}

BlockControlCertificateInput block_control_inputs_from_json(const Json& j) {
  expect_kind(j, "block_control");
  using In = BlockControlCertificateInput;
  In in;
  read_rationals(j, in,
                 {{"k1", &In::k1}, {"k2", &In::k2}, {"u0", &In::u0}, {"g", &In::g}, {"l1", &In::l1},
                  {"l2", &In::l2}, {"T_over_J", &In::T_over_J}, {"alpha_T", &In::alpha_T}});
  read_optional_rationals(
      j, in, {{"a", &In::a}, {"Rr", &In::Rr}, {"Lr", &In::Lr}, {"T", &In::T}, {"sigma_over_T", &In::sigma_over_T}});
  return in;
}

ContinuousSectorCertificateInput continuous_sector_inputs_from_json(const Json& j) {
  expect_kind(j, "pr_sector_continuous");
  using In = ContinuousSectorCertificateInput;
  In in;
  read_matrices(j, in, {{"A", &In::A}, {"B", &In::B}, {"Q", &In::Q}});
  read_rationals(j, in, {{"r", &In::r}, {"alpha", &In::alpha}, {"K", &In::K}});
  read_matrices(j, in, {{"P", &In::P}, {"S", &In::S}, {"Delta", &In::Delta}});
  in.R = (1 - in.r) * in.Q;
  in.eps = rational_of(j, "eps");
  in.SB = optional_rational_of(j, "SB");
  if (j.contains("G")) in.G = matrix_of(j, "G");
  return in;
}

DiscreteSectorCertificateInput discrete_sector_inputs_from_json(const Json& j) {
  expect_kind(j, "pr_sector_discrete");
  using In = DiscreteSectorCertificateInput;
  In in;
  read_matrices(j, in, {{"Phi", &In::Phi}, {"Gamma", &In::Gamma}});
  in.Phi_gap_bound = rational_of(j, "Phi_gap_bound");
  read_matrices(j, in, {{"P", &In::P}, {"S", &In::S}, {"Delta", &In::Delta}});
  in.eps = rational_of(j, "eps");
  if (j.contains("F")) in.F = matrix_of(j, "F");
  in.kd_over_abs_sg = optional_rational_of(j, "kd_over_abs_sg");
  in.plant = DiscreteSectorCertificateInput::Plant{matrix_of(j, "A"), matrix_of(j, "B"), rational_of(j, "Ts"),
                                                   matrix_of(j, "Q"), rational_of(j, "r")};
  in.R = (1 - in.plant->r) * in.plant->Q;
  return in;
}

}  // namespace imsmc::proofs
