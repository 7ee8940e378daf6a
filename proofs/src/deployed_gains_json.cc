// The certificate's "gains" section (deployed_gains.hpp) and its re-check: the given values are
// carried as exact hex floats, the block-control enclosures are re-derived from the carried
// spec values, and the stability inputs must be the given values (deployed_recheck.hpp).
#include <map>

#include "deployed_recheck.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/proofs/deployed_gains.hpp"
#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {
namespace {

using Json = nlohmann::json;

// The spec values of a block-control certificate, in BlockControlSpecValues order; the motor
// parameters and T are positive (reference::validate), the gains are never divided by.
struct SpecMember {
  const char* name;
  Rational BlockControlSpecValues::*member;
  bool positive;
};
using S = BlockControlSpecValues;
constexpr SpecMember kSpecMembers[] = {
    {"Rs", &S::Rs, true},  {"Ls", &S::Ls, true},  {"M", &S::M, true},    {"Rr", &S::Rr, true},  {"Lr", &S::Lr, true},
    {"np", &S::np, true},  {"J", &S::J, true},    {"T", &S::T, true},    {"k1", &S::k1, false}, {"k2", &S::k2, false},
    {"u0", &S::u0, false}, {"g", &S::g, false},   {"l1", &S::l1, false}, {"l2", &S::l2, false}};

// At most this many coefficients and entries per coefficient (bounded re-check work).
constexpr std::size_t kMaxCoefficients = 64;
constexpr std::size_t kMaxEntries = 16;

const Json& member(const Json& j, const std::string& key, const std::string& field) {
  if (!j.is_object() || !j.contains(key)) throw InputError("missing_field", field, "the certificate has no " + field);
  return j[key];
}

const Json& array_member(const Json& j, const std::string& key, const std::string& field, std::size_t max) {
  const Json& v = member(j, key, field);
  if (!v.is_array() || v.empty() || v.size() > max)
    throw InputError("wrong_type", field, "expected an array of 1 to " + std::to_string(max) + " entries");
  return v;
}

Rational exact_member(const Json& v, const std::string& field) {
  if (!v.is_string()) throw InputError("not_a_number", field, "expected an exact number as a string");
  return bounded_exact_text(v.get<std::string>(), field);
}

bool representable(const Rational& q, const std::string& scalar) {
  try {
    if (scalar == "float") return exact(reference::from_rational<float>(q)) == q;
    return exact(reference::from_rational<double>(q)) == q;
  } catch (const InputError&) {
    return false;  // beyond the scalar's range
  }
}

// The entries of an exact input (a "p/q" string or a matrix of them), row-major.
std::vector<Rational> flattened(const Json& v, const std::string& field) {
  std::vector<Rational> out;
  if (v.is_string()) out.push_back(exact_member(v, field));
  if (v.is_array())
    for (const Json& row : v)
      for (const Json& e : row) out.push_back(exact_member(e, field));
  return out;
}

}  // namespace

Json deployed_to_json(const DeployedGainsInput& in) {
  Json j{{"sha256", in.sha256}, {"scalar", in.scalar}, {"coefficients", Json::array()}};
  if (in.block_control_spec) {
    Json spec = Json::object();
    for (const SpecMember& m : kSpecMembers) spec[m.name] = json_exact((*in.block_control_spec).*(m.member));
    j["spec"] = spec;
  }
  for (const DeployedCoefficient& c : in.coefficients) {
    Json given = Json::array();
    for (const Rational& v : c.given) given.push_back(detail::hex_of(v, in.scalar));
    Json entry{{"core", c.core}, {"field", c.field}, {"given", given}};
    if (!in.block_control_spec) {
      Json exact_values = Json::array();
      for (const Interval& x : c.exact) exact_values.push_back({json_exact(x.lower), json_exact(x.upper)});
      entry["exact"] = exact_values;
    }
    j["coefficients"].push_back(std::move(entry));
  }
  return j;
}

DeployedGainsInput deployed_from_json(const Json& j, const std::string& law) {
  DeployedGainsInput in;
  const Json& sha = member(j, "sha256", "gains.sha256");
  const Json& scalar = member(j, "scalar", "gains.scalar");
  if (!sha.is_string() || !scalar.is_string()) throw InputError("wrong_type", "gains", "sha256 and scalar are strings");
  in.sha256 = sha.get<std::string>();
  in.scalar = scalar.get<std::string>();
  (void)margin_for_scalar(in.scalar);
  std::map<std::string, Interval> derived;
  if (law == "block_control") {
    const Json& spec = member(j, "spec", "gains.spec");
    BlockControlSpecValues values;
    for (const SpecMember& m : kSpecMembers) {
      const std::string field = std::string("gains.spec.") + m.name;
      values.*(m.member) = exact_member(member(spec, m.name, field), field);
      if (m.positive && !(values.*(m.member) > 0)) throw InputError("out_of_range", field, "must be > 0");
    }
    for (const DeployedCoefficient& c : block_control_exact_coefficients(values)) derived[c.core + "." + c.field] = c.exact[0];
    in.block_control_spec = values;
  }
  const Json& list = array_member(j, "coefficients", "gains.coefficients", kMaxCoefficients);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string at = "gains.coefficients[" + std::to_string(k) + "]";
    const Json& core = member(list[k], "core", at + ".core");
    const Json& field = member(list[k], "field", at + ".field");
    if (!core.is_string() || !field.is_string()) throw InputError("wrong_type", at, "core and field are strings");
    DeployedCoefficient c{core.get<std::string>(), field.get<std::string>(), {}, {}};
    const Json& given = array_member(list[k], "given", at + ".given", kMaxEntries);
    for (std::size_t i = 0; i < given.size(); ++i)
      c.given.push_back(exact_member(given[i], at + ".given[" + std::to_string(i) + "]"));
    if (in.block_control_spec) {
      const auto it = derived.find(c.core + "." + c.field);
      if (it == derived.end() || c.given.size() != 1)
        throw InputError("wrong_value", at, "not a scalar coefficient of the block-control deployment");
      c.exact.push_back(it->second);
    } else {
      const Json& exact_values = array_member(list[k], "exact", at + ".exact", kMaxEntries);
      for (std::size_t i = 0; i < exact_values.size(); ++i) {
        const std::string e = at + ".exact[" + std::to_string(i) + "]";
        if (!exact_values[i].is_array() || exact_values[i].size() != 2)
          throw InputError("wrong_type", e, "expected [lower, upper]");
        c.exact.push_back({exact_member(exact_values[i][0], e), exact_member(exact_values[i][1], e)});
        if (c.exact.back().lower > c.exact.back().upper) throw InputError("out_of_range", e, "needs lower <= upper");
      }
      if (c.exact.size() != c.given.size()) throw InputError("dimension_mismatch", at, "given and exact differ in length");
    }
    in.coefficients.push_back(std::move(c));
  }
  return in;
}

