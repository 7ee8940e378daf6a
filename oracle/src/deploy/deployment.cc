// Deployment gains: reference coefficients (MpDyn) -> exact rationals -> one rounding to F.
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

using reference::MpDyn;
using reference::Rational;

GainField scalar_field(const std::string& name, const MpDyn& v) {
  return GainField{name, {}, {reference::to_rational(v, name)}};
}

template <typename Derived>
GainField vector_field(const std::string& name, const Eigen::MatrixBase<Derived>& v) {
  GainField f{name, {static_cast<std::size_t>(v.size())}, {}};
  for (Eigen::Index i = 0; i < v.size(); ++i) f.exact.push_back(reference::to_rational(MpDyn(v(i)), name));
  return f;
}

GainField matrix_field(const std::string& name, const reference::Mat<MpDyn>& M) {
  GainField f{name, {static_cast<std::size_t>(M.rows()), static_cast<std::size_t>(M.cols())}, {}};
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) f.exact.push_back(reference::to_rational(M(i, j), name));
  return f;
}

template <typename F>
F rounded(const GainField& f, std::size_t k = 0) {
  return reference::from_rational<F>(f.exact.at(k), f.name);
}

std::vector<GainsRecord> block_control_records(const reference::BlockControlSpec<MpDyn>& s) {
  const auto c = reference::paper2_constants(s.motor, s.T_s);
  const MpDyn T = s.T_s, one_minus_a = MpDyn(1) - c.a;
  const MpDyn c_theta = c.mu / c.alpha * (T - one_minus_a / c.alpha);
  const MpDyn c_load_theta = T * T / (MpDyn(2) * s.motor.J);
  const MpDyn m_i = one_minus_a * s.motor.M;
  const MpDyn phi_ii = MpDyn(1) - T * c.gamma, phi_ipsi = T * c.alpha * c.beta,
              phi_wpsi = T * s.motor.np * c.beta;
  GainsRecord block{"block_control", "BlockControlGains", 0, {}, false,
                    s.mode == reference::BlockControlMode::kObserver ? "kObserver" : "kFullState"};
  block.fields = {scalar_field("T_s", T),
                  scalar_field("a", c.a),
                  scalar_field("a2", c.a * c.a),
                  scalar_field("c1", c.c1),
                  scalar_field("inv_c1", MpDyn(1) / c.c1),
                  scalar_field("inv_c2", MpDyn(1) / c.c2),
                  scalar_field("T_over_J", T / s.motor.J),
                  scalar_field("c_theta", c_theta),
                  scalar_field("c_load_theta", c_load_theta),
                  scalar_field("np", s.motor.np),
                  scalar_field("npT", s.motor.np * T),
                  scalar_field("m_i", m_i),
                  scalar_field("m2", m_i * m_i),
                  scalar_field("phi_ii", phi_ii),
                  scalar_field("phi_ipsi", phi_ipsi),
                  scalar_field("phi_wpsi", phi_wpsi),
                  scalar_field("sigma_over_T", c.sigma / T),
                  scalar_field("k1", s.k1),
                  scalar_field("k2", s.k2),
                  scalar_field("u0", s.u0),
                  scalar_field("u0_sq", s.u0 * s.u0),
                  scalar_field("g", s.g),
                  // A production constant (not a design quantity): exactly the double it is.
                  GainField{"psi2_min", {}, {reference::to_rational(production::kDefaultPsi2Min)}}};
  GainsRecord observer{"flux_load_observer", "FluxLoadObserverGains", 0, {}, false, ""};
  observer.fields = {scalar_field("c1", c.c1),  scalar_field("T_over_J", T / s.motor.J),
                     scalar_field("l1", s.l1),  scalar_field("l2", s.l2),
                     scalar_field("a", c.a),    scalar_field("m_i", m_i),
                     scalar_field("npT", s.motor.np * T)};
  GainsRecord motor{"motor_discrete", "MotorDiscreteGains", 0, {}, false, ""};
  motor.fields = {scalar_field("T_s", T),           scalar_field("c1", c.c1),
                  scalar_field("T_over_J", T / s.motor.J), scalar_field("c_theta", c_theta),
                  scalar_field("c_load_theta", c_load_theta), scalar_field("np", s.motor.np),
                  scalar_field("a", c.a),           scalar_field("m_i", m_i),
                  scalar_field("phi_ii", phi_ii),   scalar_field("phi_ipsi", phi_ipsi),
                  scalar_field("phi_wpsi", phi_wpsi), scalar_field("T_over_sigma", T / c.sigma)};
  return {block, observer, motor};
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
  throw InputError("missing_field", core + "." + name, "gains record lacks this coefficient");
}

