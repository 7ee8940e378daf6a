// Template bodies of general_sector.hpp ([P1 (11)-(24)]), included once per scalar by
// general_sector.cc, general_sector_mp50.cc and general_sector_mpdyn.cc.
#ifndef IMSMC_REFERENCE_SRC_GENERAL_SECTOR_IMPL_HPP
#define IMSMC_REFERENCE_SRC_GENERAL_SECTOR_IMPL_HPP

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/general_sector.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/specs.hpp"
#include "symmetry_check.hpp"

namespace imsmc::reference {
namespace general_sector_detail {

template <typename T>
void check_same_size(const Mat<T>& M, Eigen::Index n, const std::string& field) {
  check_square(M, field);
  if (M.rows() != n) {
    throw InputError("bad_dimension", field,
                     "must be " + std::to_string(n) + " x " + std::to_string(n) + " like A, got " +
                         std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  }
}

/// R >= 0 up to the eigensolver's backward error: lambda_min(R) >= -64 n u ||R||_F.
template <typename T>
void check_psd(const Mat<T>& R, const std::string& field) {
  Eigen::SelfAdjointEigenSolver<Mat<T>> eig(R, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) throw NumericalError("symmetric eigensolver did not converge (R)");
  const T lambda_min = eig.eigenvalues()(0);
  const T tolerance = T(64) * T(static_cast<int>(R.rows())) * unit_roundoff<T>() * R.norm();
  if (lambda_min < -tolerance) {
    throw InputError("not_positive_semidefinite", field,
                     "must be symmetric positive semidefinite (R = C^T C): smallest eigenvalue " +
                         to_decimal(lambda_min, 6) + " < -" + to_decimal(tolerance, 3) +
                         " (64 n u ||R||_F, the rounding level)");
  }
}

/// sum_k d_k U_ik U_jk for every (i, j): exactly symmetric, since U_ik U_jk = U_jk U_ik.
template <typename T>
Mat<T> weighted_outer_sum(const Mat<T>& U, const Vec<T>& d) {
  const Eigen::Index n = U.rows();
  Mat<T> M(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      T sum(0);
      for (Eigen::Index k = 0; k < n; ++k) sum += d(k) * (U(i, k) * U(j, k));
      M(i, j) = sum;
      M(j, i) = sum;
    }
  }
  return M;
}

}  // namespace general_sector_detail

template <typename T>
GeneralSector<T> general_sector(const Mat<T>& A, const Mat<T>& P, const Mat<T>& R) {
  using namespace general_sector_detail;
  check_finite(A, "A");
  check_square(A, "A");
  const Eigen::Index n = A.rows();
  check_finite(P, "P");
  check_same_size(P, n, "P");
  check_spd(P, "P");  // exact symmetry, then Cholesky
  check_finite(R, "R");
  check_same_size(R, n, "R");
  detail::check_exactly_symmetric(R, "R");
  check_psd(R, "R");

  GeneralSector<T> out;
  const Mat<T> X = P * A;  // A^T P = (P A)^T since P = P^T
  out.Omega = X + X.transpose() + R;  // (16); exactly symmetric: fl(a + b) = fl(b + a)
  Eigen::SelfAdjointEigenSolver<Mat<T>> eig(out.Omega, Eigen::ComputeEigenvectors);
  if (eig.info() != Eigen::Success) throw NumericalError("symmetric eigensolver did not converge (Omega)");
  out.eigenvalues = eig.eigenvalues();  // (18), ascending
  out.U = eig.eigenvectors();
  Vec<T> positive(n), negative(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T r = out.eigenvalues(i);
    positive(i) = r > 0 ? r : T(0);  // (|r_i| + r_i)/2, (19)
    negative(i) = r < 0 ? T(-r) : T(0);  // (|r_i| - r_i)/2, (20)
  }
  out.P1 = weighted_outer_sum(out.U, positive);  // (23) as resolved: P_i = U Pbar_i U^T
  out.P2 = weighted_outer_sum(out.U, negative);
  return out;
}

template <typename T>
GeneralSectorPoint<T> general_sector_point(const GeneralSector<T>& sector, const Vec<T>& x) {
  if (x.size() != sector.Omega.rows()) {
    throw InputError("wrong_dimension", "x",
                     "expected " + std::to_string(sector.Omega.rows()) + " entries (the size of A), got " +
                         std::to_string(x.size()));
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    using std::isfinite;
    if (!isfinite(x(i))) throw InputError("not_finite", "x[" + std::to_string(i) + "]", "value must be finite");
  }
  GeneralSectorPoint<T> p;
  p.s2 = x.dot(sector.P1 * x);      // (14)
  p.delta2 = x.dot(sector.P2 * x);  // (15)
  p.in_sector = p.s2 <= p.delta2;   // (13)
  return p;
}

#define IMSMC_GENERAL_SECTOR_INSTANTIATE(T)                                                      \
  template GeneralSector<T> general_sector<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&);     \
  template GeneralSectorPoint<T> general_sector_point<T>(const GeneralSector<T>&, const Vec<T>&);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SRC_GENERAL_SECTOR_IMPL_HPP
