// Rigorous enclosure of exp(M) in exact rationals; see matrix_exp.hpp.
#include "imsmc/proofs/matrix_exp.hpp"

#include <stdexcept>

#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {
namespace {

constexpr int kGridBits = 256;

using detail::pow2;

BigInt floor_of(const Rational& v) {
  BigInt q = boost::multiprecision::numerator(v) / boost::multiprecision::denominator(v);
  if (Rational(q) > v) q -= 1;  // integer division truncates toward zero
  return q;
}

Rational nearest_on_grid(const Rational& v, int bits) {
  Rational shifted = v * pow2(bits);
  shifted += pow2(-1);
  const BigInt q = floor_of(shifted);
  return Rational(q) * pow2(-bits);
}

Rational up_on_grid(const Rational& v, int bits) {
  const Rational scaled = v * pow2(bits);
  BigInt q = floor_of(scaled);
  if (Rational(q) < scaled) q += 1;
  return Rational(q) * pow2(-bits);
}

Rational inf_norm(const Matrix& M) {
  Rational best = 0;
  for (std::size_t i = 0; i < M.rows(); ++i) {
    Rational row = 0;
    for (std::size_t j = 0; j < M.cols(); ++j) row += abs(M(i, j));
    if (row > best) best = row;
  }
  return best;
}

}  // namespace

MatrixEnclosure exp_enclosure(const Matrix& M, const std::string& field) {
  if (!M.is_square() || M.rows() == 0) throw InputError("dimension_mismatch", field, "exp needs a square matrix");
  const Rational m = inf_norm(M);
  if (m > kMaxExpArgumentNorm) {
    throw InputError("out_of_range", field,
                     "||A Ts||_inf must be at most " + std::to_string(kMaxExpArgumentNorm) +
                         " (a sampled plant with a larger step is not supported), got " + to_decimal(m, 6));
  }
  const std::size_t n = M.rows();
  const Rational rounding = Rational(static_cast<long>(n)) * pow2(-kGridBits - 1);  // per term, row sum
  Matrix term = Matrix::identity(n);  // rounded M^k / k!
  MatrixEnclosure e{Matrix::identity(n), Rational(0)};
  Rational term_error = 0;     // >= ||M^k/k! - term||_inf
  Rational power = m;          // >= ||M||^(k+1) / (k+1)!
  for (int k = 1; k <= 200; ++k) {
    Matrix next = M * term;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) next(i, j) = nearest_on_grid(next(i, j) / k, kGridBits);
    term_error = up_on_grid(m / k * term_error + rounding, kGridBits + 64);
    term = std::move(next);
    e.center = e.center + term;
    e.radius += term_error;
    power = up_on_grid(power * m / (k + 1), kGridBits + 64);
    // Tail sum_{j>k} ||M||^j/j! <= power / (1 - m/(k+2)) <= 2 power once m/(k+2) <= 1/2.
    if (2 * m <= k + 2 && power <= pow2(-kGridBits)) {
      e.radius += 2 * power;
      return e;
    }
  }
  throw std::logic_error("exp_enclosure: the Taylor series did not converge for ||M|| <= 4");
}

Rational phi_gap_bound(const Matrix& A, const Rational& Ts, const Matrix& Phi, const std::string& field) {
  if (!(Ts > 0)) throw InputError("out_of_range", field, "the sampling period must be > 0");
  if (A.rows() != Phi.rows() || A.cols() != Phi.cols())
    throw InputError("dimension_mismatch", field, "Phi and A must have the same shape");
  const MatrixEnclosure e = exp_enclosure(Ts * A, field);
  Rational sum = 0;
  for (std::size_t i = 0; i < A.rows(); ++i)
    for (std::size_t j = 0; j < A.cols(); ++j) {
      const Rational d = abs(Phi(i, j) - e.center(i, j)) + e.radius;
      sum += d * d;
    }
  return sqrt_upper_bound(sum);
}

}  // namespace imsmc::proofs
