// Proof obligations for deployed designs; see obligations.hpp and proofs/docs/*.md.
// Every verdict comes from the kernel (kernel.hpp); search.hpp only proposes witnesses.
#include "imsmc/proofs/obligations.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/search.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::proofs {

std::string to_string(Status status) {
  switch (status) {
    case Status::kProved:
      return "proved";
    case Status::kRefuted:
      return "refuted";
    case Status::kUnknown:
      break;
  }
  return "unknown";
}

nlohmann::json to_json(const ObligationResult& r) {
  return {{"id", r.id},
          {"claim", r.claim},
          {"equation", r.equation},
          {"status", to_string(r.status)},
          {"witness", r.witness}};
}

bool all_proved(const std::vector<ObligationResult>& results) {
  for (const auto& r : results)
    if (r.status != Status::kProved) return false;
  return true;
}

nlohmann::json json_exact(const Rational& value) { return to_string(value); }

nlohmann::json json_exact(const Vector& value) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rational& v : value) out.push_back(to_string(v));
  return out;
}

nlohmann::json json_exact(const Matrix& value) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < value.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t j = 0; j < value.cols(); ++j) row.push_back(to_string(value(i, j)));
    out.push_back(row);
  }
  return out;
}

namespace {

ObligationResult make(std::string id, std::string claim, std::string equation) {
  ObligationResult r;
  r.id = std::move(id);
  r.claim = std::move(claim);
  r.equation = std::move(equation);
  return r;
}

nlohmann::json approx(const Rational& v) { return to_decimal(v, 17); }

Matrix symmetric_part(const Matrix& M) { return Rational(1, 2) * (M + M.transpose()); }

Rational pow2(int e) {
  return e >= 0 ? Rational(BigInt(1) << e) : Rational(1) / Rational(BigInt(1) << -e);
}

// floor / ceil of v on the grid 2^-bits: short exact bounds for reports.
Rational round_to_grid(const Rational& v, int bits, bool up) {
  const Rational scaled = v * pow2(bits);
  BigInt q = boost::multiprecision::numerator(scaled) / boost::multiprecision::denominator(scaled);
  // Integer division truncates toward zero; fix up to floor, then to ceil when asked.
  if (Rational(q) > scaled) q -= 1;
  if (up && Rational(q) < scaled) q += 1;
  return Rational(q) * pow2(-bits);
}

// An open-interval claim lo < value < hi (either bound optional).
ObligationResult prove_in_interval(std::string id, std::string claim, std::string equation,
                                   const std::string& name, const Rational& value,
                                   const std::optional<Rational>& lo,
                                   const std::optional<Rational>& hi) {
  ObligationResult r = make(std::move(id), std::move(claim), std::move(equation));
  r.witness[name] = json_exact(value);
  r.witness[name + "_approx"] = approx(value);
  nlohmann::json violated = nlohmann::json::array();
  if (lo && !(value > *lo)) violated.push_back(name + " > " + to_string(*lo) + " fails");
  if (hi && !(value < *hi)) violated.push_back(name + " < " + to_string(*hi) + " fails");
  r.status = violated.empty() ? Status::kProved : Status::kRefuted;
  if (!violated.empty()) r.witness["violated"] = violated;
  return r;
}

nlohmann::json pivots_json(const DefinitenessCheck& c) { return json_exact(c.factor.d); }

void require_shape(const Matrix& M, std::size_t rows, std::size_t cols, const std::string& field) {
  if (M.rows() != rows || M.cols() != cols) {
    throw InputError("dimension_mismatch", field,
                     "expected " + std::to_string(rows) + " x " + std::to_string(cols) + ", got " +
                         std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  }
}

void require_margin(const Rational& eps) {
  if (eps < 0 || eps >= 1) throw InputError("out_of_range", "eps", "the margin needs 0 <= eps < 1");
}

std::string roots_text(const Rational& a1, const Rational& a2) {
  // Informational only: roots of z^2 + a1 z + a2 in double.
  const double b = to_double(a1), c = to_double(a2);
  const std::complex<double> disc = std::sqrt(std::complex<double>(b * b - 4 * c, 0));
  const std::complex<double> z1 = (-b + disc) / 2.0, z2 = (-b - disc) / 2.0;
  auto fmt = [](std::complex<double> z) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%.9g%+.9gi", z.real(), z.imag());
    return std::string(buf);
  };
  return fmt(z1) + ", " + fmt(z2);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Paper 2

Enclosure exp_neg_enclosure(const Rational& x) {
  if (x < 0) throw InputError("out_of_range", "x", "exp_neg_enclosure needs x >= 0");
  if (x == 0) return {Rational(1), Rational(1)};
  Rational taylor = 1;  // E_N(x)
  Rational term = 1;    // x^N / N!
  Rational tail = x;    // t = x^(N+1) / (N+1)!
  for (int N = 1; N <= 200; ++N) {
    term *= x / N;
    taylor += term;
    tail = term * x / (N + 1);
    if (tail < pow2(-120)) break;
  }
  Enclosure e;
  e.upper = 1 / taylor;                                   // exp(x) >= E_N(x)
  e.lower = tail < 1 ? (1 - tail) / taylor : Rational(0);  // exp(x) (1 - t) <= E_N(x)
  // Short outward roundings on a 2^-96 grid keep the bounds rigorous and readable.
  e.lower = round_to_grid(e.lower, 96, false);
  e.upper = round_to_grid(e.upper, 96, true);
  return e;
}

ObligationResult prove_observer_jury(const Rational& l1, const Rational& l2,
                                     const Rational& T_over_J) {
  ObligationResult r = make(
      "observer.jury_19",
      "P(z) = z^2 + (l1 - 1) z - l1 - (T/J) l2 has both roots in |z| < 1 (Jury: |a2| < 1, "
      "P(1) = 1 + a1 + a2 > 0, P(-1) = 1 - a1 + a2 > 0 with a1 = l1 - 1, a2 = -l1 - (T/J) l2)",
      "paper 2 eqs. (18)-(19) (printed 'a1 < 1' reads |a2| < 1); [P2 (16)-(19)]");
  const Rational a1 = l1 - 1;
  const Rational a2 = -l1 - T_over_J * l2;
  const Jury2Check j = check_jury_degree2(a1, a2);
  // Self-consistency of the kernel: the general Schur-Cohn reduction must agree.
  if (j.stable() != check_schur_stable({a2, a1, Rational(1)}).stable)
    throw std::logic_error("proof kernel: Jury conditions disagree with Schur-Cohn reduction");
  r.witness = {{"l1", json_exact(l1)},
               {"l2", json_exact(l2)},
               {"T_over_J", json_exact(T_over_J)},
               {"a1", json_exact(a1)},
               {"a2", json_exact(a2)},
               {"P_at_1", json_exact(j.P_at_1)},
               {"P_at_minus_1", json_exact(j.P_at_minus_1)},
               {"conditions",
                {{"|a2| < 1", j.abs_a2_below_1},
                 {"P(1) > 0", j.P_at_1_positive},
                 {"P(-1) > 0", j.P_at_minus_1_positive}}},
               {"roots_approx", roots_text(a1, a2)}};
  nlohmann::json violated = nlohmann::json::array();
  if (!j.abs_a2_below_1) violated.push_back("|a2| < 1");
  if (!j.P_at_1_positive) violated.push_back("P(1) > 0 (with T/J > 0: l2 < 0)");
  if (!j.P_at_minus_1_positive) violated.push_back("P(-1) > 0");
  if (!violated.empty()) r.witness["violated"] = violated;
  r.status = j.stable() ? Status::kProved : Status::kRefuted;
  return r;
}

std::vector<ObligationResult> prove_block_control(const BlockControlCertificateInput& in) {
  std::vector<ObligationResult> out;
  const std::string eq_k = "paper 2 eq. (9) (printed k_i > 0 is insufficient); [P2 (9)]";
  out.push_back(prove_in_interval("block_control.k1_range",
                                  "0 < k1 < 1, so z1_{k+1} = k1 z1_k (speed error) contracts",
                                  eq_k, "k1", in.k1, Rational(0), Rational(1)));
  out.push_back(prove_in_interval("block_control.k2_range",
                                  "0 < k2 < 1, so z2_{k+1} = k2 z2_k (flux error) contracts",
                                  eq_k, "k2", in.k2, Rational(0), Rational(1)));
  out.push_back(prove_in_interval("block_control.u0_positive",
                                  "u0 > 0 (the bound of the saturated control)",
                                  "paper 2 eq. (12); [P2 (12)]", "u0", in.u0,
                                  Rational(0), std::nullopt));
  out.push_back(prove_in_interval(
      "observer.g_range",
      "0 < g < 2, so the current-magnitude observer error e_{k+1} = (1 - g) e_k contracts",
      "paper 2 sec. 3.1 (Im observer); [P2 Im observer]", "g", in.g, Rational(0), Rational(2)));

  ObligationResult a = make(
      "observer.flux_contraction",
      "a = exp(-alpha T) < 1, so the flux-observer error |e_{k+1}| = a |e_k| contracts"
      " (and |a_deployed| < 1 for the stored coefficient)",
      "paper 2 eq. (17); [P2 (16)-(19)]");
  a.witness["alpha_T"] = json_exact(in.alpha_T);
  bool ok = in.alpha_T > 0;
  if (!ok) {
    a.witness["violated"] = "alpha T > 0 fails, so exp(-alpha T) >= 1";
  } else {
    const Enclosure e = exp_neg_enclosure(in.alpha_T);
    ok = e.upper < 1;
    a.witness["a_lower"] = json_exact(e.lower);
    a.witness["a_upper"] = json_exact(e.upper);
    a.witness["a_upper_approx"] = approx(e.upper);
    if (in.a) {
      a.witness["a_deployed"] = json_exact(*in.a);
      a.witness["a_deployed_approx"] = approx(*in.a);
      // How far the stored value can be from the true a (for the report; not an obligation).
      const Rational below = abs(*in.a - e.lower), above = abs(e.upper - *in.a);
      const Rational gap = below > above ? below : above;
      a.witness["a_deployed_gap_bound"] = json_exact(gap);
      a.witness["a_deployed_gap_bound_approx"] = approx(gap);
      if (!(abs(*in.a) < 1)) {
        ok = false;
        a.witness["violated"] = "|a_deployed| < 1 fails";
      }
    }
  }
  a.status = ok ? Status::kProved : Status::kRefuted;
  out.push_back(std::move(a));
  out.push_back(prove_observer_jury(in.l1, in.l2, in.T_over_J));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Paper 1: generic matrix obligations

ObligationResult prove_positive_definite(const std::string& id, const std::string& name,
                                         const std::string& equation, const Matrix& M) {
  ObligationResult r = make(id, name + " > 0 (x^T " + name + " x > 0 for every x != 0)", equation);
  const Matrix Ms = symmetric_part(M);
  if (!(Ms == M)) r.witness["symmetrized"] = true;  // x^T M x only sees the symmetric part
  const DefinitenessCheck c = check_positive_definite(Ms, name);
  if (c.holds) {
    r.status = Status::kProved;
    r.witness["ldlt_pivots"] = pivots_json(c);
  } else {
    r.status = Status::kRefuted;
    r.witness["x"] = json_exact(c.witness);
    r.witness["xT_M_x"] = json_exact(c.witness_value);
  }
  return r;
}

ObligationResult prove_positive_semidefinite(const std::string& id, const std::string& name,
                                             const std::string& equation, const Matrix& M) {
  ObligationResult r = make(id, name + " >= 0 (x^T " + name + " x >= 0 for every x)", equation);
  const Matrix Ms = symmetric_part(M);
  if (!(Ms == M)) r.witness["symmetrized"] = true;
  const DefinitenessCheck c = check_positive_semidefinite(Ms, name);
  if (c.holds) {
    r.status = Status::kProved;
    r.witness["ldlt_pivots"] = pivots_json(c);
    r.witness["ldlt_order"] = c.factor.order;
  } else {
    r.status = Status::kRefuted;
    r.witness["x"] = json_exact(c.witness);
    r.witness["xT_M_x"] = json_exact(c.witness_value);
  }
  return r;
}

ObligationResult prove_sector_matrix(const std::string& id, const std::string& equation,
                                     const Matrix& Delta) {
  ObligationResult r = prove_positive_semidefinite(id, "Delta", equation, Delta);
  r.claim = "Delta >= 0 and Delta != 0 (the sector |s| <= sqrt(x^T Delta x) is not degenerate)";
  if (r.status == Status::kProved && Delta.is_zero()) {
    r.status = Status::kRefuted;
    r.witness["violated"] = "Delta != 0 fails (Delta = 0)";
  }
  return r;
}

namespace {

// "for every x with x^T H x <= 0: x^T M x <= 0": an S-lemma multiplier checked by the kernel, or
// a state checked exactly, or unknown. `r` arrives with id/claim/equation set.
ObligationResult prove_cone_claim(ObligationResult r, const Matrix& M, const Matrix& H,
                                  const std::string& certificate_text) {
  for (const Rational& tau : search::propose_multipliers(M, H)) {
    const DefinitenessCheck c = check_cone_certificate(M, H, tau);
    if (c.holds) {
      r.status = Status::kProved;
      r.witness["tau"] = json_exact(tau);
      r.witness["tau_approx"] = approx(tau);
      r.witness["certificate"] = certificate_text;
      r.witness["ldlt_pivots_of_negative"] = pivots_json(c);
      return r;
    }
  }
  for (const Vector& x : search::propose_cone_counterexamples(M, H)) {
    const Rational value = quadratic_form(M, x);
    if (quadratic_form(H, x) <= 0 && value > 0) {
      r.status = Status::kRefuted;
      r.witness["x"] = json_exact(x);
      r.witness["xT_H_x"] = json_exact(quadratic_form(H, x));
      r.witness["xT_M_x"] = json_exact(value);
      r.witness["xT_M_x_approx"] = approx(value);
      return r;
    }
  }
  r.status = Status::kUnknown;
  r.witness["reason"] = "no multiplier tau passed the exact check and no counterexample was found";
  return r;
}

}  // namespace

ObligationResult prove_sector_decrease(const std::string& id, const std::string& claim,
                                       const std::string& equation, const Matrix& D,
                                       const Matrix& S, const Matrix& Delta, const Matrix& R,
                                       const Rational& eps) {
  require_margin(eps);
  ObligationResult r = make(id, claim, equation);
  r.witness["eps"] = json_exact(eps);
  const Matrix Ds = symmetric_part(Delta);
  const Matrix M = symmetric_part(D) + (1 - eps) * symmetric_part(R);
  r = prove_cone_claim(std::move(r), M, cone_matrix(S, Ds),
                       "M - tau H <= 0 with M = D + (1 - eps) R, H = S^T S - Delta "
                       "(exact LDL^T of its negative)");
  if (r.status == Status::kRefuted) {
    // Re-check in the sector's own terms: (S x)^2 <= x^T Delta x and x^T M x > 0.
    const Vector x = [&] {
      Vector v;
      for (const auto& e : r.witness["x"]) v.push_back(exact_text(e.get<std::string>()));
      return v;
    }();
    if (!is_cone_counterexample(M, S, Ds, x))
      throw std::logic_error("proof kernel: sector counterexample does not re-check");
    r.witness["s"] = json_exact((S * x)[0]);
    r.witness["xT_Delta_x"] = json_exact(quadratic_form(Ds, x));
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Paper 1, continuous sector

namespace {

void validate(const ContinuousSectorCertificateInput& in) {
  const std::size_t n = in.A.rows();
  if (n == 0) throw InputError("dimension_mismatch", "A", "empty plant matrix");
  require_shape(in.A, n, n, "A");
  require_shape(in.B, n, 1, "B");
  require_shape(in.Q, n, n, "Q");
  require_shape(in.P, n, n, "P");
  require_shape(in.S, 1, n, "S");
  require_shape(in.Delta, n, n, "Delta");
  require_shape(in.R, n, n, "R");
  require_margin(in.eps);
  if (!(in.r > 0 && in.r < 1)) throw InputError("out_of_range", "r", "needs 0 < r < 1");
  if (!(in.alpha > 0 && in.alpha < 1))
    throw InputError("out_of_range", "alpha", "needs 0 < alpha < 1");
}

// A state outside the inner sector, (S x)^2 > alpha^2 x^T Delta x, where the closed-loop
// derivative of L = x^T P x under (39) with sigma = 1 is positive:
//   dL/dt = x^T G x,  G = A^T P + P A - (1/SB) [P B (S A + K S) + (S A + K S)^T B^T P].
std::optional<nlohmann::json> find_increase_direction(const ContinuousSectorCertificateInput& in,
                                                      const Rational& SB) {
  if (SB == 0) return std::nullopt;
  const Matrix F = in.S * in.A + in.K * in.S;  // 1 x n: u = -(1/SB) F x
  const Matrix PB = in.P * in.B;
  const Matrix G = symmetric_part(in.A.transpose() * in.P + in.P * in.A -
                                  (1 / SB) * (PB * F + F.transpose() * PB.transpose()));
  const Matrix H = in.alpha * in.alpha * symmetric_part(in.Delta) - in.S.transpose() * in.S;
  for (const Vector& x : search::propose_cone_counterexamples(G, H)) {
    const Rational h = quadratic_form(H, x), v = quadratic_form(G, x);
    if (h < 0 && v > 0) {  // strictly outside S_i, strictly increasing L: checked exactly
      return nlohmann::json{{"x", json_exact(x)},
                            {"s", json_exact((in.S * x)[0])},
                            {"alpha2_xT_Delta_x", json_exact(quadratic_form(
                                                      in.alpha * in.alpha * in.Delta, x))},
                            {"dL_dt", json_exact(v)},
                            {"dL_dt_approx", approx(v)},
                            {"meaning", "x is outside the inner sector (sigma = 1 applies) and "
                                        "dL/dt = x^T G x > 0 there under law (39)"}};
    }
  }
  return std::nullopt;
}

}  // namespace

namespace {

struct ConeForms {
  Matrix M, H;  // claim: x^T H x <= 0  =>  x^T M x <= 0
};

ConeForms continuous_sector_forms(const ContinuousSectorCertificateInput& in) {
  return {symmetric_part(in.A.transpose() * in.P + in.P * in.A) + (1 - in.eps) * symmetric_part(in.R),
          cone_matrix(in.S, symmetric_part(in.Delta))};
}

Rational deployed_SB(const ContinuousSectorCertificateInput& in) {
  return in.SB ? *in.SB : (in.S * in.B)(0, 0);
}

// @pre a stored G, or SB != 0.
ConeForms active_forms(const ContinuousSectorCertificateInput& in, Matrix& G) {
  G = in.G ? *in.G : (1 / deployed_SB(in)) * (in.S * in.A + in.K * in.S);
  require_shape(G, 1, in.A.rows(), "G");
  const Matrix PB = in.P * in.B;
  return {symmetric_part(in.A.transpose() * in.P + in.P * in.A - PB * G -
                         G.transpose() * PB.transpose()) +
              in.eps * symmetric_part(in.R),
          in.alpha * in.alpha * symmetric_part(in.Delta) - in.S.transpose() * in.S};
}

struct GainForms {
  Rational SB;
  Matrix W, N;  // (40): K0 W + N > 0
};

GainForms gain_forms(const ContinuousSectorCertificateInput& in) {
  const Matrix StS = in.S.transpose() * in.S;
  return {deployed_SB(in), 2 * in.alpha * in.alpha * in.r * symmetric_part(in.Q),
          StS * in.A + in.A.transpose() * StS};
}

}  // namespace

ObligationResult prove_gain_hypothesis(const ContinuousSectorCertificateInput& in) {
  validate(in);
  ObligationResult r = make(
      "pr_continuous.gain_hypothesis",
      "K > max(SB/2, K0) for some K0 > 0 with 2 K0 alpha^2 r Q + S^T S A + A^T S^T S > 0",
      "paper 1 eqs. (39)-(40) (printed 'K > max{2/2, K0}'); [P1 (40)]");
  const GainForms forms = gain_forms(in);
  const Rational& SB = forms.SB;
  const Matrix& N = forms.N;
  const Matrix& W = forms.W;  // K0 multiplies W
  r.witness["K"] = json_exact(in.K);
  r.witness["SB"] = json_exact(SB);
  r.witness["SB_half_approx"] = approx(SB / 2);
  nlohmann::json violated = nlohmann::json::array();
  const bool above_half_SB = in.K > SB / 2;
  if (!above_half_SB) violated.push_back("K > SB/2 fails: K = " + to_decimal(in.K, 10) +
                                         " <= SB/2 = " + to_decimal(SB / 2, 10));

  // (40) at K0 = K: if it fails, it fails for every K0 <= K (W >= 0), which refutes.
  const bool Q_psd = check_positive_semidefinite(symmetric_part(in.Q), "Q").holds;
  const DefinitenessCheck at_K = check_positive_definite(in.K * W + N, "K W + N");
  std::optional<Rational> K0;
  if (!at_K.holds && Q_psd) {
    violated.push_back("no K0 <= K satisfies (40)");
    r.witness["inequality_40_at_K0_equal_K"] = {{"x", json_exact(at_K.witness)},
                                               {"xT_(2 K alpha^2 r Q + N)_x",
                                                json_exact(at_K.witness_value)}};
  } else if (at_K.holds) {
    const long double k0_min = search::smallest_shift(N, W);
    r.witness["K0_min_approx"] = static_cast<double>(k0_min);
    std::vector<Rational> candidates;
    if (k0_min > 0) {
      const Rational above = round_to_grid(exact(static_cast<double>(k0_min * (1 + 1e-9L))), 40, true);
      candidates.push_back(above);
    }
    candidates.push_back(in.K / 2);
    candidates.push_back(in.K * (1 - pow2(-20)));
    candidates.push_back(in.K * (1 - pow2(-60)));
    for (const Rational& c : candidates) {
      if (c > 0 && c < in.K && check_positive_definite(c * W + N, "K0 W + N").holds) {
        K0 = c;
        break;
      }
    }
    if (K0) {
      r.witness["K0"] = json_exact(*K0);
      r.witness["K0_approx"] = approx(*K0);
      r.witness["K_min_approx"] = approx(SB / 2 > *K0 ? Rational(SB / 2) : *K0);
    }
  }
  if (above_half_SB && K0) {
    r.status = Status::kProved;
  } else if (!violated.empty()) {
    r.status = Status::kRefuted;
    r.witness["violated"] = violated;
    if (auto direction = find_increase_direction(in, SB))
      r.witness["counterexample_direction"] = *direction;
  } else {
    r.status = Status::kUnknown;
    r.witness["reason"] = Q_psd ? "no K0 in (0, K) passed the exact check of (40)"
                                : "Q is not positive semidefinite";
  }
  return r;
}

ObligationResult prove_active_decrease(const ContinuousSectorCertificateInput& in) {
  validate(in);
  ObligationResult r = make(
      "pr_continuous.active_decrease",
      "for every x with (S x)^2 >= alpha^2 x^T Delta x (outside the inner sector, sigma = 1): "
      "x^T (A^T P + P A - P B G - G^T B^T P) x <= -eps x^T R x, u = -G x the deployed law, "
      "eps = " + to_decimal(in.eps, 6),
      "paper 1 eq. (39) and the proof of its gain condition; [P1 (40)]");
  const Rational SB = deployed_SB(in);
  if (!in.G && SB == 0) {
    r.status = Status::kRefuted;
    r.witness["violated"] = "SB != 0 fails: the law (39) divides by SB";
    return r;
  }
  Matrix G;
  const ConeForms forms = active_forms(in, G);
  r.witness["eps"] = json_exact(in.eps);
  r.witness["G"] = json_exact(G);
  return prove_cone_claim(std::move(r), forms.M, forms.H,
                          "M - tau H <= 0 with M = A^T P + P A - P B G - G^T B^T P + eps R, "
                          "H = alpha^2 Delta - S^T S (exact LDL^T of its negative)");
}

std::vector<ObligationResult> prove_continuous_sector(const ContinuousSectorCertificateInput& in) {
  validate(in);
  std::vector<ObligationResult> out;
  out.push_back(prove_positive_definite("pr_continuous.P_positive_definite", "P",
                                        "paper 1 eq. (30) (P > 0 solves the Riccati equation); "
                                        "[P1 (30)]",
                                        in.P));
  out.push_back(prove_sector_matrix("pr_continuous.Delta_psd_nonzero",
                                    "paper 1 eqs. (35)-(36); [P1 (30)]", in.Delta));
  out.push_back(prove_positive_semidefinite("pr_continuous.R_psd", "R",
                                            "paper 1 eq. (36) (R >= 0); [P1 (30)]",
                                            in.R));
  out.push_back(prove_gain_hypothesis(in));
  out.push_back(prove_sector_decrease(
      "pr_continuous.sector_decrease",
      "for every x with (S x)^2 <= x^T Delta x:  x^T (A^T P + P A) x <= -(1 - eps) x^T R x, "
      "eps = " + to_decimal(in.eps, 6),
      "paper 1 eqs. (31)-(36); [P1 (30)]",
      in.A.transpose() * in.P + in.P * in.A, in.S, in.Delta, in.R, in.eps));
  out.push_back(prove_active_decrease(in));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Paper 1, discrete sector

namespace {

Rational frobenius_upper_bound(const Matrix& M) {
  Rational sum = 0;
  for (std::size_t i = 0; i < M.rows(); ++i)
    for (std::size_t j = 0; j < M.cols(); ++j) sum += M(i, j) * M(i, j);
  return sqrt_upper_bound(sum);
}

// Cover for ||Phi' - Phi||_2 <= rho: x^T (Phi'^T P Phi' - Phi^T P Phi) x <= c |x|^2 with
// c = 2 rho ||P Phi||_2 + rho^2 ||P||_2 <= 2 rho ||P Phi||_F + rho^2 ||P||_F.
Rational discrete_cover(const DiscreteSectorCertificateInput& in) {
  const Rational& rho = in.Phi_gap_bound;
  return 2 * rho * frobenius_upper_bound(in.P * in.Phi) + rho * rho * frobenius_upper_bound(in.P);
}

ConeForms discrete_sector_forms(const DiscreteSectorCertificateInput& in) {
  const Matrix D = in.Phi.transpose() * in.P * in.Phi - in.P +
                   discrete_cover(in) * Matrix::identity(in.Phi.rows());
  return {symmetric_part(D) + (1 - in.eps) * symmetric_part(in.R),
          cone_matrix(in.S, symmetric_part(in.Delta))};
}

}  // namespace

std::vector<ObligationResult> prove_discrete_sector(const DiscreteSectorCertificateInput& in) {
  const std::size_t n = in.Phi.rows();
  if (n == 0) throw InputError("dimension_mismatch", "Phi", "empty model matrix");
  require_shape(in.Phi, n, n, "Phi");
  require_shape(in.Gamma, n, 1, "Gamma");
  require_shape(in.P, n, n, "P");
  require_shape(in.S, 1, n, "S");
  require_shape(in.Delta, n, n, "Delta");
  require_shape(in.R, n, n, "R");
  require_margin(in.eps);
  if (in.Phi_gap_bound < 0)
    throw InputError("out_of_range", "Phi_gap_bound", "a norm bound must be >= 0");

  std::vector<ObligationResult> out;
  out.push_back(prove_positive_definite("pr_discrete.P_positive_definite", "P_d",
                                        "paper 1 eq. (47) (P_d > 0 solves the DARE); "
                                        "[P1 (47)]",
                                        in.P));
  out.push_back(prove_sector_matrix("pr_discrete.Delta_psd_nonzero",
                                    "paper 1 sec. 5.1 (Delta_d = Q_d - R_d); [P1 (47)]",
                                    in.Delta));
  out.push_back(prove_positive_semidefinite("pr_discrete.R_psd", "R_d",
                                            "paper 1 sec. 5.1; [P1 (47)]", in.R));

  ObligationResult sg = make("pr_discrete.S_Gamma_nonzero",
                             "S_d Gamma != 0 (the discrete law divides by it)",
                             "paper 1 sec. 5.2 control law; [P1 (47)]");
  const Rational SGamma = (in.S * in.Gamma)(0, 0);
  sg.witness["S_Gamma"] = json_exact(SGamma);
  sg.witness["S_Gamma_approx"] = approx(SGamma);
  sg.status = SGamma != 0 ? Status::kProved : Status::kRefuted;
  out.push_back(std::move(sg));

  const Rational rho = in.Phi_gap_bound;
  const Rational cover = discrete_cover(in);
  const Matrix D = in.Phi.transpose() * in.P * in.Phi - in.P + cover * Matrix::identity(n);
  ObligationResult dec = prove_sector_decrease(
      "pr_discrete.sector_decrease",
      "for every x with (S_d x)^2 <= x^T Delta_d x and every Phi' with ||Phi' - Phi||_2 <= rho: "
      " x^T (Phi'^T P_d Phi' - P_d) x <= -(1 - eps) x^T R_d x, eps = " + to_decimal(in.eps, 6) +
          ", rho = " + to_decimal(rho, 6),
      "paper 1 sec. 5.1 (Delta L for u = 0); [P1 (47)]", D, in.S, in.Delta, in.R,
      in.eps);
  dec.witness["rho"] = json_exact(rho);
  dec.witness["rounding_cover"] = json_exact(cover);
  dec.witness["rounding_cover_approx"] = approx(cover);
  out.push_back(std::move(dec));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Re-checking emitted obligations from their JSON with the kernel alone

namespace {

Vector vector_of(const nlohmann::json& j) {
  Vector v;
  for (const auto& e : j) v.push_back(exact_text(e.get<std::string>()));
  return v;
}

bool same_verdict(const ObligationResult& fresh, const nlohmann::json& o) {
  return o.at("status") == to_string(fresh.status) && o.at("witness") == fresh.witness;
}

bool recheck_cone(const ConeForms& f, const Rational& eps, const nlohmann::json& o) {
  const auto& w = o.at("witness");
  if (exact_text(w.at("eps").get<std::string>()) != eps) return false;
  if (o.at("status") == "proved") {
    const Rational tau = exact_text(w.at("tau").get<std::string>());
    return tau >= 0 && check_cone_certificate(f.M, f.H, tau).holds;
  }
  if (o.at("status") == "refuted") {
    const Vector x = vector_of(w.at("x"));
    return x.size() == f.M.rows() && quadratic_form(f.H, x) <= 0 && quadratic_form(f.M, x) > 0;
  }
  return false;
}

template <typename Check>
bool guarded(Check check) {
  try {
    return check();
  } catch (const std::exception&) {
    return false;  // malformed JSON, wrong dimensions, unreadable numbers: not re-checked
  }
}

}  // namespace

bool recheck(const BlockControlCertificateInput& in, const nlohmann::json& obligation) {
  return guarded([&] {
    for (const ObligationResult& fresh : prove_block_control(in))  // no search involved
      if (obligation.at("id") == fresh.id) return same_verdict(fresh, obligation);
    return false;
  });
}

bool recheck(const ContinuousSectorCertificateInput& in, const nlohmann::json& o) {
  return guarded([&] {
    validate(in);
    const std::string id = o.at("id");
    if (id == "pr_continuous.P_positive_definite")
      return same_verdict(prove_positive_definite(id, "P", "", in.P), o);
    if (id == "pr_continuous.Delta_psd_nonzero")
      return same_verdict(prove_sector_matrix(id, "", in.Delta), o);
    if (id == "pr_continuous.R_psd")
      return same_verdict(prove_positive_semidefinite(id, "R", "", in.R), o);
    if (id == "pr_continuous.sector_decrease")
      return recheck_cone(continuous_sector_forms(in), in.eps, o);
    if (id == "pr_continuous.active_decrease") {
      if (o.at("witness").contains("violated")) return !in.G && deployed_SB(in) == 0;
      Matrix G;
      return recheck_cone(active_forms(in, G), in.eps, o);
    }
    if (id == "pr_continuous.gain_hypothesis") {
      const GainForms f = gain_forms(in);
      const auto& w = o.at("witness");
      if (o.at("status") == "proved") {
        const Rational K0 = exact_text(w.at("K0").get<std::string>());
        return in.K > f.SB / 2 && K0 > 0 && K0 < in.K &&
               check_positive_definite(K0 * f.W + f.N, "K0 W + N").holds;
      }
      if (o.at("status") != "refuted") return false;
      if (!(in.K > f.SB / 2)) return true;
      if (!w.contains("inequality_40_at_K0_equal_K")) return false;
      const Vector x = vector_of(w.at("inequality_40_at_K0_equal_K").at("x"));
      return x.size() == in.A.rows() &&
             check_positive_semidefinite(symmetric_part(in.Q), "Q").holds &&
             quadratic_form(in.K * f.W + f.N, x) <= 0;
    }
    return false;
  });
}

bool recheck(const DiscreteSectorCertificateInput& in, const nlohmann::json& o) {
  return guarded([&] {
    const std::string id = o.at("id");
    if (id == "pr_discrete.sector_decrease")
      return recheck_cone(discrete_sector_forms(in), in.eps, o);
    if (id == "pr_discrete.P_positive_definite")
      return same_verdict(prove_positive_definite(id, "P_d", "", in.P), o);
    if (id == "pr_discrete.Delta_psd_nonzero")
      return same_verdict(prove_sector_matrix(id, "", in.Delta), o);
    if (id == "pr_discrete.R_psd")
      return same_verdict(prove_positive_semidefinite(id, "R_d", "", in.R), o);
    if (id == "pr_discrete.S_Gamma_nonzero")
      return o.at("status") == ((in.S * in.Gamma)(0, 0) != 0 ? "proved" : "refuted");
    return false;
  });
}

}  // namespace imsmc::proofs
