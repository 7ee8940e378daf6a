// Proof obligations of the paper-2 block control and observer designs; see obligations.hpp.
// Verdicts come from the kernel (kernel.hpp).
#include <complex>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {

using namespace detail;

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

namespace {

// Paper 2 eqs. (12)-(13), [P2 (12)]: reaching under saturation, on the model B_2 = (T/sigma) I of the deployed
// kappa = sigma/T. With d_k = f2bar - x2d_k + x2_k, B_2 u_eq = S_k + d_k, so when saturated
// S_{k+1} = (S_k + d_k)(1 - u0/||u_eq||) and ||S_{k+1}|| = ||S_k + d_k|| - u0/kappa
// <= ||S_k|| + ||d_k|| - u0/kappa < ||S_k|| whenever ||d_k|| < u0/kappa (condition (13)).
// The lemma needs u0 > 0 and kappa > 0, checked exactly; the region is sharp (witness).
ObligationResult prove_saturated_reaching(const BlockControlCertificateInput& in) {
  ObligationResult r = make(
      "block_control.saturated_reaching",
      "for every S_k, d_k in R^2 with ||u_eq|| > u0 (saturated), u_eq = (sigma/T)(S_k + d_k), "
      "u_k = u0 u_eq/||u_eq|| and ||d_k|| < u0 T/sigma (condition (13), d_k = f2bar - x2d_k + x2_k): "
      "||S_{k+1}|| < ||S_k||, S_{k+1} = S_k + d_k - (T/sigma) u_k on the model B_2 = (T/sigma) I of "
      "the deployed sigma/T; not everywhere: for ||d_k|| >= u0 T/sigma it can fail (witness)",
      "paper 2 eqs. (12)-(13) (the saturated case); [P2 (12)]");
  if (!in.sigma_over_T) {
    r.status = Status::kRefuted;
    r.witness["violated"] = "the deployed sigma/T is not given";
    return r;
  }
  const Rational& kappa = *in.sigma_over_T;
  r.witness["u0"] = json_exact(in.u0);
  r.witness["sigma_over_T"] = json_exact(kappa);
  nlohmann::json violated = nlohmann::json::array();
  if (!(in.u0 > 0)) violated.push_back("u0 > 0 fails");
  if (!(kappa > 0)) violated.push_back("sigma/T > 0 fails");
  if (!violated.empty()) {
    r.status = Status::kRefuted;
    r.witness["violated"] = violated;
    return r;
  }
  const Rational radius = in.u0 / kappa;  // [A]: ||d_k|| < radius is the region
  r.witness["region_radius"] = json_exact(radius);
  r.witness["region_radius_approx"] = approx(radius);
  // On the region's boundary the decrease is lost: S_k = d_k = (radius, 0) saturates
  // (||u_eq|| = 2 u0) and S_{k+1} = (2 radius - radius, 0) = S_k.
  r.witness["outside_region"] = {{"S_k", json_exact(Vector{radius, 0})},
                                 {"d_k", json_exact(Vector{radius, 0})},
                                 {"u_eq_norm", json_exact(2 * in.u0)},
                                 {"S_k_plus_1", json_exact(Vector{2 * radius - radius, 0})},
                                 {"meaning", "||d_k|| = u0 T/sigma: saturated, ||S_{k+1}|| = ||S_k||"}};
  r.status = Status::kProved;
  return r;
}

}  // namespace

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
  out.push_back(prove_saturated_reaching(in));
  out.push_back(prove_in_interval(
      "observer.g_range",
      "0 < g < 2, so the current-magnitude observer error e_{k+1} = (1 - g) e_k contracts",
      "paper 2 sec. 3.1 (Im observer); [P2 Im observer]", "g", in.g, Rational(0), Rational(2)));

  ObligationResult a = make(
      "observer.flux_contraction",
      "a = exp(-alpha T) < 1, so the flux-observer error |e_{k+1}| = a |e_k| contracts"
      " (and |a_deployed| < 1 for the stored coefficient)",
      "paper 2 eq. (17); [P2 (16)-(19)]");
  if (in.alpha_T > kMaxAlphaT) {
    throw InputError("out_of_range", "alpha_T",
                     "alpha T = (Rr/Lr) T must be at most " + std::to_string(kMaxAlphaT) +
                         " (a sampled motor model has alpha T far below 1)");
  }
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


}  // namespace imsmc::proofs
