// Shared pieces of the proof obligations (not installed): the small helpers every obligation
// file uses, and the quadratic forms the re-check recomputes (obligations.cc) from the same
// definitions the provers use (obligations_paper1.cc).
#ifndef IMSMC_PROOFS_SRC_OBLIGATION_PARTS_HPP
#define IMSMC_PROOFS_SRC_OBLIGATION_PARTS_HPP

#include <complex>
#include <cstdio>
#include <optional>
#include <string>

#include "imsmc/proofs/kernel.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::proofs::detail {

inline ObligationResult make(std::string id, std::string claim, std::string equation) {
  ObligationResult r;
  r.id = std::move(id);
  r.claim = std::move(claim);
  r.equation = std::move(equation);
  return r;
}

inline nlohmann::json approx(const Rational& v) { return to_decimal(v, 17); }

inline Matrix symmetric_part(const Matrix& M) { return Rational(1, 2) * (M + M.transpose()); }

// An upper bound of ||M||_F (>= ||M||_2): sqrt_upper_bound of the exact sum of squares.
inline Rational frobenius_upper_bound(const Matrix& M) {
  Rational sum = 0;
  for (std::size_t i = 0; i < M.rows(); ++i)
    for (std::size_t j = 0; j < M.cols(); ++j) sum += M(i, j) * M(i, j);
  return sqrt_upper_bound(sum);
}

// The hex literal of v rounded to nearest in `scalar` ("float" or "double").
inline std::string hex_of(const Rational& v, const std::string& scalar) {
  return scalar == "float" ? reference::to_hex(reference::from_rational<float>(v))
                           : reference::to_hex(reference::from_rational<double>(v));
}

inline Rational pow2(int e) {
  return e >= 0 ? Rational(BigInt(1) << e) : Rational(1) / Rational(BigInt(1) << -e);
}

// floor / ceil of v on the grid 2^-bits: short exact bounds for reports.
inline Rational round_to_grid(const Rational& v, int bits, bool up) {
  const Rational scaled = v * pow2(bits);
  BigInt q = boost::multiprecision::numerator(scaled) / boost::multiprecision::denominator(scaled);
  // Integer division truncates toward zero; fix up to floor, then to ceil when asked.
  if (Rational(q) > scaled) q -= 1;
  if (up && Rational(q) < scaled) q += 1;
  return Rational(q) * pow2(-bits);
}

// An open-interval claim lo < value < hi (either bound optional).
inline ObligationResult prove_in_interval(std::string id, std::string claim, std::string equation,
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

inline nlohmann::json pivots_json(const DefinitenessCheck& c) { return json_exact(c.factor.d); }

inline void require_shape(const Matrix& M, std::size_t rows, std::size_t cols, const std::string& field) {
  if (M.rows() != rows || M.cols() != cols) {
    throw InputError("dimension_mismatch", field,
                     "expected " + std::to_string(rows) + " x " + std::to_string(cols) + ", got " +
                         std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  }
}

inline void require_margin(const Rational& eps) {
  if (eps < 0 || eps >= 1) throw InputError("out_of_range", "eps", "the margin needs 0 <= eps < 1");
}

inline std::string roots_text(const Rational& a1, const Rational& a2) {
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

/// A cone claim: x^T H x <= 0  =>  x^T M x <= 0.
struct ConeForms {
  Matrix M, H;
};

/// "for every x with x^T H x <= 0: x^T M x <= 0": an S-lemma multiplier checked by the kernel,
/// or a state checked exactly, or unknown. `r` arrives with id/claim/equation set.
ObligationResult prove_cone_claim(ObligationResult r, const Matrix& M, const Matrix& H,
                                  const std::string& certificate_text);

/// The simplified sector's cone ([P1 (30)]) at the deployed S, P, Delta, R (obligations_paper1.cc).
ConeForms continuous_sector_forms(const ContinuousSectorCertificateInput& in);
/// The plant's S B with the deployed S: what the gain hypothesis and the law (39) divide by.
Rational deployed_SB(const ContinuousSectorCertificateInput& in);
/// The active-law cone ([P1 (39)]); sets G to the stored or derived gain row. @pre a stored G, or SB != 0.
ConeForms active_forms(const ContinuousSectorCertificateInput& in, Matrix& G);
/// (40): K0 W + N > 0 with SB = deployed_SB.
struct GainForms {
  Rational SB;
  Matrix W, N;
};
GainForms gain_forms(const ContinuousSectorCertificateInput& in);
/// The discrete sector's cone with the Phi-gap cover ([P1 (47)]).
ConeForms discrete_sector_forms(const DiscreteSectorCertificateInput& in);

/// The pieces of Delta L under the deployed discrete law ([P1 (47)]; obligations_discrete_active.cc):
/// symmetric P and Delta, kappa = kd_over_abs_sg, A_c = Phi - Gamma F, m = A_c^T P Gamma,
/// g = Gamma^T P Gamma, rho_zoh and the plant-gap cover of the ZOH model.
struct DiscreteActiveParts {
  Matrix P, Delta, R, S, Ac, m;
  Rational kappa, g, rho_zoh, cover, eps;
};
/// @pre in.F and in.kd_over_abs_sg are set. @throws InputError("...", "Ts", ...) when the ZOH gap
/// bound cannot be formed (||[A B] Ts||_inf > 4).
DiscreteActiveParts discrete_active_parts(const DiscreteSectorCertificateInput& in);
/// Young's bound at theta > 0 as a cone claim: x^T H x <= 0 => x^T M x <= 0.
ConeForms discrete_active_forms(const DiscreteActiveParts& p, const Rational& theta);
/// x strictly outside the sector with Delta L + eps x^T R x > 0 on the model, decided exactly.
bool is_discrete_active_counterexample(const DiscreteActiveParts& p, const Vector& x);

}  // namespace imsmc::proofs::detail

#endif  // IMSMC_PROOFS_SRC_OBLIGATION_PARTS_HPP
