// Clarke/Park transforms and the paper-1 field-orientation relations ([P1 (1)], [P1 (2)-(4)]).
// Frames: abc phase quantities, stationary alpha-beta, rotating dq at angle theta (d axis
// along theta). Rotation R(theta) = [[c, -s], [s, c]]; park = R(-theta), inverse_park = R(theta).
#ifndef IMSMC_PRODUCTION_TRANSFORMS_HPP
#define IMSMC_PRODUCTION_TRANSFORMS_HPP

#include <cmath>

#include "imsmc/production/gains.hpp"
#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// A pair of components in a two-axis frame: [alpha, beta] or [d, q].
template <typename T>
using Vec2 = Vector<T, 2>;

/// cos/sin of one angle, computed once (one sincos) and reused by park/inverse_park.
/// Error: glibc sin/cos (float and double) are within 1 ulp, i.e. |c^ - c| <= 2u |c|.
template <typename T>
struct Rotation {
  T c, s;
  static Rotation from_angle(T theta) noexcept { return Rotation{std::cos(theta), std::sin(theta)}; }
  /// R(theta) v: [c v0 - s v1, s v0 + c v1]; each component <= gamma_2 (|c v0| + |s v1|) + the
  /// sincos error 2u(|c v0| + |s v1|).
  Vec2<T> apply(const Vec2<T>& v) const noexcept { return {c * v[0] - s * v[1], s * v[0] + c * v[1]}; }
  /// R(-theta) v = R(theta)^T v.
  Vec2<T> apply_inverse(const Vec2<T>& v) const noexcept { return {c * v[0] + s * v[1], c * v[1] - s * v[0]}; }
};

/// Amplitude-invariant Clarke transform (paper 2's convention, mu carries the 3/2):
/// alpha = (2 a - b - c)/3, beta = (b - c)/sqrt(3). For a + b + c = 0, alpha = a.
/// Error: alpha <= gamma_3 (2|a| + |b| + |c|)/3, beta <= gamma_2 |b - c|/sqrt 3.
template <typename T>
constexpr Vec2<T> clarke(T a, T b, T c) noexcept {
  constexpr T kThird = T(1) / T(3);
  constexpr T kInvSqrt3 = T(0.57735026918962576450914878050195745564760175127013L);
  return {(T(2) * a - b - c) * kThird, (b - c) * kInvSqrt3};
}

/// Inverse amplitude-invariant Clarke (zero-sequence 0): a = alpha, b,c = -alpha/2 +- sqrt(3)/2 beta.
template <typename T>
constexpr Vector<T, 3> inverse_clarke(const Vec2<T>& ab) noexcept {
  constexpr T kHalfSqrt3 = T(0.86602540378443864676372317075293618347140262690519L);
  const T h = T(-0.5) * ab[0], k = kHalfSqrt3 * ab[1];
  return {ab[0], h + k, h - k};
}

/// Power-invariant Clarke (paper 1's sqrt(2/3) convention: no 3/2 in the torque):
/// alpha = sqrt(2/3)(a - (b + c)/2), beta = (b - c)/sqrt(2).
template <typename T>
constexpr Vec2<T> clarke_power_invariant(T a, T b, T c) noexcept {
  constexpr T kSqrt2Over3 = T(0.81649658092772603273242802490196379732198249355222L);
  constexpr T kInvSqrt2 = T(0.70710678118654752440084436210484903928483593768847L);
  return {kSqrt2Over3 * (a - T(0.5) * (b + c)), kInvSqrt2 * (b - c)};
}

/// Park: dq = R(-theta) alpha-beta.
template <typename T>
Vec2<T> park(const Vec2<T>& ab, const Rotation<T>& r) noexcept { return r.apply_inverse(ab); }
template <typename T>
Vec2<T> park(const Vec2<T>& ab, T theta) noexcept { return Rotation<T>::from_angle(theta).apply_inverse(ab); }
/// Inverse Park: alpha-beta = R(theta) dq.
template <typename T>
Vec2<T> inverse_park(const Vec2<T>& dq, const Rotation<T>& r) noexcept { return r.apply(dq); }
template <typename T>
Vec2<T> inverse_park(const Vec2<T>& dq, T theta) noexcept { return Rotation<T>::from_angle(theta).apply(dq); }

