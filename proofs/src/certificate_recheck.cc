// Whole-certificate re-check (certificate_json.hpp): the complete obligation set of the law,
// derived inputs recomputed from the primary ones, bounded work validated first.
#include <algorithm>
#include <functional>
#include <map>

#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/proofs/matrix_exp.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::proofs {
namespace {

using Json = nlohmann::json;
using Checker = std::function<bool(const Json&)>;

const std::string& required_string(const Json& c, const std::string& key, const std::string& field) {
  if (!c.contains(key) || !c[key].is_string())
    throw InputError("missing_field", field, "the certificate has no string " + field);
  return c[key].get_ref<const std::string&>();
}

// Field errors of the obligation layer name the input ("P"); in a certificate it is "inputs.P".
template <typename Input>
void validate_inputs(const Input& in) {
  try {
    validate(in);
  } catch (const InputError& e) {
    throw InputError(e.code(), "inputs." + e.field(), e.message());
  }
}

bool representable(const Rational& q, bool single) {
  try {
    if (single) return reference::to_rational<double>(static_cast<double>(reference::from_rational<float>(q))) == q;
    return reference::to_rational<double>(reference::from_rational<double>(q)) == q;
  } catch (const InputError&) {
    return false;  // beyond the scalar's range
  }
}

// Deployed coefficients are roundings to the scalar: each must be one of its values exactly.
void check_representable(const Json& inputs, const std::string& kind, const std::string& scalar,
                         RecheckReport& report) {
  static const std::map<std::string, std::vector<std::string>> deployed{
      {"block_control", {"k1", "k2", "u0", "g", "l1", "l2", "T_over_J", "a", "sigma_over_T"}},
      {"pr_sector_continuous", {"alpha", "S", "Delta", "P", "SB", "G"}},
      {"pr_sector_discrete", {"Phi", "Gamma", "P", "S", "Delta", "F", "kd_over_abs_sg"}}};
  for (const std::string& key : deployed.at(kind)) {
    if (!inputs.contains(key)) continue;
    const Json& v = inputs[key];
    std::vector<const Json*> entries;  // a scalar, or the entries of a matrix
    if (v.is_string()) entries.push_back(&v);
    if (v.is_array())
      for (const Json& row : v)
        for (const Json& e : row) entries.push_back(&e);
    for (const Json* e : entries) {
      if (!representable(bounded_exact_text(e->get<std::string>(), "inputs." + key), scalar == "float")) {
        report.inputs.push_back({"inputs." + key, "a deployed value that is not a " + scalar + ": " + e->get<std::string>()});
        break;
      }
    }
  }
}

void check_margin(const Json& inputs, const std::string& kind, const std::string& scalar, RecheckReport& report) {
  if (kind == "block_control") return;
  if (bounded_exact_text(inputs.at("eps").get<std::string>(), "inputs.eps") != margin_for_scalar(scalar))
    report.inputs.push_back({"inputs.eps", "the margin of a " + scalar + " design is " +
                                               to_string(margin_for_scalar(scalar))});
}

Rational positive(const std::optional<Rational>& v, const std::string& field) {
  if (!v) throw InputError("missing_field", field, "the certificate's inputs have no " + field.substr(7));
  if (!(*v > 0)) throw InputError("out_of_range", field, "must be > 0");
  return *v;
}

Checker block_control_checker(const Json& inputs, RecheckReport& report) {
  BlockControlCertificateInput in = block_control_inputs_from_json(inputs);
  const Rational alpha_T = positive(in.Rr, "inputs.Rr") / positive(in.Lr, "inputs.Lr") * positive(in.T, "inputs.T");
  if (alpha_T > kMaxAlphaT)
    throw InputError("out_of_range", "inputs.alpha_T",
                     "(Rr/Lr) T must be at most " + std::to_string(kMaxAlphaT));
  if (in.alpha_T != alpha_T) report.inputs.push_back({"inputs.alpha_T", "is not (Rr/Lr) T = " + to_string(alpha_T)});
  in.alpha_T = alpha_T;
  return [in](const Json& o) { return recheck(in, o); };
}

// The stored SB is a rounding of S_ref B, and S a rounding of S_ref: within 8 units of
// roundoff of (|S| |B| + |SB|) of the exact S B (round-to-nearest and a float accumulation).
void check_stored_SB(const ContinuousSectorCertificateInput& in, int precision_bits, RecheckReport& report) {
  if (!in.SB) return;
  Rational exact_SB = 0, magnitude = abs(*in.SB);
  for (std::size_t i = 0; i < in.S.cols(); ++i) {
    exact_SB += in.S(0, i) * in.B(i, 0);
    magnitude += abs(in.S(0, i) * in.B(i, 0));
  }
  const Rational tolerance = magnitude * 8 / Rational(BigInt(1) << precision_bits);
  if (abs(*in.SB - exact_SB) > tolerance)
    report.inputs.push_back({"inputs.SB", "is not a rounding of S B = " + to_decimal(exact_SB, 17)});
}

void check_carried_R(const Json& inputs, const Matrix& R, RecheckReport& report) {
  if (inputs.contains("R") && !(Json(json_exact(R)) == inputs["R"]))
    report.inputs.push_back({"inputs.R", "is not (1 - r) Q"});
}

Checker continuous_checker(const Json& inputs, const std::string& scalar, RecheckReport& report) {
  const ContinuousSectorCertificateInput in = continuous_sector_inputs_from_json(inputs);
  validate_inputs(in);
  check_stored_SB(in, scalar == "float" ? 24 : 53, report);
  check_carried_R(inputs, in.R, report);
  return [in](const Json& o) { return recheck(in, o); };
}

Checker discrete_checker(const Json& inputs, RecheckReport& report) {
  const DiscreteSectorCertificateInput in = discrete_sector_inputs_from_json(inputs);
  DiscreteSectorCertificateInput shapes = in;  // a bound <= 0 is reported below, not malformed
  shapes.Phi_gap_bound = 0;
  validate_inputs(shapes);
  const auto& plant = *in.plant;
  const std::size_t n = in.Phi.rows();
  if (plant.A.rows() != n || plant.A.cols() != n) throw InputError("dimension_mismatch", "inputs.A", "must be n x n like Phi");
  if (plant.B.rows() != n || plant.B.cols() != 1) throw InputError("dimension_mismatch", "inputs.B", "must be n x 1");
  if (plant.Q.rows() != n || plant.Q.cols() != n) throw InputError("dimension_mismatch", "inputs.Q", "must be n x n like Phi");
  if (!(plant.r > 0 && plant.r < 1)) throw InputError("out_of_range", "inputs.r", "needs 0 < r < 1");
  // rho >= ||exp(A Ts) - Phi||_2 re-derived here (paper 1 eq. (41)); the carried bound may be
  // larger (the claim then covers more), never smaller.
  const Rational rho = phi_gap_bound(plant.A, plant.Ts, in.Phi, "inputs.Ts");
  if (!(in.Phi_gap_bound > 0) || in.Phi_gap_bound < rho)
    report.inputs.push_back({"inputs.Phi_gap_bound", "must be >= the re-derived bound " + to_decimal(rho, 6) +
                                                         " of ||exp(A Ts) - Phi||_2"});
  check_carried_R(inputs, in.R, report);
  return [in](const Json& o) { return recheck(in, o); };
}

std::string id_of(const Json& o) {
  return o.is_object() && o.contains("id") && o["id"].is_string() ? o["id"].get<std::string>()
                                                                   : "(obligation without id)";
}

// Every required id exactly once; returns whether every required obligation is proved.
bool check_obligation_set(const Json& list, const std::vector<std::string>& ids, const Checker& check,
                          RecheckReport& report) {
  std::map<std::string, std::size_t> count;
  for (const Json& o : list) ++count[id_of(o)];
  const std::map<std::string, std::size_t> required = [&] {
    std::map<std::string, std::size_t> m;
    for (const std::string& id : ids) m[id] = 0;
    return m;
  }();
  bool every_proved = true;
  for (const Json& o : list) {
    const std::string id = id_of(o);
    ++report.obligations;
    if (!required.count(id)) {
      report.unexpected.push_back(id);
      every_proved = false;
    } else if (count.at(id) > 1) {
      report.duplicated.push_back(id);
      every_proved = false;
    } else {
      every_proved = every_proved && o.contains("status") && o["status"] == "proved";
      if (!check(o)) report.failed.push_back(id);
    }
  }
  for (const std::string& id : ids) {
    if (count[id] == 0) {
      report.missing.push_back(id);
      every_proved = false;
    }
  }
  auto unique = [](std::vector<std::string>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  unique(report.unexpected);
  unique(report.duplicated);
  return every_proved;
}

}  // namespace

RecheckReport recheck_certificate(const Json& certificate) {
  if (!certificate.is_object()) throw InputError("wrong_type", "(top level)", "a certificate is a JSON object");
  // Bounded work first: no string (hence no exact number) is long, the lists are short.
  require_short_strings(certificate, "", kMaxCertificateStringChars);
  if (!certificate.contains("inputs") || !certificate["inputs"].is_object())
    throw InputError("missing_field", "inputs", "the certificate carries no inputs to re-check against");
  if (!certificate.contains("obligations") || !certificate["obligations"].is_array())
    throw InputError("missing_field", "obligations", "the certificate has no obligations array");
  if (certificate["obligations"].size() > kMaxObligations)
    throw InputError("too_large", "obligations", "at most " + std::to_string(kMaxObligations) + " obligations");
  if (!certificate.contains("all_proved") || !certificate["all_proved"].is_boolean())
    throw InputError("missing_field", "all_proved", "the certificate has no boolean all_proved");
  const std::string& law = required_string(certificate, "law", "law");
  const std::string& scalar = required_string(certificate, "scalar", "scalar");
  (void)margin_for_scalar(scalar);  // "float" or "double"
  const Json& inputs = certificate["inputs"];
  const std::string& kind = required_string(inputs, "kind", "inputs.kind");
  const std::vector<std::string> ids = obligation_ids(kind);
  if (ids.empty())
    throw InputError("wrong_kind", "inputs.kind", "expected block_control, pr_sector_continuous or pr_sector_discrete");
  if (obligation_ids(law).empty())
    throw InputError("wrong_value", "law", "expected block_control, pr_sector_continuous or pr_sector_discrete");

  RecheckReport report;
  if (law != kind) report.inputs.push_back({"law", "the law is " + law + " but the inputs are of " + kind});
  // Inputs are parsed and validated once, before any obligation, so that a malformed field is
  // an input error rather than a silent "does not re-check".
  const Checker check = kind == "block_control"          ? block_control_checker(inputs, report)
                        : kind == "pr_sector_continuous" ? continuous_checker(inputs, scalar, report)
                                                         : discrete_checker(inputs, report);
  check_margin(inputs, kind, scalar, report);
  check_representable(inputs, kind, scalar, report);
  const bool every_proved = check_obligation_set(certificate["obligations"], ids, check, report);
  report.all_proved_consistent = certificate["all_proved"].get<bool>() == every_proved;
  return report;
}

}  // namespace imsmc::proofs
