// Design records of the PR-sector laws (paper 1 secs. 4-5; [P1 (40)], [P1 (47)]): what the
// design core computes from a spec and what the laws, the proofs and the gains emitter consume.
#ifndef IMSMC_REFERENCE_DESIGN_RECORDS_HPP
#define IMSMC_REFERENCE_DESIGN_RECORDS_HPP

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::reference {

/// Continuous PR-sector design (eqs. 30, 39, 40). n = state dimension.
template <typename T>
struct ContinuousSectorDesign {
  ContinuousSectorSpec<T> spec;
  Mat<T> P;      ///< n x n, CARE (30): A^T P + P A - P B B^T P + Q = 0, P > 0
  RowVec<T> S;   ///< 1 x n, S = B^T P (switching function s = S x)
  T SB;          ///< S B = B^T P B > 0
  Mat<T> Delta;  ///< n x n, Delta = r Q (delta^2 = x^T Delta x)
  Mat<T> R;      ///< n x n, R = (1 - r) Q
  T K0;          ///< minimal K0 of inequality (40): max(0, -lambda_min(N, Q)) / (2 alpha^2 r)
  T K_min;       ///< max(SB/2, K0)
  bool K_ok = false;  ///< K > K_min (the sufficient condition of the reconstructed theorem)
  T riccati_residual;  ///< ||A^T P + P A - P B B^T P + Q||_F / (||A^T P||_F + ||P A||_F + ||P B B^T P||_F + ||Q||_F)
};

/// Discrete PR-sector design (eq. 47 and sec. 5). Phi = e^{A Ts}, Gamma = int_0^Ts e^{A t} dt B.
template <typename T>
struct DiscreteSectorDesign {
  DiscreteSectorSpec<T> spec;
  Mat<T> Phi;    ///< n x n
  Mat<T> Gamma;  ///< n x 1
  Mat<T> P;      ///< n x n, DARE (47) with unit input weight
  RowVec<T> S;   ///< 1 x n, S_d = Gamma^T P Phi / sqrt(1 + Gamma^T P Gamma)
  T SGamma;      ///< S_d Gamma
  Mat<T> Delta;  ///< r Q
  Mat<T> R;      ///< (1 - r) Q
  T riccati_residual;  ///< relative Frobenius residual of (47)
};

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_DESIGN_RECORDS_HPP
