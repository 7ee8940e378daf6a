// Paper-2 discrete-time block control of the induction motor with the current-magnitude
// observer Im_hat and voltage saturation u0 (docs/equations.md [P2 steps]; derived
// torque factor c1 = (mu/alpha)(1 - a)). Stationary alpha-beta frame; units V, A, Wb, rad/s.
// psi_r is the reference of the SQUARED flux magnitude [Wb^2] ([P2 (5)-(8)]).
#ifndef IMSMC_PRODUCTION_BLOCK_CONTROL_HPP
#define IMSMC_PRODUCTION_BLOCK_CONTROL_HPP

#include <array>
#include <cmath>
#include <limits>

#include "imsmc/production/gains.hpp"
#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// Inputs of one block-control sample k (t = kT).
template <typename T>
struct BlockControlInput {
  T omega;                   ///< measured speed omega_k [rad/s]
  T i_alpha, i_beta;         ///< measured stator current i_k [A]
  T psi_alpha, psi_beta;     ///< Psi_k [Wb]: plant flux (kFullState) or observer psi_hat_k (kObserver)
  T TL;                      ///< T_L,k [N m]: plant load (kFullState) or TL_hat_k (kObserver)
  std::array<T, 3> omega_r;  ///< omega^r at t, t+T, t+2T [rad/s]
  std::array<T, 3> psi_r;    ///< psi^r (squared magnitude) at t, t+T, t+2T [Wb^2]
};

/// Outputs of one sample.
template <typename T>
struct BlockControlOutput {
  std::array<T, 2> u;     ///< applied voltage u_k (ZOH over [kT, (k+1)T)), ||u||_2 <= u0
  std::array<T, 2> u_eq;  ///< unsaturated equivalent control (sigma/T)(x2d_{k+1} - phi_k)
  std::array<T, 2> S;     ///< sliding variable S_k = z2_k = x2d_k - i_k (monitoring)
  T Im_hat_next;          ///< Im_hat_{k+1} = Im_hat_k + g (|i_k| - Im_hat_k)
  bool saturated;         ///< ||u_eq||_2 > u0
  Status status;          ///< kOk, kSaturated, or a fault (then u = u_eq = S = 0, state unchanged)
};

/// Block controller ([P2 steps], [P2 (15)]). The only state is Im_hat (0 after construction and reset()).
/// In kObserver mode the caller feeds the FluxLoadObserver's estimates psi_hat_k, TL_hat_k
/// (taken before that observer's own update for sample k) as psi and TL.
///
/// Error budget. Every operation below is annotated with its first-order rounding-error rule
/// (u = eps_T/2; E(x) an absolute error bound of x; gains are exact, their rounding to T is
/// one more relative u on each coefficient). The rules are the running error analysis of the
/// exact operation sequence: a sum/difference adds u|result|, a product a*b adds
/// |a|E(b) + |b|E(a) + u|a b|, 1/x adds E(x)/x^2 + u/|x|, sqrt(x) adds E(x)/(2 sqrt x) + u sqrt x,
/// cos/sin (internal::sincos, <= 2u relative) add 2u|.| + E(angle). The differential tests evaluate these rules
/// along the reference's intermediates to obtain each tolerance. The dominant amplifications:
/// 1/|Psi|^2 and 1/|Psi_{k+1}|^2 in x2d, x2d1 (relative errors of psi, psi1 pass through
/// unchanged), and sigma/T ~ 56 on x2d1 - phi (cancellation when the loop is near deadbeat).
template <typename T>
class BlockControl {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");

 public:
  using Gains = BlockControlGains<T>;
  using Input = BlockControlInput<T>;
  using Output = BlockControlOutput<T>;

  explicit BlockControl(const Gains& g, T im_hat0 = T(0)) noexcept
      : gains_(g), gains_status_(g.validate()), im_hat0_(im_hat0), im_hat_(im_hat0) {}

