// Test helpers of the laws area: the independent reference vectors
// (tests/data/reference-vectors.jsonl, a 60-digit mpmath transcription of docs/equations.md made
// outside the project, 2026-12-12) as requests/expectations, paper-1 design records built from
// their 45-digit design values, and a field-by-field comparison of eval results.
#ifndef IMSMC_TESTS_LAWS_LAW_VECTORS_HPP
#define IMSMC_TESTS_LAWS_LAW_VECTORS_HPP

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/design_records.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/observers.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/test_data.hpp"

namespace imsmc::test::laws {

using oracle::Json;

struct VectorLine {
  Json request;
  Json expected;
  std::string tolerance;  ///< relative, max-norm per field
  int line_number = 0;    ///< 1-based line in the file (for messages)
};

/// Every vector whose request.op equals `op` (tests/support/test_data.hpp reads the file).
inline std::vector<VectorLine> load_vectors(const std::string& op) {
  std::vector<VectorLine> out;
  for (const DataLine& line : reference_vector_lines()) {
    const Json j = oracle::parse_json_exact(line.text);
    if (j.at("request").at("op") != op) continue;
    out.push_back({j.at("request"), j.at("expected"), j.at("tolerance").get<std::string>(), line.number});
  }
  if (out.empty()) throw std::runtime_error("no reference vector with op " + op);
  return out;
}

/// The paper-1 design vector for `law` whose spec.Q[1][1] equals q11 ("100" or "0.1").
inline VectorLine design_vector(const std::string& law, const std::string& q11) {
  for (auto& v : load_vectors("design")) {
    const Json& spec = v.request.at("spec");
    if (spec.at("law") == law && spec.at("Q")[1][1] == q11) return v;
  }
  ADD_FAILURE() << "no design vector for " << law << " with Q[1][1] = " << q11;
  return {};
}

/// The parts both design records share: P and S as given, Delta = r Q and R = (1 - r) Q
/// ([P1 (30)], [P1 (47)]) from the record's spec (read first).
template <typename Design>
void read_lyapunov_and_weights(Design& d, const VectorLine& v) {
  using T = typename decltype(d.P)::Scalar;
  d.P = oracle::read_matrix<T>(v.expected.at("P"), "P");
  d.S = oracle::read_vector<T>(v.expected.at("S"), "S").transpose();
  d.Delta = d.spec.r * d.spec.Q;
  d.R = (T(1) - d.spec.r) * d.spec.Q;
}

/// Continuous design record from a design vector: P, S, SB, K0, K_min, K_ok as given (45 digits),
/// Delta = r Q and R = (1 - r) Q per [P1 (30)]; riccati_residual left 0 (not given).
template <typename T>
reference::ContinuousSectorDesign<T> continuous_design_from(const VectorLine& v) {
  reference::ContinuousSectorDesign<T> d;
  d.spec = oracle::read_continuous_sector_spec<T>(v.request.at("spec"), "spec");
  read_lyapunov_and_weights(d, v);
  d.SB = oracle::read_scalar<T>(v.expected.at("SB"), "SB");
  d.K0 = oracle::read_scalar<T>(v.expected.at("K0"), "K0");
  d.K_min = oracle::read_scalar<T>(v.expected.at("K_min"), "K_min");
  d.K_ok = v.expected.at("K_ok").get<bool>();
  d.riccati_residual = T(0);
  return d;
}

/// Discrete design record from a design vector: Phi, Gamma, P, S, SGamma as given,
/// Delta = r Q_d, R = (1 - r) Q_d ([P1 (47)]).
template <typename T>
reference::DiscreteSectorDesign<T> discrete_design_from(const VectorLine& v) {
  reference::DiscreteSectorDesign<T> d;
  d.spec = oracle::read_discrete_sector_spec<T>(v.request.at("spec"), "spec");
  d.Phi = oracle::read_matrix<T>(v.expected.at("Phi"), "Phi");
  d.Gamma = oracle::read_matrix<T>(v.expected.at("Gamma"), "Gamma");
  read_lyapunov_and_weights(d, v);
  d.SGamma = oracle::read_scalar<T>(v.expected.at("SGamma"), "SGamma");
  d.riccati_residual = T(0);
  return d;
}

/// The outputs of a discrete PR-sector step as the `pr_sector_discrete.step` op writes them.
template <typename Step>
Json pr_sector_discrete_outputs(const Step& step) {
  return Json{{"u", oracle::write_scalar(step.u)},
              {"s", oracle::write_scalar(step.s)},
              {"delta", oracle::write_scalar(step.delta)},
              {"in_sector", step.in_sector}};
}

/// The outputs of a continuous PR-sector step as the `pr_sector_continuous.step` op writes them.
template <typename Step>
Json pr_sector_continuous_outputs(const Step& step) {
  return Json{{"u", oracle::write_scalar(step.u)},
              {"sigma", step.sigma},
              {"s", oracle::write_scalar(step.s)},
              {"delta", oracle::write_scalar(step.delta)},
              {"region", reference::sector_region_name(step.region)}};
}

/// A `block_control.step` vector's request read at scalar T: the spec, the state and the
/// reference sequences ([P2 steps]).
template <typename T>
struct BlockControlRequest {
  reference::BlockControlSpec<T> spec;
  reference::BlockControlInput<T> in;
  reference::BlockControlRefs<T> refs;
};

template <typename T>
BlockControlRequest<T> read_block_control_request(const Json& request) {
  BlockControlRequest<T> r{oracle::read_block_control_spec<T>(request.at("spec"), "spec"), {}, {}};
  const Json& x = request.at("x");
  auto read = [](const Json& j, const std::string& field) { return oracle::read_scalar<T>(j, field); };
  r.in.omega = read(x.at("omega"), "x.omega");
  r.in.psi = reference::AlphaBetaVec<T>(read(x.at("psi_alpha"), "x.psi_alpha"), read(x.at("psi_beta"), "x.psi_beta"));
  r.in.i = reference::AlphaBetaVec<T>(read(x.at("i_alpha"), "x.i_alpha"), read(x.at("i_beta"), "x.i_beta"));
  r.in.TL = read(request.at("TL"), "TL");
  r.in.Im_hat = read(request.at("Im_hat"), "Im_hat");
  for (std::size_t k = 0; k < 3; ++k) {
    r.refs.omega_r[k] = read(request.at("refs").at("omega_r")[k], "refs.omega_r");
    r.refs.psi_r[k] = read(request.at("refs").at("psi_r")[k], "refs.psi_r");
  }
  return r;
}

/// The outputs of a block-control step as the `block_control.step` op writes them.
template <typename T>
Json block_control_outputs(const reference::BlockControlStep<T>& step) {
  return Json{{"u", oracle::write_vector(step.u)},
              {"u_eq", oracle::write_vector(step.u_eq)},
              {"saturated", step.saturated},
              {"Im_hat_next", oracle::write_scalar(step.Im_hat_next)},
              {"S", oracle::write_vector(step.S)}};
}

/// A `flux_load_observer.step` vector stepped through the reference at scalar T ([P2 (15)]),
/// its outputs as the op writes them.
template <typename T>
Json flux_load_observer_outputs(const Json& request) {
  const auto spec = oracle::read_block_control_spec<T>(request.at("spec"), "spec");
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const auto i = oracle::read_vector<T>(request.at("i"), "i");
  const auto psi_hat = oracle::read_vector<T>(request.at("psi_hat"), "psi_hat");
  const reference::FluxLoadEstimate<T> est{oracle::read_scalar<T>(request.at("omega_hat"), "omega_hat"),
                                           oracle::read_scalar<T>(request.at("TL_hat"), "TL_hat"),
                                           reference::AlphaBetaVec<T>(psi_hat(0), psi_hat(1))};
  const auto next = reference::flux_load_observer_step(spec, c, oracle::read_scalar<T>(request.at("omega"), "omega"),
                                                       reference::AlphaBetaVec<T>(i(0), i(1)), est);
  return Json{{"omega_hat", oracle::write_scalar(next.omega_hat)},
              {"TL_hat", oracle::write_scalar(next.TL_hat)},
              {"psi_hat", oracle::write_vector(next.psi_hat)}};
}

/// Compares `actual` with `expected` field by field: numbers (decimal strings) by max-norm
/// relative error per field at `tol` (the vector's stated tolerance), booleans, integers and
/// strings exactly. Nested objects (motor states) are compared per member.
/// Numbers are read at MpDyn with the precision in force (callers hold ScopedDigits(50)).
inline void flatten_numbers(const Json& j, std::vector<reference::MpDyn>& out, const std::string& field) {
  if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) flatten_numbers(j[k], out, field + "[" + std::to_string(k) + "]");
  } else {
    out.push_back(oracle::read_scalar<reference::MpDyn>(j, field));
  }
}

