// Deployment records out and back: the gains JSON and C++ header emitters, gains files read
// back, and the rounded production Gains of a record (deploy.cc forms the records).
#include "imsmc/oracle/deploy/deployment.hpp"

#include <algorithm>
#include <array>
#include <type_traits>
#include <utility>
#include <cctype>
#include <sstream>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/oracle/io/version_info.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

using reference::Rational;

template <typename F>
F rounded(const GainField& f, std::size_t k = 0) {
  return reference::from_rational<F>(f.exact.at(k), f.name);
}

// A Gains member set from a record field, each value rounded once to F (row-major for a matrix).
template <typename F>
void assign_rounded(F& member, const GainField& f) {
  member = rounded<F>(f);
}
template <typename F, std::size_t N>
void assign_rounded(production::Vector<F, N>& member, const GainField& f) {
  for (std::size_t i = 0; i < N; ++i) member[i] = rounded<F>(f, i);
}
template <typename F, std::size_t N>
void assign_rounded(production::Matrix<F, N>& member, const GainField& f) {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t k = 0; k < N; ++k) member[i][k] = rounded<F>(f, i * N + k);
}

// Every coefficient of G from the record's field of the same name (the Gains' own field list).
template <typename G>
G gains_from(const GainsRecord& r) {
  G g{};
  production::for_each_field(g, [&](const char* name, auto& member) { assign_rounded(member, r.field(name)); });
  return g;
}

std::string hex_of(const Rational& v, const std::string& scalar) {
  return scalar == "float" ? reference::to_hex(reference::from_rational<float>(v))
                           : reference::to_hex(reference::from_rational<double>(v));
}

std::string decimal_of(const Rational& v, const std::string& scalar) {
  return scalar == "float" ? reference::to_decimal(reference::from_rational<float>(v))
                           : reference::to_decimal(reference::from_rational<double>(v));
}

}  // namespace

const GainField& GainsRecord::field(const std::string& name) const {
  for (const GainField& f : fields) {
    if (f.name == name) return f;
  }
  throw InputError("missing_field", std::string(core_name(core)) + "." + name, "gains record lacks this coefficient");
}

Json gains_json(const std::vector<GainsRecord>& records, const std::string& scalar,
                const std::string& spec_sha256) {
  Json out{{"tool", "imsmc " + tool_version()}, {"spec_sha256", spec_sha256}, {"scalar", scalar},
           {"rounding", "each coefficient computed by the reference at working precision, rounded once to nearest"},
           {"gains", Json::array()}};
  for (const GainsRecord& r : records) {
    Json fields = Json::object(), decimal = Json::object();
    for (const GainField& f : r.fields) {
      if (f.shape.empty()) {
        fields[f.name] = hex_of(f.exact[0], scalar);
        decimal[f.name] = decimal_of(f.exact[0], scalar);
      } else {
        Json hex = Json::array(), dec = Json::array();
        for (const Rational& v : f.exact) {
          hex.push_back(hex_of(v, scalar));
          dec.push_back(decimal_of(v, scalar));
        }
        fields[f.name] = Json{{"shape", f.shape}, {"values", hex}};
        decimal[f.name] = dec;
      }
    }
    Json g{{"core", core_name(r.core)}, {"type", r.gains_type}, {"fields", fields}, {"decimal", decimal}};
    if (r.n > 0) g["n"] = r.n;
    if (r.core == Core::kPrSectorDiscrete) g["hysteresis"] = r.hysteresis;
    if (r.core == Core::kBlockControl) g["mode"] = r.mode;
    out["gains"].push_back(std::move(g));
  }
  return out;
}

