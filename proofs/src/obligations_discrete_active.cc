// pr_discrete.active_decrease: the Lyapunov decrease the deployed discrete PR-sector law
// delivers where it acts ([P1 (47)]); see obligations.hpp and proofs/docs/pr_active_decrease.md.
// With kappa = K_d/|S_d Gamma|, A_c = Phi - Gamma F, m = A_c^T P Gamma, g = Gamma^T P Gamma and
// sigma = sign(s), the law u = -(F x + kappa sigma delta) gives on the model
//   Delta L = x^T (A_c^T P A_c - P) x - 2 kappa sigma delta m^T x + kappa^2 g delta^2,
// which is not a quadratic form (delta = sqrt(x^T Delta x)). Young's inequality bounds the middle
// term by kappa (theta (m^T x)^2 + delta^2 / theta), giving a quadratic cone claim the kernel
// decides; a refutation is an exact state where the true Delta L is too large.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/matrix_exp.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/proofs/search.hpp"
#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {

using namespace detail;

namespace {

// rho_zoh >= ||[e^{A Ts} - Phi, Gamma_exact - Gamma]||_2: the exponential of the augmented
// matrix [[A, B], [0, 0]] Ts is [[e^{A Ts}, Gamma_exact], [0, 1]] ([P1 (41)]), and a block's
// norm is at most the whole matrix's.
Rational zoh_gap_bound(const DiscreteSectorCertificateInput& in) {
  if (!in.plant) return 0;
  const std::size_t n = in.Phi.rows();
  Matrix A_aug(n + 1, n + 1), Phi_aug(n + 1, n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      A_aug(i, j) = in.plant->A(i, j);
      Phi_aug(i, j) = in.Phi(i, j);
    }
    A_aug(i, n) = in.plant->B(i, 0);
    Phi_aug(i, n) = in.Gamma(i, 0);
  }
  Phi_aug(n, n) = 1;
  return phi_gap_bound(A_aug, in.plant->Ts, Phi_aug, "Ts");
}

// Exact sign test: a + b sqrt(c) > 0 for rationals a, b and c >= 0.
bool positive_with_root(const Rational& a, const Rational& b, const Rational& c) {
  if (c == 0 || b == 0) return a > 0;
  if (a >= 0 && b > 0) return true;
  if (a > 0) return a * a > b * b * c;  // b < 0
  if (b > 0) return b * b * c > a * a;  // a <= 0
  return false;                         // a <= 0, b < 0
}

}  // namespace

DiscreteActiveParts detail::discrete_active_parts(const DiscreteSectorCertificateInput& in) {
  DiscreteActiveParts p;
  p.P = symmetric_part(in.P);
  p.Delta = symmetric_part(in.Delta);
  p.kappa = *in.kd_over_abs_sg;
  p.Ac = in.Phi - in.Gamma * *in.F;
  p.m = p.Ac.transpose() * p.P * in.Gamma;
  p.g = (in.Gamma.transpose() * p.P * in.Gamma)(0, 0);
  p.rho_zoh = zoh_gap_bound(in);
  // |u| <= c_u |x| and |x_{k+1}| <= c_plus |x| on the model (delta <= sqrt(||Delta||) |x|); the
  // plant's x'_{k+1} = x_{k+1} + w with |w| <= rho (1 + c_u) |x| =: w |x|, so
  // Delta L' - Delta L = 2 x_{k+1}^T P w + w^T P w <= ||P|| w (2 c_plus + w) |x|^2.
  const Rational sqrt_delta = sqrt_upper_bound(frobenius_upper_bound(p.Delta));
  const Rational c_u = frobenius_upper_bound(*in.F) + p.kappa * sqrt_delta;
  const Rational c_plus = frobenius_upper_bound(p.Ac) + p.kappa * sqrt_delta * frobenius_upper_bound(in.Gamma);
  const Rational w = p.rho_zoh * (1 + c_u);
  p.cover = frobenius_upper_bound(p.P) * w * (2 * c_plus + w);
  p.R = symmetric_part(in.R);
  p.eps = in.eps;
  p.S = in.S;
  return p;
}

