// Scenario configuration: the built-in scenarios (names of docs/scenarios.md) and scenario files.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

Impl parse_impl(const std::string& text) {
  if (text == "reference") return Impl::kReference;
  if (text == "double") return Impl::kDouble;
  if (text == "float") return Impl::kFloat;
  if (text == "reference_float128") return Impl::kReferenceFloat128;
  if (text == "reference_mpdyn") return Impl::kReferenceMpDyn;
  throw InputError("invalid_value", "impl",
                   "expected reference, double, float, reference_float128 or reference_mpdyn, got \"" + text + "\"");
}

const char* impl_name(Impl impl) {
  switch (impl) {
    case Impl::kReference: return "reference";
    case Impl::kDouble: return "double";
    case Impl::kFloat: return "float";
    case Impl::kReferenceFloat128: return "reference_float128";
    case Impl::kReferenceMpDyn: return "reference_mpdyn";
  }
  return "?";
}

const char* scenario_kind_name(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::kPaper1Continuous: return "paper1-continuous";
    case ScenarioKind::kPaper1Discrete: return "paper1-discrete";
    case ScenarioKind::kPaper2FullState: return "paper2-full-state";
    case ScenarioKind::kPaper2Observer: return "paper2-observer";
    case ScenarioKind::kPaper2OpenLoop: return "paper2-open-loop";
  }
  return "?";
}

std::vector<std::string> builtin_scenario_names() {
  return {"paper1-continuous", "paper1-continuous-certified", "paper1-discrete",  "paper2-full-state",
          "paper2-observer",   "paper2-open-loop",            "paper1-continuous-dq", "paper1-continuous-certified-dq",
          "paper1-discrete-dq", "paper1-field-weakening-dq"};
}

/// Paper 2 Table 1 with f = 1e-3 N m s/rad (the paper-1 machine of [P1 defaults]).
constexpr const char* kPaper1DqMotor =
    R"({"Rs": "14", "Ls": "0.4", "M": "0.377", "Rr": "10.1", "Lr": "0.4128", "np": "2", "J": "0.01", "f": "0.001"})";

ScenarioConfig builtin_scenario(const std::string& name) {
  ScenarioConfig c;
  c.name = name;
  c.motor = parse_json_exact(kPaper1DqMotor);
  if (name == "paper1-field-weakening-dq") {
    // Paper 1 sec. 3 above rated speed ([P1 field weakening]): the paper's continuous law on the
    // dq plant, the speed reference ramped to twice the rated speed (psi_r* = 0.5 Wb there).
    c.kind = ScenarioKind::kPaper1Continuous;
    c.spec = parse_json_exact(kPaper1ContinuousSpec);
    c.plant = "dq_pi";
    c.omega_rated = 150.0;
    c.speed_set_point = 300.0;
    c.speed_ramp_time = 1.5;
    c.duration = 3.0;
    return c;
  }
  const std::string dq_suffix = "-dq";
  const bool dq = name.size() > dq_suffix.size() && name.compare(name.size() - dq_suffix.size(), dq_suffix.size(), dq_suffix) == 0;
  const std::string base = dq ? name.substr(0, name.size() - dq_suffix.size()) : name;
  if (dq && base.rfind("paper1-", 0) == 0) c.plant = "dq_pi";
  if (base == "paper1-continuous" || base == "paper1-continuous-certified") {
    c.kind = ScenarioKind::kPaper1Continuous;
    c.spec = parse_json_exact(base == "paper1-continuous" ? kPaper1ContinuousSpec : kPaper1ContinuousCertifiedSpec);
    c.duration = 3.0;
  } else if (base == "paper1-discrete") {
    c.kind = ScenarioKind::kPaper1Discrete;
    c.spec = parse_json_exact(kPaper1DiscreteSpec);
    c.duration = 3.0;
  } else if (!dq && (name == "paper2-full-state" || name == "paper2-observer")) {
    c.kind = name == "paper2-full-state" ? ScenarioKind::kPaper2FullState : ScenarioKind::kPaper2Observer;
    c.spec = parse_json_exact(kPaper2BlockControlSpec);
    c.spec["mode"] = name == "paper2-full-state" ? "full_state" : "observer";
    c.duration = 4.0;
  } else if (!dq && name == "paper2-open-loop") {
    c.kind = ScenarioKind::kPaper2OpenLoop;
    c.spec = parse_json_exact(kPaper2BlockControlSpec);
    c.duration = 1.0;
  } else {
    std::string known;
    for (const auto& n : builtin_scenario_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown_scenario", "scenario",
                     "unknown scenario \"" + name + "\" (not a file either); known: " + known);
  }
  return c;
}

