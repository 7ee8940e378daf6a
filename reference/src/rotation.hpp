// The plane rotation matrix of the paper-2 transcriptions (not installed): block_control.cc
// rotates the predicted flux by it ([P2 (4)]), observers.cc forms the observer's G ([P2 (15)]).
#ifndef IMSMC_REFERENCE_SRC_ROTATION_HPP
#define IMSMC_REFERENCE_SRC_ROTATION_HPP

#include <Eigen/Core>
#include <cmath>

namespace imsmc::reference::detail {

/// R(phi) = [[cos phi, -sin phi], [sin phi, cos phi]], phi [rad].
template <typename T>
Eigen::Matrix<T, 2, 2> rotation(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle);
  const T s = sin(angle);
  Eigen::Matrix<T, 2, 2> R;
  R << c, -s, s, c;
  return R;
}

}  // namespace imsmc::reference::detail

#endif  // IMSMC_REFERENCE_SRC_ROTATION_HPP