ConeForms detail::discrete_active_forms(const DiscreteActiveParts& p, const Rational& theta) {
  const std::size_t n = p.P.rows();
  const Matrix base = symmetric_part(p.Ac.transpose() * p.P * p.Ac - p.P);
  const Matrix M = base + (p.kappa * theta) * (p.m * p.m.transpose()) +
                   (p.kappa / theta + p.kappa * p.kappa * p.g) * p.Delta +
                   p.cover * Matrix::identity(n) + p.eps * p.R;
  return {M, p.Delta - p.S.transpose() * p.S};
}

bool detail::is_discrete_active_counterexample(const DiscreteActiveParts& p, const Vector& x) {
  if (x.size() != p.P.rows()) return false;
  const Rational s = (p.S * x)[0], D = quadratic_form(p.Delta, x);
  if (!(s * s > D)) return false;  // the law acts only strictly outside the sector
  const Rational mx = (p.m.transpose() * x)[0];
  const Rational a = quadratic_form(symmetric_part(p.Ac.transpose() * p.P * p.Ac - p.P), x) +
                     p.kappa * p.kappa * p.g * D + p.eps * quadratic_form(p.R, x);
  const Rational b = -2 * p.kappa * (s > 0 ? 1 : -1) * mx;
  return positive_with_root(a, b, D);
}

namespace {

// Untrusted: theta candidates around the balance point sqrt(||Delta||)/||m|| (powers of two).
std::vector<Rational> propose_thetas(const DiscreteActiveParts& p) {
  const double m = to_double(frobenius_upper_bound(p.m)), d = to_double(frobenius_upper_bound(p.Delta));
  const int e0 = (m > 0 && d > 0) ? static_cast<int>(std::lround(std::log2(std::sqrt(d) / m))) : 0;
  std::vector<Rational> out;
  for (int j : {0, 1, -1, 2, -2, 4, -4, 8, -8, 16, -16}) out.push_back(pow2(std::clamp(e0 + j, -200, 200)));
  return out;
}

// Untrusted: states where the true Delta L + eps x^T R x looks positive in double precision,
// most positive first (at most 8; the exact check decides).
std::vector<Vector> propose_active_counterexamples(const DiscreteActiveParts& p, const ConeForms& young) {
  std::vector<Vector> candidates = search::propose_cone_counterexamples(young.M, young.H, 16);
  if (p.P.rows() == 2) {
    for (int j = 0; j < 720; ++j) {
      const double angle = std::numbers::pi * j / 720.0;
      candidates.push_back({round_to_grid(exact(std::cos(angle)), 40, false),
                            round_to_grid(exact(std::sin(angle)), 40, false)});
    }
  }
  const std::size_t n = p.P.rows();
  auto to_d = [](const Matrix& M) {
    std::vector<double> out;
    for (std::size_t i = 0; i < M.rows(); ++i)
      for (std::size_t j = 0; j < M.cols(); ++j) out.push_back(to_double(M(i, j)));
    return out;
  };
  const std::vector<double> base = to_d(symmetric_part(p.Ac.transpose() * p.P * p.Ac - p.P) + p.eps * p.R),
                            delta = to_d(p.Delta), S = to_d(p.S), m = to_d(p.m);
  const double kappa = to_double(p.kappa), g = to_double(p.g);
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    std::vector<double> x;
    for (const Rational& v : candidates[c]) x.push_back(to_double(v));
    double q = 0, D = 0, s = 0, mx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      s += S[i] * x[i];
      mx += m[i] * x[i];
      for (std::size_t j = 0; j < n; ++j) {
        q += x[i] * base[i * n + j] * x[j];
        D += x[i] * delta[i * n + j] * x[j];
      }
    }
    if (!(s * s > D) || D < 0) continue;
    const double value = q + kappa * kappa * g * D - 2 * kappa * (s > 0 ? 1 : -1) * mx * std::sqrt(D);
    if (value > 0) ranked.emplace_back(value, c);
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Vector> out;
  for (std::size_t k = 0; k < ranked.size() && k < 8; ++k) out.push_back(candidates[ranked[k].second]);
  return out;
}

}  // namespace