namespace {

ScenarioKind read_kind(const Json& j, const std::string& field) {
  if (!j.is_string()) throw InputError("wrong_type", field, "expected a scenario kind string");
  const auto& s = j.get_ref<const std::string&>();
  for (ScenarioKind k : {ScenarioKind::kPaper1Continuous, ScenarioKind::kPaper1Discrete, ScenarioKind::kPaper2FullState,
                         ScenarioKind::kPaper2Observer, ScenarioKind::kPaper2OpenLoop}) {
    if (s == scenario_kind_name(k)) return k;
  }
  throw InputError("invalid_value", field,
                   "unknown kind \"" + s +
                       "\" (paper1-continuous, paper1-discrete, paper2-full-state, paper2-observer, paper2-open-loop)");
}

double read_positive(const Json& j, const std::string& field) {
  const double v = read_scalar<double>(j, field);
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError("out_of_range", field, "must be finite and > 0");
  return v;
}

double read_finite(const Json& j, const std::string& field) {
  const double v = read_scalar<double>(j, field);
  if (!std::isfinite(v)) throw InputError("out_of_range", field, "must be finite");
  return v;
}

std::array<double, 2> read_pair(const Json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2) throw InputError("bad_dimension", field, "expected an array of 2 numbers");
  return {read_finite(j[0], field + "[0]"), read_finite(j[1], field + "[1]")};
}

unsigned long long read_seed(const Json& j, const std::string& field) {
  if (j.is_number_unsigned()) return j.get<unsigned long long>();
  if (j.is_number_integer()) throw InputError("out_of_range", field, "must be >= 0");
  if (!j.is_string()) throw InputError("wrong_type", field, "expected a non-negative integer");
  const auto& s = j.get_ref<const std::string&>();
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("invalid_value", field, "expected a non-negative decimal integer, got \"" + s + "\"");
  }
  try {
    return std::stoull(s);
  } catch (const std::exception&) {
    throw InputError("out_of_range", field, "does not fit in 64 bits");
  }
}

/// The fields of plant dq_pi (docs/scenarios.md): the plant, the machine, the PI loops, the load,
/// and the moving reference with field weakening.
void read_dq_fields(const Json& j, const std::string& p, ScenarioConfig& c) {
  if (const Json* v = optional(j, "plant", p)) {
    if (!v->is_string() || (v->get<std::string>() != "design_model" && v->get<std::string>() != "dq_pi")) {
      throw InputError("invalid_value", p + ".plant", "expected \"design_model\" or \"dq_pi\"");
    }
    c.plant = v->get<std::string>();
  }
  if (const Json* v = optional(j, "motor", p)) {
    (void)read_motor<double>(*v, p + ".motor");  // validates now, naming the field
    c.motor = *v;
  }
  if (const Json* v = optional(j, "psi_r_ref", p)) c.psi_r_ref = read_positive(*v, p + ".psi_r_ref");
  if (const Json* v = optional(j, "current_loop_omega_c", p)) {
    c.current_loop_omega_c = read_positive(*v, p + ".current_loop_omega_c");
  }
  if (const Json* v = optional(j, "plant_dt", p)) c.plant_dt = read_positive(*v, p + ".plant_dt");
  if (const Json* v = optional(j, "load_torque", p)) c.load_torque = read_finite(*v, p + ".load_torque");
  if (const Json* v = optional(j, "omega_rated", p)) {
    c.omega_rated = read_finite(*v, p + ".omega_rated");
    if (c.omega_rated < 0.0) throw InputError("out_of_range", p + ".omega_rated", "must be >= 0 (0 = no field weakening)");
  }
  if (const Json* v = optional(j, "speed_set_point", p)) c.speed_set_point = read_finite(*v, p + ".speed_set_point");
  if (const Json* v = optional(j, "speed_ramp_time", p)) c.speed_ramp_time = read_positive(*v, p + ".speed_ramp_time");
}

}  // namespace