bool recheck_deployed(const DeployedGainsInput& in, const Json& o) {
  try {
    for (const DeployedCoefficient& c : in.coefficients) {
      if (o.at("id") != "deployed." + c.core + "." + c.field) continue;
      const ObligationResult fresh = prove_deployed_coefficient(c, in.scalar);
      return o.at("status") == to_string(fresh.status) && o.at("witness") == fresh.witness &&
             o.at("claim") == fresh.claim && o.at("equation") == fresh.equation;
    }
    return false;
  } catch (const std::exception&) {
    return false;  // malformed JSON: not re-checked
  }
}

namespace detail {

// The stability obligations' inputs that are deployed coefficients, and where each comes from.
const std::vector<std::pair<std::string, std::string>>& input_sources(const std::string& kind) {
  static const std::map<std::string, std::vector<std::pair<std::string, std::string>>> sources{
      {"block_control",
       {{"k1", "block_control.k1"}, {"k2", "block_control.k2"}, {"u0", "block_control.u0"}, {"g", "block_control.g"},
        {"l1", "flux_load_observer.l1"}, {"l2", "flux_load_observer.l2"},
        {"T_over_J", "flux_load_observer.T_over_J"}, {"a", "flux_load_observer.a"},
        {"sigma_over_T", "block_control.sigma_over_T"}}},
      {"pr_sector_continuous",
       {{"S", "pr_sector_continuous.S"}, {"G", "pr_sector_continuous.G"}, {"SB", "pr_sector_continuous.SB"},
        {"Delta", "pr_sector_continuous.Delta"}, {"alpha", "pr_sector_continuous.alpha"}}},
      {"pr_sector_discrete",
       {{"S", "pr_sector_discrete.S_d"}, {"Delta", "pr_sector_discrete.Delta_d"}, {"F", "pr_sector_discrete.F"},
        {"kd_over_abs_sg", "pr_sector_discrete.kd_over_abs_sg"}}}};
  return sources.at(kind);
}

DeployedCheck deployed_checker(const Json& certificate, const std::string& kind, const std::string& scalar,
                               RecheckReport& report) {
  DeployedCheck out;
  const DeployedGainsInput in = deployed_from_json(certificate.at("gains"), kind);
  if (in.scalar != scalar) report.inputs.push_back({"gains.scalar", "is not the certificate's scalar " + scalar});
  std::map<std::string, const DeployedCoefficient*> by_name;
  for (const DeployedCoefficient& c : in.coefficients) {
    by_name[c.core + "." + c.field] = &c;
    for (const Rational& v : c.given)
      if (!representable(v, scalar)) {
        report.inputs.push_back({"gains." + c.core + "." + c.field, "a given value that is not a " + scalar});
        break;
      }
  }
  // The stability obligations must have been decided on the given values, not on others.
  const Json& inputs = certificate.at("inputs");
  for (const auto& [key, source] : input_sources(kind)) {
    const auto it = by_name.find(source);
    if (it == by_name.end() || !inputs.contains(key) || flattened(inputs[key], "inputs." + key) != it->second->given)
      report.inputs.push_back({"inputs." + key, "is not the given " + source});
  }
  if (in.block_control_spec) {
    const std::pair<const char*, Rational> carried[] = {
        {"Rr", in.block_control_spec->Rr}, {"Lr", in.block_control_spec->Lr}, {"T", in.block_control_spec->T}};
    for (const auto& [key, value] : carried)
      if (!inputs.contains(key) || flattened(inputs[key], std::string("inputs.") + key) != std::vector<Rational>{value})
        report.inputs.push_back({std::string("inputs.") + key, std::string("is not gains.spec.") + key});
  }
  for (const std::string& name : deployed_coefficient_names(kind)) out.ids.push_back("deployed." + name);
  out.check = [in](const Json& o) { return recheck_deployed(in, o); };
  return out;
}

}  // namespace detail
}  // namespace imsmc::proofs
