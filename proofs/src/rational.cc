// Exact rationals and rational matrices; see rational.hpp.
#include "imsmc/proofs/rational.hpp"

#include <cmath>
#include <stdexcept>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::proofs {

Rational exact(double value, const std::string& field) {
  return reference::to_rational<double>(value, field);
}

Rational exact(float value, const std::string& field) {
  // float -> double is exact (every float is a double), so no rounding happens here.
  return reference::to_rational<double>(static_cast<double>(value), field);
}

Rational exact_text(std::string_view text, const std::string& field) {
  const auto slash = text.find('/');
  if (slash != std::string_view::npos) {
    const auto num = reference::parse_exact(text.substr(0, slash));
    const auto den = reference::parse_exact(text.substr(slash + 1));
    if (num && den && *den != 0) return *num / *den;
  } else if (auto value = reference::parse_exact(text)) {
    return *value;
  }
  throw InputError("not_a_number", field,
                   "expected a finite decimal, hex-float or p/q literal, got \"" +
                       std::string(text.substr(0, 64)) + "\"");
}

std::string to_string(const Rational& value) {
  const BigInt num = boost::multiprecision::numerator(value);
  const BigInt den = boost::multiprecision::denominator(value);
  return den == 1 ? num.str() : num.str() + "/" + den.str();
}

std::string to_decimal(const Rational& value, int digits) {
  return reference::to_decimal(reference::from_rational<reference::Mp50>(value), digits);
}

double to_double(const Rational& value) { return reference::from_rational<double>(value); }

long double to_long_double(const Rational& value) {
  return static_cast<long double>(reference::from_rational<reference::Float128>(value));
}

int sign(const Rational& value) { return value > 0 ? 1 : (value < 0 ? -1 : 0); }

Rational sqrt_upper_bound(const Rational& value) {
  if (value < 0) throw std::invalid_argument("sqrt_upper_bound: negative argument");
  if (value == 0) return Rational(0);
  const double approx = std::sqrt(to_double(value));
  Rational start = (approx > 0 && std::isfinite(approx)) ? exact(approx) : value + 1;
  // Newton from any q > 0: (q + v/q)/2 >= sqrt(v) by the AM-GM inequality.
  const Rational above = (start + value / start) / 2;
  // Round up to a multiple of 2^(e-64), e ~ log2(above): still >= sqrt(v), short denominator.
  const long e = static_cast<long>(std::ilogb(to_double(above)));
  const long shift = 64 - e;
  const BigInt scale = BigInt(1) << static_cast<unsigned>(shift > 0 ? shift : 0);
  const BigInt down = BigInt(1) << static_cast<unsigned>(shift < 0 ? -shift : 0);
  const Rational scaled = above * Rational(scale) / Rational(down);
  BigInt ceiling = boost::multiprecision::numerator(scaled) /
                   boost::multiprecision::denominator(scaled);
  if (Rational(ceiling) < scaled) ceiling += 1;
  return Rational(ceiling) * Rational(down) / Rational(scale);
}

// ---------------------------------------------------------------------------------------------
// Matrix

Matrix::Matrix(std::size_t rows, std::size_t cols)
    : rows_(rows), cols_(cols), data_(rows * cols, Rational(0)) {}

Matrix::Matrix(std::initializer_list<std::initializer_list<Rational>> rows) {
  rows_ = rows.size();
  cols_ = rows_ == 0 ? 0 : rows.begin()->size();
  for (const auto& row : rows) {
    if (row.size() != cols_) throw InputError("ragged_matrix", "", "rows of unequal length");
    data_.insert(data_.end(), row.begin(), row.end());
  }
}

Matrix Matrix::identity(std::size_t n) {
  Matrix I(n, n);
  for (std::size_t i = 0; i < n; ++i) I(i, i) = 1;
  return I;
}

Matrix Matrix::diagonal(const Vector& d) {
  Matrix D(d.size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) D(i, i) = d[i];
  return D;
}

Matrix Matrix::column(const Vector& v) {
  Matrix C(v.size(), 1);
  for (std::size_t i = 0; i < v.size(); ++i) C(i, 0) = v[i];
  return C;
}

Matrix Matrix::row(const Vector& v) {
  Matrix R(1, v.size());
  for (std::size_t i = 0; i < v.size(); ++i) R(0, i) = v[i];
  return R;
}

