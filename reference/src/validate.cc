// Boundary validation of the specs ([P1 (40)], [P1 (47)], [P2 (1)], [P2 (9)]): named fields, clear reasons.
#include <Eigen/Cholesky>
#include <cmath>
#include <utility>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/specs.hpp"
#include "symmetry_check.hpp"

namespace imsmc::reference {
namespace detail {

template <typename T>
void check_exactly_symmetric(const Mat<T>& M, const std::string& field) {
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < M.cols(); ++j) {
      if (M(i, j) != M(j, i)) {
        throw InputError("not_symmetric", field,
                         "must be exactly symmetric: entry [" + std::to_string(i) + "][" +
                             std::to_string(j) + "] differs from [" + std::to_string(j) + "][" +
                             std::to_string(i) + "]");
      }
    }
  }
}

#define IMSMC_SYMMETRY_CHECK_INSTANTIATE(T) \
  template void check_exactly_symmetric<T>(const Mat<T>&, const std::string&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_SYMMETRY_CHECK_INSTANTIATE)
#undef IMSMC_SYMMETRY_CHECK_INSTANTIATE

}  // namespace detail

namespace {

template <typename T>
void check_finite_scalar(const T& v, const std::string& field) {
  using std::isfinite;
  if (!isfinite(v)) throw InputError("not_finite", field, "value must be finite");
}

template <typename T>
void check_open_interval(const T& v, const T& lo, const T& hi, const std::string& field,
                         const char* range) {
  check_finite_scalar(v, field);
  if (!(v > lo && v < hi)) {
    throw InputError("out_of_range", field,
                     std::string("must satisfy ") + range + ", got " + to_decimal(v, 17));
  }
}

template <typename T>
void check_positive(const T& v, const std::string& field) {
  check_finite_scalar(v, field);
  if (!(v > 0)) {
    throw InputError("out_of_range", field, "must be > 0, got " + to_decimal(v, 17));
  }
}

template <typename T>
void check_sector_common(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, const T& r,
                         const std::string& prefix) {
  check_finite(A, prefix + "A");
  check_square(A, prefix + "A");
  check_finite(B, prefix + "B");
  check_rows(B, A.rows(), prefix + "B");
  if (B.cols() != 1) {
    throw InputError("bad_dimension", prefix + "B",
                     "the sector laws have one input: B must be n x 1, got " +
                         std::to_string(B.rows()) + " x " + std::to_string(B.cols()));
  }
  check_finite(Q, prefix + "Q");
  check_square(Q, prefix + "Q");
  check_rows(Q, A.rows(), prefix + "Q");
  check_spd(Q, prefix + "Q");
  check_open_interval(r, T(0), T(1), prefix + "r", "0 < r < 1");
}

}  // namespace

template <typename T>
void check_finite(const Mat<T>& M, const std::string& field) {
  using std::isfinite;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      if (!isfinite(M(i, j))) {
        throw InputError("not_finite", field + "[" + std::to_string(i) + "][" +
                                           std::to_string(j) + "]",
                         "value must be finite");
      }
    }
  }
}

template <typename T>
void check_square(const Mat<T>& M, const std::string& field) {
  if (M.rows() < 1 || M.rows() != M.cols()) {
    throw InputError("bad_dimension", field,
                     "must be a square n x n matrix with n >= 1, got " +
                         std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  }
}

template <typename T>
void check_rows(const Mat<T>& M, Eigen::Index rows, const std::string& field) {
  if (M.rows() != rows || M.cols() < 1) {
    throw InputError("bad_dimension", field,
                     "must have " + std::to_string(rows) + " rows and at least one column, got " +
                         std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  }
}

template <typename T>
void check_spd(const Mat<T>& M, const std::string& field) {
  detail::check_exactly_symmetric(M, field);
  Eigen::LLT<Mat<T>> llt(M);
  bool ok = llt.info() == Eigen::Success;
  if (ok) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) ok = ok && llt.matrixLLT()(i, i) > 0;
  }
  if (!ok) {
    throw InputError("not_positive_definite", field,
                     "must be symmetric positive definite (Cholesky factorisation fails)");
  }
}