inline void expect_fields_match(const Json& actual, const Json& expected, const std::string& tol_text,
                                const std::string& where) {
  using reference::MpDyn;
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    const std::string field = where + "." + it.key();
    if (!actual.contains(it.key())) {
      ADD_FAILURE() << field << " missing in " << actual.dump();
      continue;
    }
    const Json& a = actual.at(it.key());
    const Json& e = it.value();
    if (e.is_object()) {
      expect_fields_match(a, e, tol_text, field);
    } else if (e.is_boolean() || e.is_number_integer() ||
               (e.is_string() && (e == "inner" || e == "outer" || e == "outside"))) {
      EXPECT_EQ(a, e) << field << " (exact)";
    } else {
      std::vector<MpDyn> av, ev;
      flatten_numbers(a, av, field);
      flatten_numbers(e, ev, field);
      ASSERT_EQ(av.size(), ev.size()) << field;
      MpDyn diff = 0, scale = 0;
      for (std::size_t k = 0; k < av.size(); ++k) {
        using std::abs;
        using std::max;
        diff = max(diff, MpDyn(abs(av[k] - ev[k])));
        scale = max(scale, max(MpDyn(abs(av[k])), MpDyn(abs(ev[k]))));
      }
      const MpDyn tol = reference::parse_scalar<MpDyn>(tol_text);
      // Max-norm relative error; an all-zero field must match exactly (scale 0 -> diff 0).
      EXPECT_TRUE(scale == 0 ? diff == 0 : diff / scale <= tol)
          << field << ": max-norm relative error " << reference::to_decimal(MpDyn(scale == 0 ? diff : diff / scale), 4)
          << " > " << tol_text << "\n  actual   " << a.dump() << "\n  expected " << e.dump();
    }
  }
}

}  // namespace imsmc::test::laws

#endif  // IMSMC_TESTS_LAWS_LAW_VECTORS_HPP
