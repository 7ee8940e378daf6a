// Template bodies of sector_design.hpp, included once per scalar by sector_design.cc,
// sector_design_mp50.cc and sector_design_mpdyn.cc.
#ifndef IMSMC_REFERENCE_SRC_SECTOR_DESIGN_IMPL_HPP
#define IMSMC_REFERENCE_SRC_SECTOR_DESIGN_IMPL_HPP

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Householder>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/riccati.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::reference {

template <typename T>
T controllability_margin(const Mat<T>& A, const Mat<T>& b) {
  const Eigen::Index n = A.rows();
  using std::abs;
  if (b.norm() == 0) return T(0);
  if (n == 1) return std::numeric_limits<T>::infinity();
  Vec<T> v = b.col(0);
  Vec<T> essential(n - 1);
  T tau, beta;
  v.makeHouseholder(essential, tau, beta);  // (I - tau w w^T) b = beta e1, w = [1; essential]
  Mat<T> A1 = A;
  Vec<T> workspace(n);
  A1.applyHouseholderOnTheLeft(essential, tau, workspace.data());
  A1.applyHouseholderOnTheRight(essential, tau, workspace.data());
  // The Hessenberg reflectors act on rows/columns 1..n-1, so they keep b's image at beta e1.
  const Mat<T> H = Eigen::HessenbergDecomposition<Mat<T>>(A1).matrixH();
  const T scale = A.norm();
  if (scale == 0) return T(0);
  T margin = std::numeric_limits<T>::infinity();
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const T h = abs(H(k + 1, k)) / scale;
    if (h < margin) margin = h;
  }
  return margin;
}

template <typename T>
void check_controllable(const Mat<T>& A, const Mat<T>& b, const std::string& field) {
  // The reflections are backward stable: the computed H is exact for A + E with
  // ||E||_F <= c n u ||A||_F (c small); 64 n u is well above that rounding level, so a
  // subdiagonal below it cannot be told from zero at working precision.
  const T threshold = T(64) * T(static_cast<int>(A.rows())) * unit_roundoff<T>();
  const T margin = controllability_margin(A, b);
  if (!(margin > threshold)) {
    throw InputError("uncontrollable", field,
                     "the pair is not controllable at working precision (staircase margin " +
                         to_decimal(margin, 3) + " <= " + to_decimal(threshold, 3) +
                         "); the sector laws need a controllable pair");
  }
}

template <typename T>
T generalized_lambda_min(const Mat<T>& N, const Mat<T>& Q) {
  Eigen::LLT<Mat<T>> llt(Q);
  if (llt.info() != Eigen::Success) {
    throw InputError("not_positive_definite", "Q", "must be symmetric positive definite");
  }
  const auto L = llt.matrixL();
  const Mat<T> Y = L.solve(N);                         // L^{-1} N
  Mat<T> M = L.solve(Y.transpose()).transpose();       // L^{-1} N L^{-T}
  const Mat<T> Mt = M.transpose();
  M = (M + Mt) / T(2);
  Eigen::SelfAdjointEigenSolver<Mat<T>> eig(M, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) throw NumericalError("symmetric eigensolver did not converge");
  return eig.eigenvalues()(0);  // ascending order
}

// The start of both designs: the spec validated with (A, B) controllable, and the record
// holding the spec and the split of Q, Delta = r Q and R = (1 - r) Q ([P1 (30)], [P1 (47)]).
template <typename Design, typename Spec>
Design design_record(const Spec& spec) {
  using T = decltype(spec.r);  // the spec's scalar
  validate(spec);
  check_controllable(spec.A, spec.B, "B");
  Design d;
  d.spec = spec;
  d.Delta = spec.r * spec.Q;
  d.R = (T(1) - spec.r) * spec.Q;
  return d;
}

// P and its residual from the CARE (continuous) or DARE (discrete) solution into the record.
template <typename Design, typename T>
void keep_riccati_solution(Design& d, RiccatiSolution<T> solution) {
  d.P = std::move(solution.P);
  d.riccati_residual = solution.residual;
}

template <typename T>
ContinuousSectorDesign<T> design_continuous_sector(const ContinuousSectorSpec<T>& spec) {
  auto d = design_record<ContinuousSectorDesign<T>>(spec);
  keep_riccati_solution(d, care(spec.A, spec.B, spec.Q));
  d.S = spec.B.transpose() * d.P;  // eq. (39): s = S x
  d.SB = (d.S * spec.B)(0, 0);
  // Inequality (40): 2 K0 alpha^2 r Q + N > 0 with N = S^T S A + A^T S^T S (= d(s^2)/dt at u = 0).
  const RowVec<T> SA = d.S * spec.A;
  const Mat<T> N = d.S.transpose() * SA + SA.transpose() * d.S;
  const T lambda_min = generalized_lambda_min(N, spec.Q);
  using std::max;
  d.K0 = max(T(0), T(-lambda_min)) / (T(2) * spec.alpha * spec.alpha * spec.r);
  d.K_min = max(T(d.SB / T(2)), d.K0);
  d.K_ok = spec.K > d.K_min;
  return d;
}

template <typename T>
DiscreteSectorDesign<T> design_discrete_sector(const DiscreteSectorSpec<T>& spec) {
  auto d = design_record<DiscreteSectorDesign<T>>(spec);
  Zoh<T> discrete = zoh(spec.A, spec.B, spec.Ts);
  d.Phi = std::move(discrete.Phi);
  d.Gamma = std::move(discrete.Gamma);
  check_controllable(d.Phi, d.Gamma, "Ts");
  keep_riccati_solution(d, dare(d.Phi, d.Gamma, spec.Q));
  using std::sqrt;
  const T g = (d.Gamma.transpose() * d.P * d.Gamma)(0, 0);
  d.S = (d.Gamma.transpose() * d.P * d.Phi) / T(sqrt(T(1) + g));  // S_d, [P1 (47)]
  d.SGamma = (d.S * d.Gamma)(0, 0);
  return d;
}

#define IMSMC_SECTOR_DESIGN_INSTANTIATE(T)                                                  \
  template ContinuousSectorDesign<T> design_continuous_sector<T>(const ContinuousSectorSpec<T>&); \
  template DiscreteSectorDesign<T> design_discrete_sector<T>(const DiscreteSectorSpec<T>&);   \
  template T controllability_margin<T>(const Mat<T>&, const Mat<T>&);                         \
  template void check_controllable<T>(const Mat<T>&, const Mat<T>&, const std::string&);      \
  template T generalized_lambda_min<T>(const Mat<T>&, const Mat<T>&);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SRC_SECTOR_DESIGN_IMPL_HPP