template <typename T>
void validate(const ContinuousSectorSpec<T>& s, const std::string& prefix) {
  check_sector_common(s.A, s.B, s.Q, s.r, prefix);
  check_open_interval(s.alpha, T(0), T(1), prefix + "alpha", "0 < alpha < 1");
  check_positive(s.K, prefix + "K");
}

template <typename T>
void validate(const DiscreteSectorSpec<T>& s, const std::string& prefix) {
  check_sector_common(s.A, s.B, s.Q, s.r, prefix);
  check_positive(s.Ts, prefix + "Ts");
  check_finite_scalar(s.Kd, prefix + "Kd");
  if (!(s.Kd >= 0 && s.Kd <= 1)) {
    throw InputError("out_of_range", prefix + "Kd",
                     "must satisfy 0 <= Kd <= 1, got " + to_decimal(s.Kd, 17));
  }
  if (s.alpha) check_open_interval(*s.alpha, T(0), T(1), prefix + "alpha", "0 < alpha < 1");
}

template <typename T>
void validate(const MotorParams<T>& m, const std::string& prefix) {
  using P = MotorParams<T>;
  const std::pair<T P::*, const char*> positive[] = {{&P::Rs, "Rs"}, {&P::Ls, "Ls"}, {&P::M, "M"},
                                                     {&P::Rr, "Rr"}, {&P::Lr, "Lr"}, {&P::np, "np"}};
  for (const auto& [field, name] : positive) check_positive(m.*field, prefix + name);
  using std::floor;
  if (m.np != floor(m.np)) {
    throw InputError("out_of_range", prefix + "np", "pole pairs must be a positive integer");
  }
  check_positive(m.J, prefix + "J");
  check_finite_scalar(m.f, prefix + "f");
  if (m.f < 0) throw InputError("out_of_range", prefix + "f", "friction must be >= 0");
  if (!(m.Ls * m.Lr > m.M * m.M)) {
    throw InputError("out_of_range", prefix + "M",
                     "magnetising inductance must satisfy Ls * Lr > M^2 (leakage sigma > 0)");
  }
}

template <typename T>
void validate(const BlockControlSpec<T>& s, const std::string& prefix) {
  validate(s.motor, prefix + "motor.");
  check_positive(s.T_s, prefix + "T");
  // The stability ranges 0 < k_i < 1, 0 < g < 2 and the Jury region of (l1, l2) are not
  // input errors: `imsmc design` reports them and `imsmc prove` refutes a design outside them.
  check_finite_scalar(s.k1, prefix + "k1");
  check_finite_scalar(s.k2, prefix + "k2");
  check_positive(s.u0, prefix + "u0");
  check_finite_scalar(s.g, prefix + "g");
  check_finite_scalar(s.l1, prefix + "l1");
  check_finite_scalar(s.l2, prefix + "l2");
}

#define IMSMC_VALIDATE_INSTANTIATE(T)                                            \
  template void check_finite<T>(const Mat<T>&, const std::string&);              \
  template void check_square<T>(const Mat<T>&, const std::string&);              \
  template void check_rows<T>(const Mat<T>&, Eigen::Index, const std::string&);  \
  template void check_spd<T>(const Mat<T>&, const std::string&);                 \
  template void validate<T>(const ContinuousSectorSpec<T>&, const std::string&); \
  template void validate<T>(const DiscreteSectorSpec<T>&, const std::string&);   \
  template void validate<T>(const MotorParams<T>&, const std::string&);          \
  template void validate<T>(const BlockControlSpec<T>&, const std::string&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_VALIDATE_INSTANTIATE)

}  // namespace imsmc::reference
