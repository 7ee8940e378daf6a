// Independent constructions of rational test matrices and polynomials with known properties
// (for the proof-kernel tests): L D L^T from a chosen L and D, Q diag(lambda) Q^T with Q the
// Cayley transform of a skew matrix (exactly orthogonal), polynomials from chosen roots.
// Nothing here calls the kernel; the expected verdicts follow from the construction.
#ifndef IMSMC_TESTS_PROOFS_RATIONAL_BUILDERS_HPP
#define IMSMC_TESTS_PROOFS_RATIONAL_BUILDERS_HPP

#include <rapidcheck.h>

#include <stdexcept>
#include <vector>

#include "imsmc/proofs/rational.hpp"

namespace imsmc::test {

using proofs::Matrix;
using proofs::Rational;
using proofs::Vector;

/// Inverse by Gauss-Jordan elimination with exact arithmetic (throws when singular).
inline Matrix inverse(Matrix A) {
  const std::size_t n = A.rows();
  Matrix X = Matrix::identity(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    while (p < n && A(p, k) == 0) ++p;
    if (p == n) throw std::runtime_error("inverse: singular");
    for (std::size_t j = 0; j < n; ++j) {
      std::swap(A(k, j), A(p, j));
      std::swap(X(k, j), X(p, j));
    }
    const Rational pivot = A(k, k);
    for (std::size_t j = 0; j < n; ++j) {
      A(k, j) /= pivot;
      X(k, j) /= pivot;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (i == k || A(i, k) == 0) continue;
      const Rational f = A(i, k);
      for (std::size_t j = 0; j < n; ++j) {
        A(i, j) -= f * A(k, j);
        X(i, j) -= f * X(k, j);
      }
    }
  }
  return X;
}

/// Cayley transform Q = (I - K)(I + K)^{-1} of a skew-symmetric K: exactly orthogonal.
inline Matrix cayley(const Matrix& K) {
  const Matrix I = Matrix::identity(K.rows());
  return (I - K) * inverse(I + K);
}

/// Skew-symmetric matrix from its strictly upper entries (row by row).
inline Matrix skew(std::size_t n, const std::vector<Rational>& upper) {
  Matrix K(n, n);
  std::size_t idx = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      K(i, j) = upper.at(idx++);
      K(j, i) = -K(i, j);
    }
  return K;
}

/// Q diag(lambda) Q^T: symmetric with eigenvalues exactly lambda.
inline Matrix with_eigenvalues(const Matrix& Q, const Vector& lambda) {
  return Q * Matrix::diagonal(lambda) * Q.transpose();
}

/// Unit lower triangular L with the given strictly lower entries (row by row).
inline Matrix unit_lower(std::size_t n, const std::vector<Rational>& lower) {
  Matrix L = Matrix::identity(n);
  std::size_t idx = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j) L(i, j) = lower.at(idx++);
  return L;
}

/// Coefficients (ascending) of prod (z - r_i) * prod (z^2 - 2 rho c z + rho^2) — real roots r_i
/// and complex pairs rho e^{+-j theta} with c = cos(theta) in (-1, 1).
inline Vector poly_from_roots(const Vector& real_roots,
                              const std::vector<std::pair<Rational, Rational>>& pairs) {
  Vector p{Rational(1)};
  auto multiply = [&p](const Vector& f) {
    Vector out(p.size() + f.size() - 1, Rational(0));
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < f.size(); ++j) out[i + j] += p[i] * f[j];
    p = out;
  };
  for (const Rational& r : real_roots) multiply({-r, Rational(1)});
  for (const auto& [rho, c] : pairs) multiply({rho * rho, -2 * rho * c, Rational(1)});
  return p;
}

/// A small rational n/d with |n| <= num_max, 1 <= d <= den_max.
inline rc::Gen<Rational> gen_small_rational(int num_max, int den_max) {
  return rc::gen::apply([](int n, int d) { return Rational(n, d); },
                        rc::gen::inRange(-num_max, num_max + 1), rc::gen::inRange(1, den_max + 1));
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_PROOFS_RATIONAL_BUILDERS_HPP
