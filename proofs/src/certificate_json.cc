// Exact JSON form of the certificate inputs and the whole-certificate re-check; see
// certificate_json.hpp.
#include "imsmc/proofs/certificate_json.hpp"

#include <functional>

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
  return exact_text(v.get<std::string>(), "inputs." + key);
}

Matrix matrix_of(const Json& j, const std::string& key) {
  const Json& v = field_of(j, key);
  std::vector<std::vector<std::string>> rows;
  if (!v.is_array() || v.empty()) throw InputError("not_a_matrix", "inputs." + key, "expected an array of rows");
  for (const Json& row : v) {
    if (!row.is_array()) throw InputError("not_a_matrix", "inputs." + key, "expected an array of rows");
    std::vector<std::string> entries;
    for (const Json& e : row) {
      if (!e.is_string()) throw InputError("not_a_number", "inputs." + key, "expected exact \"p/q\" strings");
      entries.push_back(e.get<std::string>());
    }
    rows.push_back(std::move(entries));
  }
  return exact_matrix(rows, "inputs." + key);
}

void expect_kind(const Json& j, const char* kind) {
  if (field_of(j, "kind") != kind) {
    throw InputError("wrong_kind", "inputs.kind", std::string("expected ") + kind);
  }
}

}  // namespace

Json inputs_to_json(const BlockControlCertificateInput& in) {
  Json j{{"kind", "block_control"},  {"k1", json_exact(in.k1)},         {"k2", json_exact(in.k2)},
         {"u0", json_exact(in.u0)},   {"g", json_exact(in.g)},           {"l1", json_exact(in.l1)},
         {"l2", json_exact(in.l2)},   {"T_over_J", json_exact(in.T_over_J)},
         {"alpha_T", json_exact(in.alpha_T)}};
  if (in.a) j["a"] = json_exact(*in.a);
  return j;
}

Json inputs_to_json(const ContinuousSectorCertificateInput& in) {
  Json j{{"kind", "pr_sector_continuous"},
         {"A", json_exact(in.A)},         {"B", json_exact(in.B)},         {"Q", json_exact(in.Q)},
         {"r", json_exact(in.r)},         {"alpha", json_exact(in.alpha)}, {"K", json_exact(in.K)},
         {"P", json_exact(in.P)},         {"S", json_exact(in.S)},         {"Delta", json_exact(in.Delta)},
         {"R", json_exact(in.R)},         {"eps", json_exact(in.eps)}};
  if (in.SB) j["SB"] = json_exact(*in.SB);
  if (in.G) j["G"] = json_exact(*in.G);
  return j;
}

Json inputs_to_json(const DiscreteSectorCertificateInput& in) {
  return {{"kind", "pr_sector_discrete"},
          {"Phi", json_exact(in.Phi)},    {"Gamma", json_exact(in.Gamma)},
          {"Phi_gap_bound", json_exact(in.Phi_gap_bound)},
          {"P", json_exact(in.P)},        {"S", json_exact(in.S)},
          {"Delta", json_exact(in.Delta)}, {"R", json_exact(in.R)},
          {"eps", json_exact(in.eps)}};
}

BlockControlCertificateInput block_control_inputs_from_json(const Json& j) {
  expect_kind(j, "block_control");
  BlockControlCertificateInput in;
  in.k1 = rational_of(j, "k1");
  in.k2 = rational_of(j, "k2");
  in.u0 = rational_of(j, "u0");
  in.g = rational_of(j, "g");
  in.l1 = rational_of(j, "l1");
  in.l2 = rational_of(j, "l2");
  in.T_over_J = rational_of(j, "T_over_J");
  in.alpha_T = rational_of(j, "alpha_T");
  if (j.contains("a")) in.a = rational_of(j, "a");
  return in;
}

ContinuousSectorCertificateInput continuous_sector_inputs_from_json(const Json& j) {
  expect_kind(j, "pr_sector_continuous");
  ContinuousSectorCertificateInput in;
  in.A = matrix_of(j, "A");
  in.B = matrix_of(j, "B");
  in.Q = matrix_of(j, "Q");
  in.r = rational_of(j, "r");
  in.alpha = rational_of(j, "alpha");
  in.K = rational_of(j, "K");
  in.P = matrix_of(j, "P");
  in.S = matrix_of(j, "S");
  in.Delta = matrix_of(j, "Delta");
  in.R = matrix_of(j, "R");
  in.eps = rational_of(j, "eps");
  if (j.contains("SB")) in.SB = rational_of(j, "SB");
  if (j.contains("G")) in.G = matrix_of(j, "G");
  return in;
}

DiscreteSectorCertificateInput discrete_sector_inputs_from_json(const Json& j) {
  expect_kind(j, "pr_sector_discrete");
  DiscreteSectorCertificateInput in;
  in.Phi = matrix_of(j, "Phi");
  in.Gamma = matrix_of(j, "Gamma");
  in.Phi_gap_bound = rational_of(j, "Phi_gap_bound");
  in.P = matrix_of(j, "P");
  in.S = matrix_of(j, "S");
  in.Delta = matrix_of(j, "Delta");
  in.R = matrix_of(j, "R");
  in.eps = rational_of(j, "eps");
  return in;
}

RecheckReport recheck_certificate(const Json& certificate) {
  if (!certificate.is_object() || !certificate.contains("inputs")) {
    throw InputError("missing_field", "inputs", "the certificate carries no inputs to re-check against");
  }
  if (!certificate.contains("obligations") || !certificate["obligations"].is_array()) {
    throw InputError("missing_field", "obligations", "the certificate has no obligations array");
  }
  if (!certificate.contains("all_proved") || !certificate["all_proved"].is_boolean()) {
    throw InputError("missing_field", "all_proved", "the certificate has no boolean all_proved");
  }
  const Json& inputs = certificate["inputs"];
  const std::string kind = field_of(inputs, "kind").is_string() ? inputs["kind"].get<std::string>() : "";
  // Inputs are parsed once, before any obligation, so that a malformed field is an input error
  // rather than a silent "does not re-check".
  std::function<bool(const Json&)> check_one;
  if (kind == "block_control") {
    check_one = [in = block_control_inputs_from_json(inputs)](const Json& o) { return recheck(in, o); };
  } else if (kind == "pr_sector_continuous") {
    check_one = [in = continuous_sector_inputs_from_json(inputs)](const Json& o) { return recheck(in, o); };
  } else if (kind == "pr_sector_discrete") {
    check_one = [in = discrete_sector_inputs_from_json(inputs)](const Json& o) { return recheck(in, o); };
  } else {
    throw InputError("wrong_kind", "inputs.kind",
                     "expected block_control, pr_sector_continuous or pr_sector_discrete");
  }
  RecheckReport report;
  bool every_proved = true;
  for (const Json& o : certificate["obligations"]) {
    ++report.obligations;
    const bool proved = o.is_object() && o.contains("status") && o["status"] == "proved";
    every_proved = every_proved && proved;
    if (!check_one(o)) {
      report.failed.push_back(o.is_object() && o.contains("id") && o["id"].is_string()
                                  ? o["id"].get<std::string>()
                                  : "(obligation without id)");
    }
  }
  report.all_proved_consistent = certificate["all_proved"].get<bool>() == every_proved;
  return report;
}

}  // namespace imsmc::proofs
