// Exact rationals and small dense rational matrices: the number layer of the trusted proof kernel.
//
// Every value is an exact rational (boost::multiprecision::cpp_rational, the same type the
// reference's exact number I/O produces). Floating-point inputs are converted without rounding:
// a finite binary float/double *is* a rational. Matrices are row-major, dense and small (the
// designs of the papers have n <= 5); nothing here is tuned for speed.
#ifndef IMSMC_PROOFS_RATIONAL_HPP
#define IMSMC_PROOFS_RATIONAL_HPP

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::proofs {

using Rational = reference::Rational;
using BigInt = reference::BigInt;
using Vector = std::vector<Rational>;

/// The exact value of a finite double / float.
/// @throws InputError("not_finite", field, ...) for NaN or infinity.
Rational exact(double value, const std::string& field = {});
Rational exact(float value, const std::string& field = {});

/// The exact value of a decimal or hex-float literal ("0.91", "-1.5e-3", "0x1.8p+1") or of a
/// fraction "p/q" (as written by to_string below).
/// @throws InputError("not_a_number", field, ...) for anything else (NaN, Inf, junk, q = 0).
Rational exact_text(std::string_view text, const std::string& field = {});

/// Exact rendering: "p" for integers, "p/q" otherwise (q > 0, lowest terms).
std::string to_string(const Rational& value);

/// Human-readable decimal approximation with `digits` significant digits (rounded to nearest;
/// for messages and reports only, never read back as a proof).
std::string to_decimal(const Rational& value, int digits = 17);

/// Nearest double (ties to even): for the untrusted numerical searches only.
double to_double(const Rational& value);
long double to_long_double(const Rational& value);

/// Sign of a rational: -1, 0 or +1.
int sign(const Rational& value);

/// A rational upper bound q >= sqrt(value) for value >= 0, with a short (dyadic) denominator.
/// Guaranteed by construction: one Newton step from any positive start lands above the root
/// (AM-GM), and rounding up keeps it there; for modest magnitudes (1e-300 < value < 1e300) the
/// relative excess is below 2^-60. @throws std::invalid_argument for value < 0.
Rational sqrt_upper_bound(const Rational& value);

/// Dense row-major rational matrix.
class Matrix {
 public:
  Matrix() = default;
  /// rows x cols zero matrix.
  Matrix(std::size_t rows, std::size_t cols);
  /// From rows of rationals, e.g. Matrix{{1, 2}, {3, 4}}. @throws InputError on ragged rows.
  Matrix(std::initializer_list<std::initializer_list<Rational>> rows);

  static Matrix identity(std::size_t n);
  static Matrix diagonal(const Vector& d);
  /// Column vector (n x 1) and row vector (1 x n) views of a Vector.
  static Matrix column(const Vector& v);
  static Matrix row(const Vector& v);

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  bool is_square() const { return rows_ == cols_; }
  /// Exact symmetry: M(i, j) == M(j, i) for all i, j (false when not square).
  bool is_symmetric() const;
  bool is_zero() const;

  Rational& operator()(std::size_t i, std::size_t j) { return data_[i * cols_ + j]; }
  const Rational& operator()(std::size_t i, std::size_t j) const { return data_[i * cols_ + j]; }

  Matrix transpose() const;
  friend bool operator==(const Matrix& a, const Matrix& b) = default;

  /// Exact arithmetic; dimensions must agree (@throws std::invalid_argument otherwise: a
  /// programming error, the obligations validate dimensions first). Hidden friends, so that
  /// they never join overload resolution for other types' operators (e.g. Eigen products in
  /// this namespace, which would make Boost.Multiprecision probe Eigen types and fail).
  friend Matrix operator+(const Matrix& a, const Matrix& b);
  friend Matrix operator-(const Matrix& a, const Matrix& b);
  friend Matrix operator-(const Matrix& a);
  friend Matrix operator*(const Matrix& a, const Matrix& b);
  friend Matrix operator*(const Rational& s, const Matrix& a);
  friend Vector operator*(const Matrix& a, const Vector& x);

 private:
  std::size_t rows_ = 0;
  std::size_t cols_ = 0;
  std::vector<Rational> data_;
};

/// x^T M x for square M and dim(x) = M.rows().
Rational quadratic_form(const Matrix& M, const Vector& x);

/// Exact matrices from floating-point or literal entries (row-major nested vectors).
/// @throws InputError naming `field[i][j]` for a non-finite / non-literal entry or ragged rows.
Matrix exact_matrix(const std::vector<std::vector<double>>& rows, const std::string& field = {});
Matrix exact_matrix(const std::vector<std::vector<float>>& rows, const std::string& field = {});
Matrix exact_matrix(const std::vector<std::vector<std::string>>& rows,
                    const std::string& field = {});

/// Human-readable rendering "[[a, b], [c, d]]" with decimal approximations (messages only).
std::string to_decimal(const Matrix& M, int digits = 10);

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_RATIONAL_HPP
