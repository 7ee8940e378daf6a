// Boundary validation of a user's gains file for `imsmc prove --gains` (prove_parts.hpp): the
// file must describe the very cores and coefficients the spec's deployment has, so that every
// coefficient gets its consistency obligation and none is silently ignored.
#include <algorithm>
#include <map>

#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"
#include "prove/prove_parts.hpp"

namespace imsmc::oracle::detail {
namespace {

using reference::Rational;

void reject_unknown(const Json& j, const std::vector<std::string>& allowed, const std::string& path) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
      throw InputError("unknown_field", path + "." + sanitize_text(it.key(), 80), "not a member of an emitted gains file");
}

bool holds(const Rational& q, const std::string& scalar) {
  try {
    if (scalar == "float") return reference::to_rational(reference::from_rational<float>(q)) == q;
    return reference::to_rational(reference::from_rational<double>(q)) == q;
  } catch (const InputError&) {
    return false;  // beyond the scalar's range
  }
}

// One value: a string (or a JSON number, kept as its text by parse_json_exact) holding a finite
// literal the scalar holds exactly.
Rational given_value(const Json& v, const std::string& field, const std::string& scalar) {
  if (v.is_number_integer()) {
    const Rational q = v.is_number_unsigned() ? Rational(v.get<std::uint64_t>()) : Rational(v.get<std::int64_t>());
    if (!holds(q, scalar)) throw InputError("not_representable", field, "the integer is not a " + scalar + " value");
    return q;
  }
  if (!v.is_string()) throw InputError("wrong_type", field, "expected a hex-float string such as \"0x1.ccccccccccccdp-1\"");
  const std::string& text = v.get_ref<const std::string&>();
  if (text.size() > kMaxSpecLiteralChars) throw InputError("too_long", field, "a literal of over 400 characters");
  const auto q = reference::parse_exact(text);
  if (!q) throw InputError("not_a_number", field, "\"" + sanitize_text(text, 80) + "\" is not a finite number");
  if (!holds(*q, scalar))
    throw InputError("not_representable", field, "\"" + sanitize_text(text, 80) + "\" is not a " + scalar +
                                                     " value (give the exact value the firmware holds)");
  return *q;
}

// The entries of one field: a string, or {"shape": [...], "values": [...]} of the expected shape.
std::vector<Rational> given_entries(const Json& v, const GainField& expected, const std::string& field,
                                    const std::string& scalar) {
  if (expected.shape.empty()) return {given_value(v, field, scalar)};
  if (!v.is_object()) throw InputError("wrong_type", field, "expected {\"shape\": [...], \"values\": [...]}");
  reject_unknown(v, {"shape", "values"}, field);
  const Json& shape = require(v, "shape", field);
  if (shape != Json(expected.shape)) throw InputError("wrong_value", field + ".shape", "expected " + Json(expected.shape).dump());
  const Json& values = require(v, "values", field);
  if (!values.is_array() || values.size() != expected.exact.size())
    throw InputError("wrong_type", field + ".values", "expected " + std::to_string(expected.exact.size()) + " values");
  std::vector<Rational> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out.push_back(given_value(values[i], field + "[" + std::to_string(i) + "]", scalar));
  return out;
}

// A "decimal" rendering, when present, must name the same value once rounded to the scalar.
void check_decimal(const Json& decimal, const GainsRecord& given, const std::string& at, const std::string& scalar) {
  if (!decimal.is_object()) throw InputError("wrong_type", at + ".decimal", "expected an object");
  for (auto it = decimal.begin(); it != decimal.end(); ++it) {
    const std::string field = at + ".decimal." + sanitize_text(it.key(), 80);
    const auto f = std::find_if(given.fields.begin(), given.fields.end(), [&](const GainField& g) { return g.name == it.key(); });
    if (f == given.fields.end()) throw InputError("unknown_field", field, std::string("not a coefficient of ") + core_name(given.core));
    const Json items = it->is_array() ? *it : Json::array({*it});
    if (items.size() != f->exact.size()) throw InputError("wrong_type", field, "expected " + std::to_string(f->exact.size()) + " values");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string entry = f->shape.empty() ? field : field + "[" + std::to_string(i) + "]";
      if (!items[i].is_string()) throw InputError("wrong_type", entry, "expected a decimal string");
      const auto q = reference::parse_exact(items[i].get<std::string>());
      if (!q) throw InputError("not_a_number", entry, "not a finite number");
      const bool same = scalar == "float" ? reference::from_rational<float>(*q) == reference::from_rational<float>(f->exact[i])
                                          : reference::from_rational<double>(*q) == reference::from_rational<double>(f->exact[i]);
      if (!same)
        throw InputError("inconsistent", entry, "the decimal rendering is not the value of fields." + it.key() +
                                                    " (edit both, or drop \"decimal\")");
    }
  }
}