bool Matrix::is_symmetric() const {
  if (!is_square()) return false;
  for (std::size_t i = 0; i < rows_; ++i)
    for (std::size_t j = i + 1; j < cols_; ++j)
      if ((*this)(i, j) != (*this)(j, i)) return false;
  return true;
}

bool Matrix::is_zero() const {
  for (const Rational& v : data_)
    if (v != 0) return false;
  return true;
}

Matrix Matrix::transpose() const {
  Matrix T(cols_, rows_);
  for (std::size_t i = 0; i < rows_; ++i)
    for (std::size_t j = 0; j < cols_; ++j) T(j, i) = (*this)(i, j);
  return T;
}

namespace {
void require_same_shape(const Matrix& a, const Matrix& b, const char* op) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    throw std::invalid_argument(std::string("matrix ") + op + ": dimension mismatch");
}
}  // namespace

Matrix operator+(const Matrix& a, const Matrix& b) {
  require_same_shape(a, b, "+");
  Matrix c = a;
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (std::size_t j = 0; j < a.cols(); ++j) c(i, j) += b(i, j);
  return c;
}

Matrix operator-(const Matrix& a, const Matrix& b) {
  require_same_shape(a, b, "-");
  Matrix c = a;
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (std::size_t j = 0; j < a.cols(); ++j) c(i, j) -= b(i, j);
  return c;
}

Matrix operator-(const Matrix& a) { return Rational(-1) * a; }

Matrix operator*(const Matrix& a, const Matrix& b) {
  if (a.cols() != b.rows()) throw std::invalid_argument("matrix *: dimension mismatch");
  Matrix c(a.rows(), b.cols());
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (std::size_t k = 0; k < a.cols(); ++k) {
      if (a(i, k) == 0) continue;
      for (std::size_t j = 0; j < b.cols(); ++j) c(i, j) += a(i, k) * b(k, j);
    }
  return c;
}

Matrix operator*(const Rational& s, const Matrix& a) {
  Matrix c = a;
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (std::size_t j = 0; j < a.cols(); ++j) c(i, j) *= s;
  return c;
}

Vector operator*(const Matrix& a, const Vector& x) {
  if (a.cols() != x.size()) throw std::invalid_argument("matrix-vector *: dimension mismatch");
  Vector y(a.rows(), Rational(0));
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (std::size_t j = 0; j < a.cols(); ++j) y[i] += a(i, j) * x[j];
  return y;
}

Rational quadratic_form(const Matrix& M, const Vector& x) {
  if (!M.is_square() || M.rows() != x.size())
    throw std::invalid_argument("quadratic_form: dimension mismatch");
  const Vector y = M * x;
  Rational q = 0;
  for (std::size_t i = 0; i < x.size(); ++i) q += x[i] * y[i];
  return q;
}

namespace {
template <typename Entry, typename Convert>
Matrix exact_matrix_impl(const std::vector<std::vector<Entry>>& rows, const std::string& field,
                         Convert convert) {
  const std::size_t cols = rows.empty() ? 0 : rows.front().size();
  Matrix M(rows.size(), cols);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != cols) {
      throw InputError("ragged_matrix", field, "row " + std::to_string(i) + " has " +
                                                   std::to_string(rows[i].size()) +
                                                   " entries, expected " + std::to_string(cols));
    }
    for (std::size_t j = 0; j < cols; ++j)
      M(i, j) = convert(rows[i][j], field + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
  }
  return M;
}
}  // namespace

Matrix exact_matrix(const std::vector<std::vector<double>>& rows, const std::string& field) {
  return exact_matrix_impl(rows, field,
                           [](double v, const std::string& f) { return exact(v, f); });
}

Matrix exact_matrix(const std::vector<std::vector<float>>& rows, const std::string& field) {
  return exact_matrix_impl(rows, field, [](float v, const std::string& f) { return exact(v, f); });
}

Matrix exact_matrix(const std::vector<std::vector<std::string>>& rows, const std::string& field) {
  return exact_matrix_impl(
      rows, field, [](const std::string& v, const std::string& f) { return exact_text(v, f); });
}

std::string to_decimal(const Matrix& M, int digits) {
  std::string out = "[";
  for (std::size_t i = 0; i < M.rows(); ++i) {
    out += i ? ", [" : "[";
    for (std::size_t j = 0; j < M.cols(); ++j) out += (j ? ", " : "") + to_decimal(M(i, j), digits);
    out += "]";
  }
  return out + "]";
}

}  // namespace imsmc::proofs