  Output step(const Input& in) noexcept {
    if (gains_status_ != Status::kOk) return safe(gains_status_);
    // Non-finite inputs are detected at the fault exits below, not up front: every input
    // reaches a tested quantity (psi, psi psi1, or u_eq, x2d, Im_hat_{k+1}) through +, -, *
    // and sqrt only, and these map a NaN or +-Inf operand to a NaN or +-Inf result whatever
    // the other operand is (0 * Inf = NaN); so a finite, accepted sample had finite inputs,
    // and fault() names a non-finite input before any fault it caused. The one transcendental
    // on the way, internal::sincos, returns NaN for a non-finite angle without calling libm.
    const Gains& g = gains_;
    const T w = in.omega, ia = in.i_alpha, ib = in.i_beta, pa = in.psi_alpha, pb = in.psi_beta;

    // 2: Im_hat_{k+1}. E(i2) <= gamma_2 i2; E(sqrt i2) <= (gamma_2/2 + u) |i|;
    //    E(imh_next) <= gamma_3 (|imh| + g |i| + g |imh|) + g E(|i|).
    const T i2 = ia * ia + ib * ib;
    const T imh_next = im_hat_ + g.g * (std::sqrt(i2) - im_hat_);
    // 3: tau = i^T J Psi = i_b psi_a - i_a psi_b: E(tau) <= gamma_2 (|i_b psi_a| + |i_a psi_b|).
    const T tau = ib * pa - ia * pb;
    // 4: omega_{k+1} = (w + c1 tau) - (T/J) TL: E(w1) <= gamma_3 (|w| + |c1 tau| + |load_w|) + c1 E(tau).
    const T load_w = g.T_over_J * in.TL;
    const T w1 = w + g.c1 * tau - load_w;
    // 5: rotation angle np dtheta (full state, [P2 (4)]) or np T w (observer, G_k):
    //    E(angle) <= np (gamma_4 (|T w| + |c_th tau| + |c_L TL|) + c_th E(tau)) resp. u |angle|.
    const T angle = (g.mode == BlockControlMode::kFullState)
                        ? g.np * (g.T_s * w + g.c_theta * tau - g.c_load_theta * in.TL)
                        : g.npT * w;
    // 6: Psi_{k+1} = R(angle) q, q = a Psi + (1-a) M i; one sincos per step.
    //    E(q_x) <= gamma_2 (|a psi_x| + |m_i i_x|); E(p1) <= gamma_2 (|c qa| + |s qb|)
    //    + (|qa| + |qb|)(2u + E(angle)) + |c| E(qa) + |s| E(qb).
    const T qa = g.a * pa + g.m_i * ia;
    const T qb = g.a * pb + g.m_i * ib;
    T c, s;
    internal::sincos(angle, c, s);  // <= 2u relative each
    const T p1a = c * qa - s * qb;
    const T p1b = s * qa + c * qb;
    // 7: psi = |Psi|^2; psi1 = |Psi_{k+1}|^2 = |q|^2 (rotation-invariant: no sincos error).
    //    E(psi) <= gamma_2 psi; E(psi1) <= gamma_2 psi1 + 2 (|qa| E(qa) + |qb| E(qb)).
    const T psi = pa * pa + pb * pb;
    const T psi1 = qa * qa + qb * qb;
    if (!(psi >= g.psi2_min && psi1 >= g.psi2_min)) return fault(in, Status::kFluxTooSmall);
    // 1/psi and 1/psi1 from ONE division: r = 1/(psi psi1), inv_psi = psi1 r, inv_psi1 = psi r.
    // Relative error gamma_3 each (the computed psi1 cancels exactly in psi1/(psi psi1)).
    const T prod = psi * psi1;
    if (!(prod <= std::numeric_limits<T>::max())) return fault(in, Status::kOverflow);
    const T r = T(1) / prod;
    const T inv_psi = psi1 * r, inv_psi1 = psi * r;

    // 8-10: v = -f1 + K1 z1; x2d = (1/psi) W(Psi) diag(1/c1, 1/c2) v; S = x2d - i.
    //    E(v0) <= gamma_3 (k1 (|w| + |wr0|) + |w| + |load_w| + |wr1|) + E(load_w);
    //    E(v1) <= gamma_4 (k2 (psi + |psr0|) + a2 psi + m2 i2 + |psr1|) + (k2 + a2) E(psi) + m2 E(i2);
    //    E(x2d) <= inv_psi (gamma_3 (|pa wv1| + |pb w0|) + |pa| E(wv1) + |pb| E(w0)) + (gamma_3 + E(psi)/psi) |x2d|.
    const T v0 = g.k1 * (w - in.omega_r[0]) - ((w - load_w) - in.omega_r[1]);
    const T v1 = g.k2 * (psi - in.psi_r[0]) - ((g.a2 * psi + g.m2 * i2) - in.psi_r[1]);
    const T w0 = v0 * g.inv_c1, wv1 = v1 * g.inv_c2;
    const T x2d_a = inv_psi * (pa * wv1 - pb * w0);
    const T x2d_b = inv_psi * (pa * w0 + pb * wv1);

    // 11-13: one step ahead, with |i_{k+1}|^2 replaced by Im_hat_{k+1}^2; the same rules with
    //    w1, psi1, Psi_{k+1} and E(imh_next^2) <= 2 |imh_next| E(imh_next) + u imh_next^2.
    const T vb0 = g.k1 * (w1 - in.omega_r[1]) - ((w1 - load_w) - in.omega_r[2]);
    const T vb1 = g.k2 * (psi1 - in.psi_r[1]) - ((g.a2 * psi1 + g.m2 * (imh_next * imh_next)) - in.psi_r[2]);
    const T wb0 = vb0 * g.inv_c1, wb1 = vb1 * g.inv_c2;
    const T x2d1_a = inv_psi1 * (p1a * wb1 - p1b * wb0);
    const T x2d1_b = inv_psi1 * (p1a * wb0 + p1b * wb1);

    // 14: phi_k = (1 - T gamma) i + T alpha beta Psi - T np beta w J Psi:
    //    E(phi_x) <= gamma_4 (|phi_ii i_x| + |phi_ipsi psi_x| + |w_psi psi_y|).
    const T w_psi = g.phi_wpsi * w;
    const T phi_a = g.phi_ii * ia + g.phi_ipsi * pa + w_psi * pb;
    const T phi_b = g.phi_ii * ib + g.phi_ipsi * pb - w_psi * pa;

    // 15: u_eq = (sigma/T)(x2d_{k+1} - phi_k)  (deadbeat: i_{k+1} = x2d_{k+1}):
    //    E(ueq_x) <= (sigma/T)(E(x2d1_x) + E(phi_x)) + gamma_2 |ueq_x|.
    const T ueq_a = g.sigma_over_T * (x2d1_a - phi_a);
    const T ueq_b = g.sigma_over_T * (x2d1_b - phi_b);

    // 16: saturation u = u0 u_eq/||u_eq||. n2 has relative error gamma_2; the scale
    // u0/sqrt(n2) relative gamma_3 + 1/2 gamma_2, so ||u|| <= u0 (1 + gamma_4) and the
    // direction of u is that of the computed u_eq up to u per component.
    if (!internal::all_finite(ueq_a, ueq_b, x2d_a, x2d_b, imh_next)) return fault(in, Status::kOverflow);
    const T n2 = ueq_a * ueq_a + ueq_b * ueq_b;
    Output out{{ueq_a, ueq_b}, {ueq_a, ueq_b}, {x2d_a - ia, x2d_b - ib}, imh_next, false, Status::kOk};
    if (n2 > g.u0_sq) {
      // n2 = +Inf (|u_eq| beyond sqrt(max)) falls back to the overflow-free hypot.
      const T norm = IMSMC_PRODUCTION_LIKELY(n2 <= std::numeric_limits<T>::max()) ? std::sqrt(n2)
                                                                                  : hypot_cold(ueq_a, ueq_b);
      const T scale = g.u0 / norm;
      out.u = {ueq_a * scale, ueq_b * scale};
      out.saturated = true;
      out.status = Status::kSaturated;
    }
    im_hat_ = imh_next;
    return out;
  }

