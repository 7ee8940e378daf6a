// The trusted proof kernel; see kernel.hpp for the claims each function decides.
#include "imsmc/proofs/kernel.hpp"

#include <numeric>
#include <stdexcept>
#include <utility>

#include "imsmc/reference/errors.hpp"

namespace imsmc::proofs {
namespace {

enum class Claim { kDefinite, kSemidefinite };

void require_symmetric(const Matrix& M, const std::string& field) {
  if (!M.is_symmetric()) {
    throw InputError("not_symmetric", field,
                     "expected an exactly symmetric square matrix (" + std::to_string(M.rows()) +
                         " x " + std::to_string(M.cols()) + ")");
  }
}

// Solves L^T z = w (L unit lower triangular) and undoes the permutation: the x with
// x^T M x = w^T D_k w, where D_k = diag(d_0..d_{k-1}, Schur complement) after k steps.
Vector lift_to_original(const LdltFactor& f, const Vector& w) {
  const std::size_t n = w.size();
  Vector z = w;
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = i + 1; j < n; ++j) z[i] -= f.L(j, i) * z[j];
  }
  Vector x(n, Rational(0));
  for (std::size_t i = 0; i < n; ++i) x[f.order[i]] = z[i];
  return x;
}

// Exact LDL^T of the symmetric M. For kDefinite: no pivoting, stop at the first pivot <= 0.
// For kSemidefinite: pivot on the largest remaining diagonal entry; stop at a negative one, or
// at a zero diagonal block with a non-zero off-diagonal entry.
DefinitenessCheck decide(const Matrix& M, Claim claim, const std::string& field) {
  require_symmetric(M, field);
  const std::size_t n = M.rows();
  DefinitenessCheck result;
  LdltFactor& f = result.factor;
  f.order.resize(n);
  std::iota(f.order.begin(), f.order.end(), std::size_t{0});
  f.L = Matrix::identity(n);
  f.d.assign(n, Rational(0));
  Matrix S = M;  // rows/cols k.. hold the Schur complement (in pivot order) after step k

  // The witness in pivot coordinates is w; `expected` is w^T D_k w from the elimination. The
  // value is recomputed from M itself: a disagreement would be a kernel bug, never a verdict.
  auto refute = [&](const Vector& w, const Rational& expected) {
    result.holds = false;
    result.witness = lift_to_original(f, w);
    result.witness_value = quadratic_form(M, result.witness);
    if (result.witness_value != expected)
      throw std::logic_error("proof kernel: LDL^T witness does not reproduce its value");
    return result;
  };
  auto unit = [n](std::size_t i) {
    Vector e(n, Rational(0));
    e[i] = 1;
    return e;
  };

  for (std::size_t k = 0; k < n; ++k) {
    if (claim == Claim::kDefinite) {
      if (S(k, k) <= 0) return refute(unit(k), S(k, k));
    } else {
      std::size_t p = k;
      for (std::size_t i = k; i < n; ++i) {
        if (S(i, i) < 0) return refute(unit(i), S(i, i));
        if (S(i, i) > S(p, p)) p = i;
      }
      if (S(p, p) == 0) {
        // Zero diagonal: a non-zero S(i, j) gives x = e_i - sign(S(i, j)) e_j with value
        // -2 |S(i, j)| < 0; an all-zero block means M >= 0 with rank k.
        for (std::size_t i = k; i < n; ++i)
          for (std::size_t j = i + 1; j < n; ++j)
            if (S(i, j) != 0) {
              Vector w = unit(i);
              w[j] = -sign(S(i, j));
              return refute(w, -2 * abs(S(i, j)));
            }
        break;
      }
      if (p != k) {
        for (std::size_t j = 0; j < n; ++j) std::swap(S(k, j), S(p, j));
        for (std::size_t i = 0; i < n; ++i) std::swap(S(i, k), S(i, p));
        for (std::size_t j = 0; j < k; ++j) std::swap(f.L(k, j), f.L(p, j));
        std::swap(f.order[k], f.order[p]);
      }
    }
    f.d[k] = S(k, k);
    for (std::size_t i = k + 1; i < n; ++i) f.L(i, k) = S(i, k) / f.d[k];
    for (std::size_t i = k + 1; i < n; ++i)
      for (std::size_t j = k + 1; j < n; ++j) S(i, j) -= f.L(i, k) * S(k, j);
  }
  result.holds = true;
  return result;
}

