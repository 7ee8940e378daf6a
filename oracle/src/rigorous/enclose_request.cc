// The eval hook of the rigorous room: a step op's request with "enclose": true and "gains"
// (docs/cli.md "Enclosures of the deployed laws"). The fields are those of the reference op;
// every input must be exactly a value of the gains scalar (the core's own input).
#include <string>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle::rigorous {
namespace {

/// A number that is exactly a float (kFloat) or a double, returned as that double.
double exact_input(const Json& j, const std::string& field, GainsScalar scalar) {
  const double v = scalar == GainsScalar::kFloat ? static_cast<double>(read_scalar<float>(j, field))
                                                 : read_scalar<double>(j, field);
  reference::Rational q;
  if (j.is_string()) {
    q = *reference::parse_exact(j.get_ref<const std::string&>());  // read_scalar accepted it
  } else if (j.is_number_unsigned()) {
    q = reference::Rational(j.get<std::uint64_t>());
  } else {
    q = reference::Rational(j.get<std::int64_t>());
  }
  if (reference::to_rational(v) != q) {
    throw InputError("inexact_input", field,
                     std::string("not exactly a ") + (scalar == GainsScalar::kFloat ? "float" : "double") +
                         " (the enclosure is of the law at the core's exact input: give the value's hex float, e.g. " +
                         reference::to_hex(v) + ")");
  }
  return v;
}

std::vector<double> exact_inputs(const Json& j, const std::string& field, GainsScalar scalar, std::size_t size) {
  if (!j.is_array() || j.empty() || j.size() > kMaxMatrixDimension || (size != 0 && j.size() != size)) {
    throw InputError("wrong_dimension", field,
                     size != 0 ? "expected an array of " + std::to_string(size) + " numbers"
                               : "expected a non-empty array of at most " + std::to_string(kMaxMatrixDimension) + " numbers");
  }
  std::vector<double> v;
  for (std::size_t k = 0; k < j.size(); ++k) v.push_back(exact_input(j[k], field + "[" + std::to_string(k) + "]", scalar));
  return v;
}

double member(const Json& obj, const char* name, const std::string& path, GainsScalar scalar) {
  return exact_input(require(obj, name, path), join_path(path, name), scalar);
}

Json sector_step(const Json& request, GainsScalar scalar, bool discrete) {
  reject_unknown_fields(request, {"op", "id", "spec", "x", "sigma_prev", "enclose", "gains"}, "");
  const DeployedCoefficients g =
      deployed_coefficients(require(request, "spec"), "spec", scalar, discrete ? Core::kPrSectorDiscrete : Core::kPrSectorContinuous);
  SectorInput in;
  in.x = exact_inputs(require(request, "x"), "x", scalar, 0);
  const Json* sp = optional(request, "sigma_prev");
  if (!discrete || g.hysteresis) {
    in.sigma_prev = read_flag(require(request, "sigma_prev"), "sigma_prev");
  } else if (sp != nullptr) {
    throw InputError("unexpected_field", "sigma_prev", "the printed discrete law has no hysteresis; sigma_prev needs spec.alpha");
  }
  return (discrete ? enclose_pr_sector_discrete(g, in) : enclose_pr_sector_continuous(g, in)).to_json();
}

Json block_step(const Json& request, GainsScalar scalar) {
  reject_unknown_fields(request, {"op", "id", "spec", "x", "TL", "Im_hat", "refs", "enclose", "gains"}, "");
  const DeployedCoefficients g = deployed_coefficients(require(request, "spec"), "spec", scalar, Core::kBlockControl);
  const Json& x = require(request, "x");
  reject_unknown_fields(x, {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"}, "x");
  BlockInput in;
  in.omega = member(x, "omega", "x", scalar);
  in.psi_alpha = member(x, "psi_alpha", "x", scalar);
  in.psi_beta = member(x, "psi_beta", "x", scalar);
  in.i_alpha = member(x, "i_alpha", "x", scalar);
  in.i_beta = member(x, "i_beta", "x", scalar);
  (void)member(x, "theta", "x", scalar);  // part of the state; the law does not use it
  in.TL = exact_input(require(request, "TL"), "TL", scalar);
  in.Im_hat = exact_input(require(request, "Im_hat"), "Im_hat", scalar);
  const Json& refs = require(request, "refs");
  reject_unknown_fields(refs, {"omega_r", "psi_r"}, "refs");
  const auto wr = exact_inputs(require(refs, "omega_r", "refs"), "refs.omega_r", scalar, 3);
  const auto pr = exact_inputs(require(refs, "psi_r", "refs"), "refs.psi_r", scalar, 3);
  for (std::size_t k = 0; k < 3; ++k) {
    in.omega_r[k] = wr[k];
    in.psi_r[k] = pr[k];
  }
  return enclose_block_control(g, in).to_json();
}

Json observer_step(const Json& request, GainsScalar scalar) {
  reject_unknown_fields(request, {"op", "id", "spec", "omega", "i", "u", "omega_hat", "TL_hat", "psi_hat", "enclose", "gains"}, "");
  const DeployedCoefficients g = deployed_coefficients(require(request, "spec"), "spec", scalar, Core::kFluxLoadObserver);
  ObserverInput in;
  in.omega = exact_input(require(request, "omega"), "omega", scalar);
  const auto i = exact_inputs(require(request, "i"), "i", scalar, 2);
  in.i_alpha = i[0];
  in.i_beta = i[1];
  const Json& u = require(request, "u");  // read (a malformed u is reported), not used by [P2 (15)]
  reject_unknown_fields(u, {"u_alpha", "u_beta"}, "u");
  (void)member(u, "u_alpha", "u", scalar);
  (void)member(u, "u_beta", "u", scalar);
  in.omega_hat = exact_input(require(request, "omega_hat"), "omega_hat", scalar);
  in.TL_hat = exact_input(require(request, "TL_hat"), "TL_hat", scalar);
  const auto p = exact_inputs(require(request, "psi_hat"), "psi_hat", scalar, 2);
  in.psi_alpha = p[0];
  in.psi_beta = p[1];
  return enclose_flux_load_observer(g, in).to_json();
}

Json motor_step(const Json& request, GainsScalar scalar) {
  // The deployed motor_discrete gains are those of a block-control deployment: "spec" replaces
  // the reference op's "motor" and "T".
  reject_unknown_fields(request, {"op", "id", "spec", "x", "u", "TL", "enclose", "gains"}, "");
  const DeployedCoefficients g = deployed_coefficients(require(request, "spec"), "spec", scalar, Core::kMotorDiscrete);
  const Json& x = require(request, "x");
  reject_unknown_fields(x, {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"}, "x");
  const Json& u = require(request, "u");
  reject_unknown_fields(u, {"u_alpha", "u_beta"}, "u");
  MotorInput in{member(x, "omega", "x", scalar),   member(x, "psi_alpha", "x", scalar),
                member(x, "psi_beta", "x", scalar), member(x, "i_alpha", "x", scalar),
                member(x, "i_beta", "x", scalar),   member(x, "theta", "x", scalar),
                member(u, "u_alpha", "u", scalar),  member(u, "u_beta", "u", scalar),
                exact_input(require(request, "TL"), "TL", scalar)};
  Json out = enclose_motor_discrete(g, in).to_json();
  Json state = Json::object();
  for (const char* k : {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"}) {
    state[k] = out[k];
    out.erase(k);
  }
  out["x"] = state;
  return out;
}

}  // namespace

Json enclose_request(const std::string& op, const Json& request) {
  const GainsScalar scalar = read_gains_scalar(require(request, "gains"), "gains");
  if (op == "pr_sector_discrete.step") return sector_step(request, scalar, true);
  if (op == "pr_sector_continuous.step") return sector_step(request, scalar, false);
  if (op == "block_control.step") return block_step(request, scalar);
  if (op == "flux_load_observer.step") return observer_step(request, scalar);
  if (op == "motor.discrete_step") return motor_step(request, scalar);
  throw InputError("unexpected_field", "enclose", "op " + op + " has no enclosure");
}

}  // namespace imsmc::oracle::rigorous