std::vector<GainsRecord> records_from_gains_json(const Json& j, const std::string& path) {
  std::vector<GainsRecord> records;
  const Json& list = require(j, "gains", path);
  if (!list.is_array()) throw InputError("wrong_type", join_path(path, "gains"), "expected an array");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string at = join_path(path, "gains") + "[" + std::to_string(k) + "]";
    const Json& g = list[k];
    GainsRecord r;
    const std::string& core = require_string(g, "core", at);
    const std::optional<Core> known = core_from_name(core);
    if (!known) throw InputError("wrong_value", join_path(at, "core"), "\"" + sanitize_text(core, 80) + "\" is not a core");
    r.core = *known;
    r.gains_type = require_string(g, "type", at);
    if (const Json* n = optional(g, "n", at)) {
      if (!n->is_number_unsigned() || n->get<std::uint64_t>() > 64) {
        throw InputError("wrong_type", join_path(at, "n"), "expected a state dimension between 0 and 64");
      }
      r.n = n->get<std::size_t>();
    }
    if (const Json* h = optional(g, "hysteresis", at)) {
      if (!h->is_boolean()) throw InputError("wrong_type", join_path(at, "hysteresis"), "expected true or false");
      r.hysteresis = h->get<bool>();
    }
    if (optional(g, "mode", at) != nullptr) r.mode = require_string(g, "mode", at);
    const Json& fields = require(g, "fields", at);
    require_object(fields, join_path(at, "fields"));
    for (auto it = fields.begin(); it != fields.end(); ++it) {
      const std::string field = join_path(at, "fields." + it.key());
      GainField f{it.key(), {}, {}};
      auto exact = [&](const Json& v, const std::string& where) {
        if (!v.is_string()) throw InputError("wrong_type", where, "expected a hex-float string");
        const auto q = reference::parse_exact(v.get<std::string>());
        if (!q) throw InputError("not_a_number", where, "not a finite literal");
        return *q;
      };
      if (it->is_object()) {
        const Json& shape = require(*it, "shape", field);
        if (!shape.is_array() || shape.size() > 2 ||
            !std::all_of(shape.begin(), shape.end(), [](const Json& d) { return d.is_number_unsigned() && d.get<std::uint64_t>() <= 64; })) {
          throw InputError("wrong_type", field + ".shape", "expected [n] or [n, m] with dimensions up to 64");
        }
        f.shape = shape.get<std::vector<std::size_t>>();
        const Json& values = require(*it, "values", field);
        if (!values.is_array()) throw InputError("wrong_type", field + ".values", "expected an array of hex-float strings");
        for (std::size_t i = 0; i < values.size(); ++i) f.exact.push_back(exact(values[i], field + "[" + std::to_string(i) + "]"));
      } else {
        f.exact.push_back(exact(*it, field));
      }
      r.fields.push_back(std::move(f));
    }
    records.push_back(std::move(r));
  }
  return records;
}

namespace {

// C++20 keywords and alternative tokens: none can name a namespace.
bool is_cpp_keyword(const std::string& word) {
  static const char* const kKeywords[] = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
      "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return std::any_of(std::begin(kKeywords), std::end(kKeywords), [&](const char* k) { return word == k; });
}

}  // namespace

std::vector<std::string> header_namespace_parts(const std::string& ns) {
  // Identifiers separated by "::", none reserved (leading "__" or "_" + capital), no keyword.
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = ns.find("::", start);
    const std::string part = ns.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const bool identifier = !part.empty() && (std::isalpha(static_cast<unsigned char>(part[0])) || part[0] == '_') &&
                            std::all_of(part.begin(), part.end(), [](char c) {
                              return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                            });
    const bool reserved = part.rfind("__", 0) == 0 || part.find("__") != std::string::npos ||
                          (part.size() > 1 && part[0] == '_' && std::isupper(static_cast<unsigned char>(part[1])));
    if (!identifier || reserved) {
      throw InputError("invalid_value", "--header-namespace",
                       "\"" + sanitize_text(ns, 200) + "\" is not a C++ namespace name (identifiers separated by ::)");
    }
    if (is_cpp_keyword(part)) {
      throw InputError("invalid_value", "--header-namespace",
                       "\"" + part + "\" is a C++ keyword and cannot name a namespace");
    }
    parts.push_back(part);
    if (end == std::string::npos) break;
    start = end + 2;
  }
  return parts;
}