GainsRecord given_record(const Json& g, const GainsRecord& expected, const std::string& at, const std::string& scalar) {
  reject_unknown(g, {"core", "type", "n", "hysteresis", "mode", "fields", "decimal"}, at);
  GainsRecord r = expected;
  if (require_string(g, "type", at) != expected.gains_type)
    throw InputError("wrong_value", at + ".type", "expected " + expected.gains_type);
  if (expected.n > 0 && require(g, "n", at) != Json(expected.n))
    throw InputError("wrong_value", at + ".n", "the spec's design has n = " + std::to_string(expected.n));
  if (expected.core == Core::kPrSectorDiscrete && require(g, "hysteresis", at) != Json(expected.hysteresis))
    throw InputError("wrong_value", at + ".hysteresis", std::string("the spec's law has ") +
                                                          (expected.hysteresis ? "an alpha (hysteresis on)" : "no alpha (hysteresis off)"));
  if (expected.core == Core::kBlockControl && require(g, "mode", at) != Json(expected.mode))
    throw InputError("wrong_value", at + ".mode", "the spec's mode is " + expected.mode);
  const Json& fields = require(g, "fields", at);
  require_object(fields, at + ".fields");
  std::vector<std::string> names;
  for (GainField& f : r.fields) {
    names.push_back(f.name);
    const std::string field = at + "." + f.name;
    if (!fields.contains(f.name)) throw InputError("missing_field", field, "the gains file lacks this coefficient");
    f.exact = given_entries(fields[f.name], f, field, scalar);
  }
  reject_unknown(fields, names, at);
  if (const Json* decimal = optional(g, "decimal", at)) check_decimal(*decimal, r, at, scalar);
  return r;
}

}  // namespace

std::vector<GainsRecord> read_given_gains(const Json& gains, const std::vector<GainsRecord>& expected,
                                          const std::string& scalar) {
  require_object(gains, "gains");
  reject_unknown(gains, {"tool", "spec_sha256", "scalar", "rounding", "gains"}, "gains");
  for (const char* key : {"tool", "spec_sha256", "rounding"})
    if (const Json* v = optional(gains, key, "gains"); v != nullptr && !v->is_string())
      throw InputError("wrong_type", std::string("gains.") + key, "expected a string");
  if (const Json* s = optional(gains, "scalar", "gains")) {
    if (!s->is_string()) throw InputError("wrong_type", "gains.scalar", "expected \"float\" or \"double\"");
    if (*s != scalar)
      throw InputError("wrong_value", "gains.scalar", "the file holds " + sanitize_text(s->get<std::string>(), 20) +
                                                        " gains; prove them with --scalar " + sanitize_text(s->get<std::string>(), 20));
  }
  const Json& list = require(gains, "gains", "gains");
  if (!list.is_array()) throw InputError("wrong_type", "gains.gains", "expected an array of core records");
  std::map<Core, GainsRecord> given;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string at = "gains.gains[" + std::to_string(k) + "]";
    require_object(list[k], at);
    const std::string& core = require_string(list[k], "core", at);
    const std::optional<Core> named = core_from_name(core);
    const auto e = std::find_if(expected.begin(), expected.end(), [&](const GainsRecord& r) { return named == r.core; });
    if (e == expected.end())
      throw InputError("wrong_value", at + ".core", "\"" + sanitize_text(core, 80) + "\" is not a core of the spec's law");
    if (given.count(e->core)) throw InputError("duplicate_key", "gains." + core, "the core appears twice");
    given.emplace(e->core, given_record(list[k], *e, "gains." + core, scalar));
  }
  std::vector<GainsRecord> out;
  for (const GainsRecord& e : expected) {
    if (!given.count(e.core))
      throw InputError("missing_field", std::string("gains.") + core_name(e.core), "the gains file lacks this core");
    out.push_back(given.at(e.core));
  }
  return out;
}

}  // namespace imsmc::oracle::detail