std::vector<GainsRecord> deployment_records(const Json& spec, const std::string& path) {
  const auto any = read_spec<MpDyn>(spec, path);
  if (const auto* c = std::get_if<reference::ContinuousSectorSpec<MpDyn>>(&any)) {
    const auto d = reference::design_continuous_sector(*c);
    const reference::RowVec<MpDyn> G = (d.S * c->A + c->K * d.S) / d.SB;
    GainsRecord r{"pr_sector_continuous", "PrSectorContinuousGains", static_cast<std::size_t>(c->A.rows()),
                  {vector_field("S", d.S), vector_field("G", G), scalar_field("SB", d.SB),
                   matrix_field("Delta", d.Delta), scalar_field("alpha", c->alpha)},
                  false, ""};
    return {r};
  }
  if (const auto* s = std::get_if<reference::DiscreteSectorSpec<MpDyn>>(&any)) {
    const auto d = reference::design_discrete_sector(*s);
    const reference::RowVec<MpDyn> F = (d.S * d.Phi) / d.SGamma;
    GainsRecord r{"pr_sector_discrete", "PrSectorDiscreteGains", static_cast<std::size_t>(s->A.rows()),
                  {vector_field("S_d", d.S), vector_field("F", F), scalar_field("S_d_Gamma", d.SGamma),
                   scalar_field("kd_over_abs_sg", s->Kd / abs(d.SGamma)), matrix_field("Delta_d", d.Delta),
                   scalar_field("alpha", s->alpha ? *s->alpha : MpDyn(0))},
                  s->alpha.has_value(), ""};
    return {r};
  }
  return block_control_records(std::get<reference::BlockControlSpec<MpDyn>>(any));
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
    Json g{{"core", r.core}, {"type", r.gains_type}, {"fields", fields}, {"decimal", decimal}};
    if (r.n > 0) g["n"] = r.n;
    if (r.core == "pr_sector_discrete") g["hysteresis"] = r.hysteresis;
    if (r.core == "block_control") g["mode"] = r.mode;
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
    r.core = require_string(g, "core", at);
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
    h << "/// Gains of the " << r.core << " core.\n"
      << "constexpr " << type << " make_" << r.core << "_gains() noexcept {\n"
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
    if (r.core == "pr_sector_discrete") h << "  g.hysteresis = " << (r.hysteresis ? "true" : "false") << ";\n";
    if (r.core == "block_control") h << "  g.mode = ::imsmc::production::BlockControlMode::" << r.mode << ";\n";
    h << "  return g;\n}\n\n";
  }
  h << "}  // namespace " << ns << "\n\n#endif  // " << guard << "\n";
  return h.str();
}

template <typename F, std::size_t N>
production::PrSectorDiscreteGains<F, N> discrete_sector_gains(const GainsRecord& r) {
  if (r.core != "pr_sector_discrete" || r.n != N) {
    throw InputError("wrong_type", r.core, "not a pr_sector_discrete record of dimension " + std::to_string(N));
  }
  production::PrSectorDiscreteGains<F, N> g{};
  for (std::size_t i = 0; i < N; ++i) {
    g.S_d[i] = rounded<F>(r.field("S_d"), i);
    g.F[i] = rounded<F>(r.field("F"), i);
    for (std::size_t k = 0; k < N; ++k) g.Delta_d[i][k] = rounded<F>(r.field("Delta_d"), i * N + k);
  }
  g.S_d_Gamma = rounded<F>(r.field("S_d_Gamma"));
  g.kd_over_abs_sg = rounded<F>(r.field("kd_over_abs_sg"));
  g.alpha = rounded<F>(r.field("alpha"));
  g.hysteresis = r.hysteresis;
  return g;
}

