// Matrix norms shared by the reference's iterations (expm scaling, Riccati convergence tests).
#ifndef IMSMC_REFERENCE_SRC_MATRIX_NORMS_HPP
#define IMSMC_REFERENCE_SRC_MATRIX_NORMS_HPP

#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference::internal {

/// ||X||_1 = max_j sum_i |X_ij| (maximum absolute column sum), at the scalar T.
template <typename T>
T norm1(const Mat<T>& X) {
  T best(0);
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    T col(0);
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      using std::abs;
      col += abs(X(i, j));
    }
    if (col > best) best = col;
  }
  return best;
}

}  // namespace imsmc::reference::internal

#endif  // IMSMC_REFERENCE_SRC_MATRIX_NORMS_HPP