/// Paper-1 field-orientation relations ([P1 (2)-(4)]), with psi_dr = psi_r*:
///   ids* = psi_r*/Lm,  iqs* = Lr Te*/(np Lm psi_r*),  w_sg = (Lm/Tr) iqs*/psi_r*,
///   w_s = np w_m + w_sg,  theta_s+ = theta_s + T w_s (wrapped to [-pi, pi)).
template <typename T>
struct FieldOrientationGains {
  static_assert(internal::kIsGainsScalar<T>, "a floating scalar (the cores take float or double)");
  T ids_ref{};         ///< psi_r*/Lm [A]
  T iqs_per_torque{};  ///< Lr/(np Lm psi_r*) [A/(N m)]
  T slip_per_iqs{};    ///< Lm Rr/(Lr psi_r*) = (Lm/Tr)/psi_r* [rad/s per A]
  T np{};              ///< pole pairs
  T T_s{};             ///< integration step of theta_s [s]
  template <typename Self, typename Fn>
  static constexpr void visit_fields(Self& g, Fn&& f) {  // the field list (for_each_field)
    f("ids_ref", g.ids_ref), f("iqs_per_torque", g.iqs_per_torque), f("slip_per_iqs", g.slip_per_iqs), f("np", g.np), f("T_s", g.T_s);
  }

  constexpr Status validate() const noexcept {
    if (!internal::all_finite(ids_ref, iqs_per_torque, slip_per_iqs, np, T_s)) {
      return Status::kInvalidGains;
    }
    if (!(np > T(0) && T_s > T(0))) return Status::kInvalidGains;
    return Status::kOk;
  }

  /// From Lm, Lr [H], Rr [ohm], np, psi_r* [Wb] > 0 and the step T [s] > 0.
  template <typename D, typename L = long double>
  static BuildResult<FieldOrientationGains> from_motor(D Lm, D Lr, D Rr, D np_in, D psi_r_ref,
                                                       D T_in) noexcept {
    FieldOrientationGains g{};
    const L lm = Lm, lr = Lr, rr = Rr, np = np_in, psi = psi_r_ref;
    if (!(internal::all_finite(lm, lr, rr, np, psi, static_cast<L>(T_in)) && lm > 0 && lr > 0 &&
          rr > 0 && np > 0 && psi > 0 && T_in > 0)) {
      return {g, Status::kInvalidGains};
    }
    g.ids_ref = static_cast<T>(psi / lm);
    g.iqs_per_torque = static_cast<T>(lr / (np * lm * psi));
    g.slip_per_iqs = static_cast<T>(lm * rr / (lr * psi));
    g.np = static_cast<T>(np);
    g.T_s = static_cast<T>(T_in);
    return {g, g.validate()};
  }
};

/// Paper-1 indirect field orientation (eqs. 2-4): from the torque reference Te* and the
/// measured mechanical speed, the current references, slip and the frame angle theta_s,
/// integrated by forward Euler theta_s+ = theta_s + T w_s and wrapped to [-pi, pi).
template <typename T>
class FieldOrientation {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");

 public:
  using Gains = FieldOrientationGains<T>;
  struct Output {
    T ids_ref;  ///< psi_r*/Lm [A]
    T iqs_ref;  ///< Lr Te*/(np Lm psi_r*) [A]
    T omega_sg; ///< slip (Lm/Tr) iqs*/psi_r* [rad/s]
    T omega_s;  ///< frame speed np w_m + w_sg [rad/s]
    T theta_s;  ///< frame angle at this sample (before the update) [rad], in [-pi, pi)
    Status status;
  };

  explicit FieldOrientation(const Gains& g, T theta0 = T(0)) noexcept
      : gains_(g), gains_status_(g.validate()), theta0_(theta0), theta_(theta0) {}

  /// Error: iqs* one product (u), slip two products (gamma_2 relative), omega_s <= gamma_3
  /// (|np w_m| + |w_sg|) + slip error; theta_s accumulates one rounding per step plus the
  /// wrap (the subtraction of the rounded 2 pi: <= 2u |theta| per wrap).
  Output step(T torque_ref, T omega_m) noexcept {
    if (gains_status_ != Status::kOk) return Output{T(0), T(0), T(0), T(0), T(0), gains_status_};
    if (!internal::all_finite(torque_ref, omega_m)) {
      return Output{T(0), T(0), T(0), T(0), T(0), Status::kNonFiniteInput};
    }
    constexpr T kPi = T(3.14159265358979323846264338327950288L);
    constexpr T kTwoPi = T(6.28318530717958647692528676655900577L);
    const T iqs = gains_.iqs_per_torque * torque_ref;
    const T slip = gains_.slip_per_iqs * iqs;
    const T ws = gains_.np * omega_m + slip;
    if (!internal::all_finite(iqs, slip, ws)) return Output{T(0), T(0), T(0), T(0), T(0), Status::kOverflow};
    const Output out{gains_.ids_ref, iqs, slip, ws, theta_, Status::kOk};
    T th = theta_ + gains_.T_s * ws;
    if (th >= kPi || th < -kPi) th -= kTwoPi * std::floor((th + kPi) / kTwoPi);
    theta_ = th;
    return out;
  }

  void reset() noexcept { theta_ = theta0_; }
  T theta() const noexcept { return theta_; }
  void set_theta(T theta) noexcept { theta_ = theta; }
  Status gains_status() const noexcept { return gains_status_; }

 private:
  Gains gains_;
  Status gains_status_;
  T theta0_;
  T theta_;
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_TRANSFORMS_HPP