template <typename F, std::size_t N>
production::PrSectorContinuousGains<F, N> continuous_sector_gains(const GainsRecord& r) {
  if (r.core != "pr_sector_continuous" || r.n != N) {
    throw InputError("wrong_type", r.core, "not a pr_sector_continuous record of dimension " + std::to_string(N));
  }
  production::PrSectorContinuousGains<F, N> g{};
  for (std::size_t i = 0; i < N; ++i) {
    g.S[i] = rounded<F>(r.field("S"), i);
    g.G[i] = rounded<F>(r.field("G"), i);
    for (std::size_t k = 0; k < N; ++k) g.Delta[i][k] = rounded<F>(r.field("Delta"), i * N + k);
  }
  g.SB = rounded<F>(r.field("SB"));
  g.alpha = rounded<F>(r.field("alpha"));
  return g;
}

// The scalar members of a Gains type, by the record field that feeds each: one table per type,
// applied by assign_scalars (every listed field must be in the record; @throws InputError
// naming a missing one).
template <typename G>
struct ScalarMember {
  const char* name;
  typename std::remove_reference_t<decltype(std::declval<G&>().T_over_J)> G::*member;
};

template <typename F, typename G, std::size_t K>
void assign_scalars(G& g, const GainsRecord& r, const std::array<ScalarMember<G>, K>& members) {
  for (const auto& m : members) g.*(m.member) = rounded<F>(r.field(m.name));
}

template <typename F>
production::BlockControlGains<F> block_control_gains(const GainsRecord& r) {
  using G = production::BlockControlGains<F>;
  static constexpr std::array<ScalarMember<G>, 23> kMembers{{
      {"T_s", &G::T_s},          {"a", &G::a},               {"a2", &G::a2},
      {"c1", &G::c1},            {"inv_c1", &G::inv_c1},     {"inv_c2", &G::inv_c2},
      {"T_over_J", &G::T_over_J}, {"c_theta", &G::c_theta},  {"c_load_theta", &G::c_load_theta},
      {"np", &G::np},            {"npT", &G::npT},           {"m_i", &G::m_i},
      {"m2", &G::m2},            {"phi_ii", &G::phi_ii},     {"phi_ipsi", &G::phi_ipsi},
      {"phi_wpsi", &G::phi_wpsi}, {"sigma_over_T", &G::sigma_over_T}, {"k1", &G::k1},
      {"k2", &G::k2},            {"u0", &G::u0},             {"u0_sq", &G::u0_sq},
      {"g", &G::g},              {"psi2_min", &G::psi2_min}}};
  G g{};
  assign_scalars<F>(g, r, kMembers);
  g.mode = r.mode == "kObserver" ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState;
  return g;
}

template <typename F>
production::FluxLoadObserverGains<F> flux_load_observer_gains(const GainsRecord& r) {
  using G = production::FluxLoadObserverGains<F>;
  static constexpr std::array<ScalarMember<G>, 7> kMembers{{{"c1", &G::c1},
                                                            {"T_over_J", &G::T_over_J},
                                                            {"l1", &G::l1},
                                                            {"l2", &G::l2},
                                                            {"a", &G::a},
                                                            {"m_i", &G::m_i},
                                                            {"npT", &G::npT}}};
  G g{};
  assign_scalars<F>(g, r, kMembers);
  return g;
}

template <typename F>
production::MotorDiscreteGains<F> motor_discrete_gains(const GainsRecord& r) {
  using G = production::MotorDiscreteGains<F>;
  static constexpr std::array<ScalarMember<G>, 12> kMembers{{
      {"T_s", &G::T_s},          {"c1", &G::c1},         {"T_over_J", &G::T_over_J},
      {"c_theta", &G::c_theta},  {"c_load_theta", &G::c_load_theta}, {"np", &G::np},
      {"a", &G::a},              {"m_i", &G::m_i},       {"phi_ii", &G::phi_ii},
      {"phi_ipsi", &G::phi_ipsi}, {"phi_wpsi", &G::phi_wpsi}, {"T_over_sigma", &G::T_over_sigma}}};
  G g{};
  assign_scalars<F>(g, r, kMembers);
  return g;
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