DefinitenessCheck negated(const Matrix& M, Claim claim, const std::string& field) {
  DefinitenessCheck result = decide(-M, claim, field);
  if (!result.holds) result.witness_value = -result.witness_value;  // report x^T M x itself
  return result;
}

}  // namespace

DefinitenessCheck check_positive_definite(const Matrix& M, const std::string& field) {
  return decide(M, Claim::kDefinite, field);
}

DefinitenessCheck check_positive_semidefinite(const Matrix& M, const std::string& field) {
  return decide(M, Claim::kSemidefinite, field);
}

DefinitenessCheck check_negative_definite(const Matrix& M, const std::string& field) {
  return negated(M, Claim::kDefinite, field);
}

DefinitenessCheck check_negative_semidefinite(const Matrix& M, const std::string& field) {
  return negated(M, Claim::kSemidefinite, field);
}

bool verify_ldlt_certificate(const Matrix& M, const LdltFactor& f, bool strict) {
  const std::size_t n = M.rows();
  if (!M.is_symmetric() || f.order.size() != n || f.d.size() != n || f.L.rows() != n ||
      f.L.cols() != n)
    return false;
  std::vector<bool> seen(n, false);
  for (std::size_t i : f.order) {
    if (i >= n || seen[i]) return false;
    seen[i] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (f.L(i, i) != 1) return false;
    for (std::size_t j = i + 1; j < n; ++j)
      if (f.L(i, j) != 0) return false;
    if (strict ? f.d[i] <= 0 : f.d[i] < 0) return false;
  }
  const Matrix LDLt = f.L * Matrix::diagonal(f.d) * f.L.transpose();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (LDLt(i, j) != M(f.order[i], f.order[j])) return false;
  return true;
}

Matrix cone_matrix(const Matrix& S, const Matrix& Delta) {
  if (S.cols() != Delta.rows()) throw std::invalid_argument("cone_matrix: dimension mismatch");
  return S.transpose() * S - Delta;
}

DefinitenessCheck check_s_lemma_certificate(const Matrix& M, const Matrix& S,
                                            const Matrix& Delta, const Rational& tau) {
  require_symmetric(Delta, "Delta");
  return check_cone_certificate(M, cone_matrix(S, Delta), tau);
}

DefinitenessCheck check_cone_certificate(const Matrix& M, const Matrix& H, const Rational& tau) {
  if (tau < 0) throw InputError("negative_multiplier", "tau", "the S-lemma needs tau >= 0");
  return check_negative_semidefinite(M - tau * H, "M - tau H");
}

bool is_cone_counterexample(const Matrix& M, const Matrix& S, const Matrix& Delta,
                            const Vector& x) {
  const Vector s = S * x;
  Rational s_squared = 0;
  for (const Rational& si : s) s_squared += si * si;
  return s_squared <= quadratic_form(Delta, x) && quadratic_form(M, x) > 0;
}

JuryCheck check_schur_stable(const Vector& coefficients, const std::string& field) {
  if (coefficients.empty() || coefficients.back() == 0)
    throw InputError("zero_leading_coefficient", field, "the polynomial needs c[n] != 0");
  JuryCheck result;
  Vector p = coefficients;
  for (;;) {
    result.rows.push_back(p);
    const std::size_t n = p.size() - 1;
    if (n == 0) {
      result.stable = true;  // a non-zero constant has no roots
      return result;
    }
    if (abs(p[0]) >= abs(p[n])) {
      result.failed_row = result.rows.size() - 1;
      return result;
    }
    // q(z) = (p[n] p(z) - p[0] p*(z)) / z; its leading coefficient p[n]^2 - p[0]^2 > 0, and
    // dividing by it (monic rows) keeps the numbers short without moving any root.
    Vector q(n);
    for (std::size_t k = 0; k < n; ++k) q[k] = p[n] * p[k + 1] - p[0] * p[n - 1 - k];
    const Rational lead = q.back();
    for (Rational& v : q) v /= lead;
    p = std::move(q);
  }
}

Jury2Check check_jury_degree2(const Rational& a1, const Rational& a2) {
  Jury2Check r;
  r.P_at_1 = 1 + a1 + a2;
  r.P_at_minus_1 = 1 - a1 + a2;
  r.abs_a2_below_1 = abs(a2) < 1;
  r.P_at_1_positive = r.P_at_1 > 0;
  r.P_at_minus_1_positive = r.P_at_minus_1 > 0;
  return r;
}

}  // namespace imsmc::proofs