ObligationResult prove_discrete_active_decrease(const DiscreteSectorCertificateInput& in) {
  validate(in);
  ObligationResult r = make(
      "pr_discrete.active_decrease",
      "for every x with (S_d x)^2 >= x^T Delta_d x (outside the sector, where the law acts), "
      "u = -(F x + kappa sign(s) delta) the deployed law and every plant (Phi', Gamma') within "
      "rho_zoh of (Phi, Gamma): L(x_{k+1}) - L(x_k) <= -eps x^T R_d x, eps = " + to_decimal(in.eps, 6) +
          "; decided by the sufficient quadratic bound of Young's inequality with a rational theta > 0",
      "paper 1 sec. 5.2 (Delta L under the discrete law); [P1 (47)]");
  if (!in.F || !in.kd_over_abs_sg) {
    r.status = Status::kRefuted;
    r.witness["violated"] = "the law's coefficients F and kd_over_abs_sg are not given";
    return r;
  }
  DiscreteActiveParts p;
  try {
    p = discrete_active_parts(in);
  } catch (const InputError& e) {  // ||[A B] Ts|| beyond the enclosure's range
    if (e.field() != "Ts") throw;
    r.status = Status::kUnknown;
    r.witness["reason"] = "no rigorous bound of the ZOH model gap: ||[A B] Ts||_inf > 4";
    return r;
  }
  r.witness["eps"] = json_exact(in.eps);
  r.witness["kappa"] = json_exact(p.kappa);
  r.witness["rho_zoh"] = json_exact(p.rho_zoh);
  r.witness["rounding_cover"] = json_exact(p.cover);
  r.witness["rounding_cover_approx"] = approx(p.cover);
  const std::vector<Rational> thetas = propose_thetas(p);
  for (const Rational& theta : thetas) {
    const ConeForms f = discrete_active_forms(p, theta);
    for (const Rational& tau : search::propose_multipliers(f.M, f.H)) {
      const DefinitenessCheck c = check_cone_certificate(f.M, f.H, tau);
      if (!c.holds) continue;
      r.status = Status::kProved;
      r.witness["theta"] = json_exact(theta);
      r.witness["tau"] = json_exact(tau);
      r.witness["certificate"] =
          "M - tau H <= 0 with M = A_c^T P A_c - P + kappa theta m m^T + (kappa/theta + kappa^2 g) Delta "
          "+ cover I + eps R, H = Delta - S^T S (exact LDL^T of its negative)";
      r.witness["ldlt_pivots_of_negative"] = pivots_json(c);
      return r;
    }
  }
  for (const Vector& x : propose_active_counterexamples(p, discrete_active_forms(p, thetas.front()))) {
    if (!is_discrete_active_counterexample(p, x)) continue;
    r.status = Status::kRefuted;
    r.witness["x"] = json_exact(x);
    r.witness["s"] = json_exact((p.S * x)[0]);
    r.witness["xT_Delta_x"] = json_exact(quadratic_form(p.Delta, x));
    r.witness["meaning"] = "x is strictly outside the sector and, on the deployed model, "
                           "L(x_{k+1}) - L(x_k) + eps x^T R_d x > 0 (sign of a + b sqrt(xT_Delta_x), exact)";
    return r;
  }
  r.status = Status::kUnknown;
  r.witness["reason"] = "no theta, tau passed the exact check and no counterexample was found";
  return r;
}

}  // namespace imsmc::proofs