ScenarioConfig read_scenario(const Json& j) {
  const std::string p = "scenario";
  if (!j.is_object()) throw InputError("wrong_type", p, "a scenario file must hold a JSON object");
  reject_unknown_fields(j,
                        {"scenario", "kind", "base", "spec", "duration", "Ts", "evaluation", "x0", "position_step",
                         "omega_r_amplitude", "omega_r_frequency", "psi_r_final", "psi_r_tau", "load_amplitude",
                         "load_period", "psi0", "open_loop_voltage", "open_loop_frequency", "plant", "motor",
                         "psi_r_ref", "current_loop_omega_c", "plant_dt", "load_torque", "load_noise_std", "seed",
                         "omega_rated", "speed_set_point", "speed_ramp_time"},
                        p);
  ScenarioConfig c;
  if (const Json* base = optional(j, "base", p)) {
    if (!base->is_string()) throw InputError("wrong_type", p + ".base", "expected a built-in scenario name");
    try {
      c = builtin_scenario(base->get<std::string>());
    } catch (const InputError& e) {
      throw InputError(e.code(), p + ".base", e.message());
    }
  } else {
    c.kind = read_kind(require(j, "kind", p), p + ".kind");
    if (!j.contains("spec")) throw InputError("missing_field", p + ".spec", "required without \"base\"");
  }
  if (const Json* k = optional(j, "kind", p)) c.kind = read_kind(*k, p + ".kind");
  if (const Json* name = optional(j, "scenario", p)) {
    if (!name->is_string()) throw InputError("wrong_type", p + ".scenario", "expected a string");
    c.name = name->get<std::string>();
  }
  if (c.name.empty()) c.name = scenario_kind_name(c.kind);
  if (const Json* spec = optional(j, "spec", p)) c.spec = *spec;
  // The law must fit the kind; the full validation of the spec happens at design time with
  // fields named scenario.spec.<name>.
  const Law law = read_law(c.spec, p + ".spec");
  const bool p1c = c.kind == ScenarioKind::kPaper1Continuous, p1d = c.kind == ScenarioKind::kPaper1Discrete;
  const Law expected = p1c ? Law::kPrSectorContinuous : p1d ? Law::kPrSectorDiscrete : Law::kBlockControl;
  if (law != expected) {
    throw InputError("invalid_value", p + ".spec.law",
                     std::string("kind ") + scenario_kind_name(c.kind) + " needs law " + law_name(expected));
  }
  if (c.kind == ScenarioKind::kPaper2FullState) c.spec["mode"] = "full_state";
  if (c.kind == ScenarioKind::kPaper2Observer) c.spec["mode"] = "observer";
  if (const Json* v = optional(j, "duration", p)) c.duration = read_positive(*v, p + ".duration");
  if (const Json* v = optional(j, "Ts", p)) c.Ts = read_positive(*v, p + ".Ts");
  if (const Json* v = optional(j, "evaluation", p)) {
    if (!v->is_string() || (v->get<std::string>() != "sampled" && v->get<std::string>() != "event_located")) {
      throw InputError("invalid_value", p + ".evaluation", "expected \"sampled\" or \"event_located\"");
    }
    c.evaluation = v->get<std::string>();
  }
  if (const Json* v = optional(j, "x0", p)) c.x0 = read_pair(*v, p + ".x0");
  if (const Json* v = optional(j, "position_step", p)) c.position_step = read_finite(*v, p + ".position_step");
  if (const Json* v = optional(j, "omega_r_amplitude", p)) c.omega_r_amplitude = read_finite(*v, p + ".omega_r_amplitude");
  if (const Json* v = optional(j, "omega_r_frequency", p)) c.omega_r_frequency = read_finite(*v, p + ".omega_r_frequency");
  if (const Json* v = optional(j, "psi_r_final", p)) c.psi_r_final = read_positive(*v, p + ".psi_r_final");
  if (const Json* v = optional(j, "psi_r_tau", p)) c.psi_r_tau = read_positive(*v, p + ".psi_r_tau");
  if (const Json* v = optional(j, "load_amplitude", p)) c.load_amplitude = read_finite(*v, p + ".load_amplitude");
  if (const Json* v = optional(j, "load_period", p)) c.load_period = read_positive(*v, p + ".load_period");
  if (const Json* v = optional(j, "psi0", p)) {
    c.psi0 = read_pair(*v, p + ".psi0");
    if (c.psi0[0] == 0.0 && c.psi0[1] == 0.0) {
      throw InputError("out_of_range", p + ".psi0", "the initial flux must be non-zero (B_1 is singular at Psi = 0)");
    }
  }
  if (const Json* v = optional(j, "open_loop_voltage", p)) c.open_loop_voltage = read_finite(*v, p + ".open_loop_voltage");
  if (const Json* v = optional(j, "open_loop_frequency", p)) c.open_loop_frequency = read_finite(*v, p + ".open_loop_frequency");
  read_dq_fields(j, p, c);
  if (const Json* v = optional(j, "load_noise_std", p)) {
    c.load_noise_std = read_finite(*v, p + ".load_noise_std");
    if (c.load_noise_std < 0.0) throw InputError("out_of_range", p + ".load_noise_std", "must be >= 0");
  }
  if (const Json* v = optional(j, "seed", p)) c.seed = read_seed(*v, p + ".seed");
  if (c.plant == "dq_pi" && c.kind != ScenarioKind::kPaper1Continuous && c.kind != ScenarioKind::kPaper1Discrete) {
    throw InputError("invalid_value", p + ".plant", "plant dq_pi is for the paper-1 kinds only");
  }
  for (const char* f : {"omega_rated", "speed_set_point", "speed_ramp_time"}) {
    if (c.plant != "dq_pi" && j.contains(f)) throw InputError("invalid_value", p + "." + f, "needs plant dq_pi");
  }
  if (c.plant != "dq_pi" && (c.omega_rated != 0.0 || c.speed_set_point != 0.0)) {
    throw InputError("invalid_value", p + ".plant", "field weakening and a speed set point need plant dq_pi");
  }
  if (c.plant == "dq_pi" && c.evaluation != "sampled") {
    throw InputError("invalid_value", p + ".evaluation", "plant dq_pi needs evaluation \"sampled\"");
  }
  if (c.duration > 1e4) throw InputError("out_of_range", p + ".duration", "at most 1e4 s");
  return c;
}

ScenarioConfig resolve_scenario(const std::string& name_or_path) {
  const auto names = builtin_scenario_names();
  for (const auto& n : names) {
    if (n == name_or_path) return builtin_scenario(n);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_path, ec)) return builtin_scenario(name_or_path);  // throws
  return read_scenario(read_json_file(name_or_path));
}

std::size_t ScenarioTrace::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw std::out_of_range("no trace column " + name);
}

std::vector<double> ScenarioTrace::values(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[c]);
  return v;
}

std::string trace_csv(const ScenarioTrace& trace) {
  std::ostringstream out;
  out.precision(17);
  for (std::size_t i = 0; i < trace.columns.size(); ++i) out << (i ? "," : "") << trace.columns[i];
  out << '\n';
  for (const auto& r : trace.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
    out << '\n';
  }
  return out.str();
}

}  // namespace imsmc::oracle