std::string gains_header(const std::vector<GainsRecord>& records, const std::string& scalar,
                         const std::string& spec_sha256, const std::string& ns) {
  std::string guard_ns;
  for (const std::string& part : header_namespace_parts(ns)) {
    if (!guard_ns.empty()) guard_ns += "_";
    for (char c : part) guard_ns += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  const std::string guard =
      "IMSMC_GENERATED_GAINS_" + guard_ns + "_" + (scalar == "float" ? "FLOAT" : "DOUBLE") + "_" + spec_sha256.substr(0, 16);
  std::ostringstream h;
  h << "// Generated by imsmc " << tool_version() << " (imsmc design --emit-header). Do not edit.\n"
    << "// spec sha256: " << spec_sha256 << "\n"
    << "// scalar: " << scalar
    << "; each coefficient computed by the reference at working precision and rounded once to\n"
    << "// nearest; hex-float literals are exact.\n"
    << "#ifndef " << guard << "\n"
    << "#define " << guard << "\n\n"
    << "#include <imsmc/production.hpp>\n\n"
    << "namespace " << ns << " {\n\n"
    << "inline constexpr const char* kSpecSha256 = \"" << spec_sha256 << "\";\n\n";
  const std::string suffix = scalar == "float" ? "f" : "";
  for (const GainsRecord& r : records) {
    std::string type = "::imsmc::production::" + r.gains_type + "<" + scalar;
    if (r.n > 0) type += ", " + std::to_string(r.n);
    type += ">";
    h << "/// Gains of the " << core_name(r.core) << " core.\n"
      << "constexpr " << type << " make_" << core_name(r.core) << "_gains() noexcept {\n"
      << "  " << type << " g{};\n";
    for (const GainField& f : r.fields) {
      if (f.shape.empty()) {
        h << "  g." << f.name << " = " << hex_of(f.exact[0], scalar) << suffix << ";\n";
      } else if (f.shape.size() == 1) {
        for (std::size_t i = 0; i < f.exact.size(); ++i)
          h << "  g." << f.name << "[" << i << "] = " << hex_of(f.exact[i], scalar) << suffix << ";\n";
      } else {
        for (std::size_t i = 0; i < f.shape[0]; ++i)
          for (std::size_t k = 0; k < f.shape[1]; ++k)
            h << "  g." << f.name << "[" << i << "][" << k << "] = " << hex_of(f.exact[i * f.shape[1] + k], scalar)
              << suffix << ";\n";
      }
    }
    if (r.core == Core::kPrSectorDiscrete) h << "  g.hysteresis = " << (r.hysteresis ? "true" : "false") << ";\n";
    if (r.core == Core::kBlockControl) h << "  g.mode = ::imsmc::production::BlockControlMode::" << r.mode << ";\n";
    h << "  return g;\n}\n\n";
  }
  h << "}  // namespace " << ns << "\n\n#endif  // " << guard << "\n";
  return h.str();
}

template <typename F, std::size_t N>
production::PrSectorDiscreteGains<F, N> discrete_sector_gains(const GainsRecord& r) {
  if (r.core != Core::kPrSectorDiscrete || r.n != N) {
    throw InputError("wrong_type", core_name(r.core), "not a pr_sector_discrete record of dimension " + std::to_string(N));
  }
  auto g = gains_from<production::PrSectorDiscreteGains<F, N>>(r);
  g.hysteresis = r.hysteresis;
  return g;
}

template <typename F, std::size_t N>
production::PrSectorContinuousGains<F, N> continuous_sector_gains(const GainsRecord& r) {
  if (r.core != Core::kPrSectorContinuous || r.n != N) {
    throw InputError("wrong_type", core_name(r.core), "not a pr_sector_continuous record of dimension " + std::to_string(N));
  }
  return gains_from<production::PrSectorContinuousGains<F, N>>(r);
}

template <typename F>
production::BlockControlGains<F> block_control_gains(const GainsRecord& r) {
  auto g = gains_from<production::BlockControlGains<F>>(r);
  g.mode = r.mode == "kObserver" ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState;
  return g;
}

template <typename F>
production::FluxLoadObserverGains<F> flux_load_observer_gains(const GainsRecord& r) {
  return gains_from<production::FluxLoadObserverGains<F>>(r);
}

template <typename F>
production::MotorDiscreteGains<F> motor_discrete_gains(const GainsRecord& r) {
  return gains_from<production::MotorDiscreteGains<F>>(r);
}

#define IMSMC_DEPLOYMENT_INSTANTIATE(F)                                                        \
  template production::PrSectorDiscreteGains<F, 2> discrete_sector_gains<F, 2>(const GainsRecord&); \
  template production::PrSectorContinuousGains<F, 2> continuous_sector_gains<F, 2>(const GainsRecord&); \
  template production::BlockControlGains<F> block_control_gains<F>(const GainsRecord&);        \
  template production::FluxLoadObserverGains<F> flux_load_observer_gains<F>(const GainsRecord&); \
  template production::MotorDiscreteGains<F> motor_discrete_gains<F>(const GainsRecord&);
IMSMC_DEPLOYMENT_INSTANTIATE(float)
IMSMC_DEPLOYMENT_INSTANTIATE(double)

}  // namespace imsmc::oracle
