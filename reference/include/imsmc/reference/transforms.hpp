// Clarke/Park transforms and plane rotations shared by the motor models of both papers.
//
// Conventions: two-phase vectors are (alpha, beta) in the stator-fixed frame or (d, q) in a
// rotating frame; angles are electrical [rad]; R(phi) = [[cos phi, -sin phi], [sin phi, cos phi]]
// rotates counter-clockwise and J = R(pi/2) = [[0, -1], [1, 0]] (paper 2's J).
// Paper 2 uses the amplitude-invariant Clarke transform (its mu carries the factor 3/2);
// paper 1 uses the power-invariant one (no 3/2 in the torque), [P1 (1)].
#ifndef IMSMC_REFERENCE_TRANSFORMS_HPP
#define IMSMC_REFERENCE_TRANSFORMS_HPP

namespace imsmc::reference {

/// A two-component vector of the plane (alpha-beta or d-q components, any unit).
template <typename T>
struct Planar {
  T x, y;
};

/// Three phase quantities (a, b, c), any unit.
template <typename T>
struct ThreePhase {
  T a, b, c;
};

/// R(phi) v, a counter-clockwise rotation by phi [rad].
template <typename T>
Planar<T> rotate(const Planar<T>& v, const T& phi);

/// J v = (-v.y, v.x), i.e. R(pi/2) v, exactly.
template <typename T>
Planar<T> rotate_quarter(const Planar<T>& v);

/// v^T J w = v.y w.x - v.x w.y.
/// For paper 2: I^T J Psi = i_beta psi_alpha - i_alpha psi_beta (the torque product tau).
template <typename T>
T cross_J(const Planar<T>& v, const Planar<T>& w);

/// Amplitude-invariant Clarke transform: alpha = (2/3)(a - b/2 - c/2), beta = (b - c)/sqrt(3).
/// A balanced set of amplitude A maps to a vector of length A.
template <typename T>
Planar<T> clarke_amplitude_invariant(const ThreePhase<T>& abc);
/// Inverse of clarke_amplitude_invariant for zero-sequence-free phases (a + b + c = 0).
template <typename T>
ThreePhase<T> inverse_clarke_amplitude_invariant(const Planar<T>& ab);

/// Power-invariant Clarke transform: sqrt(3/2) times the amplitude-invariant one, so that
/// v_a i_a + v_b i_b + v_c i_c = v_alpha i_alpha + v_beta i_beta (zero-sequence free).
template <typename T>
Planar<T> clarke_power_invariant(const ThreePhase<T>& abc);
template <typename T>
ThreePhase<T> inverse_clarke_power_invariant(const Planar<T>& ab);

/// Park transform into a frame at electrical angle theta_s: (d, q) = R(-theta_s) (alpha, beta).
template <typename T>
Planar<T> park(const Planar<T>& alpha_beta, const T& theta_s);
/// Inverse Park transform: (alpha, beta) = R(theta_s) (d, q).
template <typename T>
Planar<T> inverse_park(const Planar<T>& dq, const T& theta_s);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_TRANSFORMS_HPP
