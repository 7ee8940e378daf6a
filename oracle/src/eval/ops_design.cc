// Eval ops of the design core (docs/cli.md, `imsmc eval`): zoh, care, dare, design, and the
// record printed by `imsmc design`. Everything runs at MpDyn with the `--digits` precision in
// force. Reference-layer errors name bare fields ("B", "Q"); here they get the request path.
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/riccati.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

using Scalar = reference::MpDyn;

/// Runs f, re-throwing its InputError with the field prefixed by `path`.
template <typename F>
auto with_path(const std::string& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    if (path.empty()) throw;
    throw InputError(e.code(), join_path(path, e.field()), e.message());
  }
}

Json scalar_pair(const Scalar& re, const Scalar& im) {
  return Json{{"re", write_scalar(re)}, {"im", write_scalar(im)}};
}

Json design_json(const reference::ContinuousSectorDesign<Scalar>& d) {
  Json out = Json::object();
  out["law"] = "pr_sector_continuous";
  out["P"] = write_matrix(d.P);
  out["S"] = write_vector(d.S);
  out["SB"] = write_scalar(d.SB);
  out["Delta"] = write_matrix(d.Delta);
  out["R"] = write_matrix(d.R);
  out["K0"] = write_scalar(d.K0);
  out["K_min"] = write_scalar(d.K_min);
  out["K_ok"] = d.K_ok;
  out["riccati_residual"] = write_scalar(d.riccati_residual);
  return out;
}

Json design_json(const reference::DiscreteSectorDesign<Scalar>& d) {
  Json out = Json::object();
  out["law"] = "pr_sector_discrete";
  out["Phi"] = write_matrix(d.Phi);
  out["Gamma"] = write_matrix(d.Gamma);
  out["P"] = write_matrix(d.P);
  out["S"] = write_vector(d.S);
  out["SGamma"] = write_scalar(d.SGamma);
  out["Delta"] = write_matrix(d.Delta);
  out["R"] = write_matrix(d.R);
  out["riccati_residual"] = write_scalar(d.riccati_residual);
  return out;
}

// Paper 2: constants of [P2 (1)], [P2 (5)-(8)] and the observer's error dynamics ([P2 (16)-(19)]):
// characteristic polynomial (19) z^2 + a1 z + a2 with a1 = l1 - 1, a2 = -l1 - (T/J) l2.
Json design_json(const BlockControlDesign& d) {
  using std::abs;
  using std::sqrt;
  const reference::BlockControlSpec<Scalar>& spec = d.spec;
  const reference::Paper2Constants<Scalar>& c = d.constants;
  Json out = Json::object();
  out["law"] = "block_control";
  out["constants"] = Json{{"sigma", write_scalar(c.sigma)}, {"alpha", write_scalar(c.alpha)},
                          {"beta", write_scalar(c.beta)},   {"gamma", write_scalar(c.gamma)},
                          {"mu", write_scalar(c.mu)},       {"a", write_scalar(c.a)},
                          {"c1", write_scalar(c.c1)},       {"c2", write_scalar(c.c2)}};
  const Scalar a1 = spec.l1 - Scalar(1);
  const Scalar a2 = -spec.l1 - spec.T_s / spec.motor.J * spec.l2;
  const Scalar discriminant = a1 * a1 - Scalar(4) * a2;
  Json eigenvalues = Json::array();
  if (discriminant >= 0) {
    // Real roots without cancellation: q = -(a1 + sign(a1) sqrt(D)) / 2, roots q and a2 / q.
    const Scalar root = sqrt(discriminant);
    const Scalar q = -(a1 + (a1 >= 0 ? root : Scalar(-root))) / Scalar(2);
    Scalar z1 = q;
    Scalar z2 = (q == 0) ? Scalar(0) : Scalar(a2 / q);
    if (z1 < z2) std::swap(z1, z2);
    eigenvalues.push_back(scalar_pair(z1, Scalar(0)));
    eigenvalues.push_back(scalar_pair(z2, Scalar(0)));
  } else {
    const Scalar re = -a1 / Scalar(2);
    const Scalar im = sqrt(-discriminant) / Scalar(2);
    eigenvalues.push_back(scalar_pair(re, im));
    eigenvalues.push_back(scalar_pair(re, Scalar(-im)));
  }
  // Jury conditions for z^2 + a1 z + a2 ([P2 (16)-(19)]): |a2| < 1, 1 + a1 + a2 > 0, 1 - a1 + a2 > 0.
  const bool jury_ok = abs(a2) < 1 && Scalar(1) + a1 + a2 > 0 && Scalar(1) - a1 + a2 > 0;
  out["observer"] = Json{{"eigenvalues", eigenvalues},
                         {"jury_ok", jury_ok},
                         {"flux_contraction", write_scalar(c.a)},
                         {"im_eigenvalue", write_scalar(Scalar(Scalar(1) - spec.g))}};
  return out;
}

}  // namespace

Json design_record(const LawDesign& design) {
  return std::visit([](const auto& d) { return design_json(d); }, design);
}

Json design_record(const Json& spec, const std::string& path) {
  // Validates the spec (exact decimals, named fields) before anything is computed.
  const LawSpec any = read_spec<Scalar>(spec, path);
  return design_record(with_path(path, [&] { return design_law(any); }));
}

void register_design_ops(EvalRegistry& registry) {
  registry["zoh"] = [](const Json& request) {
    const auto A = read_matrix<Scalar>(require(request, "A"), "A");
    const auto B = read_matrix<Scalar>(require(request, "B"), "B");
    const auto Ts = read_scalar<Scalar>(require(request, "Ts"), "Ts");
    const auto z = reference::zoh(A, B, Ts);
    return Json{{"Phi", write_matrix(z.Phi)}, {"Gamma", write_matrix(z.Gamma)}};
  };
  registry["care"] = [](const Json& request) {
    const auto A = read_matrix<Scalar>(require(request, "A"), "A");
    const auto B = read_matrix<Scalar>(require(request, "B"), "B");
    const auto Q = read_matrix<Scalar>(require(request, "Q"), "Q");
    const auto s = reference::care(A, B, Q);
    return Json{{"P", write_matrix(s.P)}, {"residual", write_scalar(s.residual)}};
  };
  registry["dare"] = [](const Json& request) {
    const auto Phi = read_matrix<Scalar>(require(request, "Phi"), "Phi");
    const auto Gamma = read_matrix<Scalar>(require(request, "Gamma"), "Gamma");
    const auto Q = read_matrix<Scalar>(require(request, "Q"), "Q");
    const auto s = reference::dare(Phi, Gamma, Q);
    return Json{{"P", write_matrix(s.P)}, {"residual", write_scalar(s.residual)}};
  };
  registry["design"] = [](const Json& request) {
    return design_record(require(request, "spec"), "spec");
  };
}

}  // namespace imsmc::oracle
