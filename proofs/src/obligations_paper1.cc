// Proof obligations of the paper-1 PR-sector designs (continuous: the sector [P1 (30)], the law
// [P1 (39)] and its gain condition [P1 (40)];
// discrete: [P1 (47)]); see obligations.hpp. Verdicts come from the kernel (kernel.hpp).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/proofs/search.hpp"
#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {

using namespace detail;

namespace {

// The parts the continuous and the discrete sector certificates both carry, for an n-state
// model, checked the same way and in the same order (the first bad field is the one named): the
// Lyapunov matrix P, the surface S, the cone matrix Delta, the decrease matrix R and the margin eps.
template <typename CertificateInput>
void require_sector_certificate_parts(const CertificateInput& in, std::size_t n) {
  require_shape(in.P, n, n, "P");
  require_shape(in.S, 1, n, "S");
  require_shape(in.Delta, n, n, "Delta");
  require_shape(in.R, n, n, "R");
  require_margin(in.eps);
}

// The matrix hypotheses both sector certificates start with, in this order: P > 0, Delta >= 0
// and nonzero, R >= 0 (obligations `<law>.P_positive_definite`, `<law>.Delta_psd_nonzero`,
// `<law>.R_psd`); `sub` is the matrices' subscript in the paper ("" or "_d"), `equations` the
// three citations.
void prove_sector_matrices(std::vector<ObligationResult>& out, const std::string& law, const std::string& sub,
                           const Matrix& P, const Matrix& Delta, const Matrix& R,
                           const std::array<std::string, 3>& equations) {
  out.push_back(prove_positive_definite(law + ".P_positive_definite", "P" + sub, equations[0], P));
  out.push_back(prove_sector_matrix(law + ".Delta_psd_nonzero", equations[1], Delta));
  out.push_back(prove_positive_semidefinite(law + ".R_psd", "R" + sub, equations[2], R));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Paper 1, continuous sector

void validate(const ContinuousSectorCertificateInput& in) {
  const std::size_t n = in.A.rows();
  if (n == 0) throw InputError("dimension_mismatch", "A", "empty plant matrix");
  require_shape(in.A, n, n, "A");
  require_shape(in.B, n, 1, "B");
  require_shape(in.Q, n, n, "Q");
  require_sector_certificate_parts(in, n);
  if (!(in.r > 0 && in.r < 1)) throw InputError("out_of_range", "r", "needs 0 < r < 1");
  if (!(in.alpha > 0 && in.alpha < 1))
    throw InputError("out_of_range", "alpha", "needs 0 < alpha < 1");
}

namespace {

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

ConeForms detail::continuous_sector_forms(const ContinuousSectorCertificateInput& in) {
  return {symmetric_part(in.A.transpose() * in.P + in.P * in.A) + (1 - in.eps) * symmetric_part(in.R),
          cone_matrix(in.S, symmetric_part(in.Delta))};
}

// The plant's S B with the deployed S: what the gain hypothesis and the law (39) divide by.
// The firmware's stored SB is a rounding of it and is never used in a proof.
Rational detail::deployed_SB(const ContinuousSectorCertificateInput& in) { return (in.S * in.B)(0, 0); }

// @pre a stored G, or SB != 0.
ConeForms detail::active_forms(const ContinuousSectorCertificateInput& in, Matrix& G) {
  G = in.G ? *in.G : (1 / deployed_SB(in)) * (in.S * in.A + in.K * in.S);
  require_shape(G, 1, in.A.rows(), "G");
  const Matrix PB = in.P * in.B;
  return {symmetric_part(in.A.transpose() * in.P + in.P * in.A - PB * G -
                         G.transpose() * PB.transpose()) +
              in.eps * symmetric_part(in.R),
          in.alpha * in.alpha * symmetric_part(in.Delta) - in.S.transpose() * in.S};
}

detail::GainForms detail::gain_forms(const ContinuousSectorCertificateInput& in) {
  const Matrix StS = in.S.transpose() * in.S;
  return {deployed_SB(in), 2 * in.alpha * in.alpha * in.r * symmetric_part(in.Q),
          StS * in.A + in.A.transpose() * StS};
}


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
  prove_sector_matrices(out, "pr_continuous", "", in.P, in.Delta, in.R,
                        {"paper 1 eq. (30) (P > 0 solves the Riccati equation); [P1 (30)]",
                         "paper 1 eqs. (35)-(36); [P1 (30)]", "paper 1 eq. (36) (R >= 0); [P1 (30)]"});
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

// Cover for ||Phi' - Phi||_2 <= rho: x^T (Phi'^T P Phi' - Phi^T P Phi) x <= c |x|^2 with
// c = 2 rho ||P Phi||_2 + rho^2 ||P||_2 <= 2 rho ||P Phi||_F + rho^2 ||P||_F.
Rational discrete_cover(const DiscreteSectorCertificateInput& in) {
  const Rational& rho = in.Phi_gap_bound;
  return 2 * rho * frobenius_upper_bound(in.P * in.Phi) + rho * rho * frobenius_upper_bound(in.P);
}


}  // namespace

ConeForms detail::discrete_sector_forms(const DiscreteSectorCertificateInput& in) {
  const Matrix D = in.Phi.transpose() * in.P * in.Phi - in.P +
                   discrete_cover(in) * Matrix::identity(in.Phi.rows());
  return {symmetric_part(D) + (1 - in.eps) * symmetric_part(in.R),
          cone_matrix(in.S, symmetric_part(in.Delta))};
}

void validate(const DiscreteSectorCertificateInput& in) {
  const std::size_t n = in.Phi.rows();
  if (n == 0) throw InputError("dimension_mismatch", "Phi", "empty model matrix");
  require_shape(in.Phi, n, n, "Phi");
  require_shape(in.Gamma, n, 1, "Gamma");
  require_sector_certificate_parts(in, n);
  if (in.F) require_shape(*in.F, 1, n, "F");
  if (in.kd_over_abs_sg && *in.kd_over_abs_sg < 0)
    throw InputError("out_of_range", "kd_over_abs_sg", "needs K_d/|S_d Gamma| >= 0");
  if (in.Phi_gap_bound < 0)
    throw InputError("out_of_range", "Phi_gap_bound", "a norm bound must be >= 0");
}

std::vector<ObligationResult> prove_discrete_sector(const DiscreteSectorCertificateInput& in) {
  validate(in);
  const std::size_t n = in.Phi.rows();

  std::vector<ObligationResult> out;
  prove_sector_matrices(out, "pr_discrete", "_d", in.P, in.Delta, in.R,
                        {"paper 1 eq. (47) (P_d > 0 solves the DARE); [P1 (47)]",
                         "paper 1 sec. 5.1 (Delta_d = Q_d - R_d); [P1 (47)]", "paper 1 sec. 5.1; [P1 (47)]"});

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
  out.push_back(prove_discrete_active_decrease(in));
  return out;
}


}  // namespace imsmc::proofs
