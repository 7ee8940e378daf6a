// Clarke/Park transforms and plane rotations (transforms.hpp).
#include "imsmc/reference/transforms.hpp"

#include <cmath>

#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference {

template <typename T>
Planar<T> rotate(const Planar<T>& v, const T& phi) {
  using std::cos;
  using std::sin;
  const T c = cos(phi);
  const T s = sin(phi);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

template <typename T>
Planar<T> rotate_quarter(const Planar<T>& v) {
  return {-v.y, v.x};
}

template <typename T>
T cross_J(const Planar<T>& v, const Planar<T>& w) {
  return v.y * w.x - v.x * w.y;
}

template <typename T>
Planar<T> clarke_amplitude_invariant(const ThreePhase<T>& abc) {
  using std::sqrt;
  return {T(2) / T(3) * (abc.a - abc.b / T(2) - abc.c / T(2)), (abc.b - abc.c) / sqrt(T(3))};
}

template <typename T>
ThreePhase<T> inverse_clarke_amplitude_invariant(const Planar<T>& ab) {
  using std::sqrt;
  const T h = sqrt(T(3)) / T(2) * ab.y;
  return {ab.x, -ab.x / T(2) + h, -ab.x / T(2) - h};
}

template <typename T>
Planar<T> clarke_power_invariant(const ThreePhase<T>& abc) {
  using std::sqrt;
  const T k = sqrt(T(3) / T(2));
  const Planar<T> v = clarke_amplitude_invariant(abc);
  return {k * v.x, k * v.y};
}

template <typename T>
ThreePhase<T> inverse_clarke_power_invariant(const Planar<T>& ab) {
  using std::sqrt;
  const T k = sqrt(T(2) / T(3));
  return inverse_clarke_amplitude_invariant(Planar<T>{k * ab.x, k * ab.y});
}

template <typename T>
Planar<T> park(const Planar<T>& alpha_beta, const T& theta_s) {
  return rotate(alpha_beta, T(-theta_s));
}

template <typename T>
Planar<T> inverse_park(const Planar<T>& dq, const T& theta_s) {
  return rotate(dq, theta_s);
}

#define IMSMC_TRANSFORMS_INSTANTIATE(T)                                               \
  template Planar<T> rotate<T>(const Planar<T>&, const T&);                           \
  template Planar<T> rotate_quarter<T>(const Planar<T>&);                             \
  template T cross_J<T>(const Planar<T>&, const Planar<T>&);                          \
  template Planar<T> clarke_amplitude_invariant<T>(const ThreePhase<T>&);             \
  template ThreePhase<T> inverse_clarke_amplitude_invariant<T>(const Planar<T>&);     \
  template Planar<T> clarke_power_invariant<T>(const ThreePhase<T>&);                 \
  template ThreePhase<T> inverse_clarke_power_invariant<T>(const Planar<T>&);         \
  template Planar<T> park<T>(const Planar<T>&, const T&);                             \
  template Planar<T> inverse_park<T>(const Planar<T>&, const T&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_TRANSFORMS_INSTANTIATE)

}  // namespace imsmc::reference