  /// Im_hat := its initial value (0 by default, [P2 scenario]).
  void reset() noexcept { im_hat_ = im_hat0_; }
  T im_hat() const noexcept { return im_hat_; }
  void set_im_hat(T v) noexcept { im_hat_ = v; }
  Status gains_status() const noexcept { return gains_status_; }
  const Gains& gains() const noexcept { return gains_; }

 private:
  // The fault paths are out of line and cold: the hot path keeps its registers.
  [[gnu::noinline, gnu::cold]] static T hypot_cold(T a, T b) noexcept { return std::hypot(a, b); }

  /// A fault found on the way; a non-finite input is reported as such, whatever it caused.
  [[gnu::noinline, gnu::cold]] Output fault(const Input& in, Status st) const noexcept {
    const bool inputs_finite =
        internal::all_finite(in.omega, in.i_alpha, in.i_beta, in.psi_alpha, in.psi_beta, in.TL,
                             in.omega_r[0], in.omega_r[1], in.omega_r[2], in.psi_r[0],
                             in.psi_r[1], in.psi_r[2]);
    return safe(inputs_finite ? st : Status::kNonFiniteInput);
  }

  [[gnu::noinline, gnu::cold]] Output safe(Status st) const noexcept {
    return Output{{T(0), T(0)}, {T(0), T(0)}, {T(0), T(0)}, im_hat_, false, st};
  }

  Gains gains_;
  Status gains_status_;
  T im_hat0_;
  T im_hat_;
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_BLOCK_CONTROL_HPP
