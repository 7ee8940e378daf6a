// Paper-2 reduced-order flux / load-torque observer (eq. 15 with c1; [P2 (15)]).
// Stationary alpha-beta frame; inputs: measured speed omega_k [rad/s] and current i_k [A].
#ifndef IMSMC_PRODUCTION_FLUX_LOAD_OBSERVER_HPP
#define IMSMC_PRODUCTION_FLUX_LOAD_OBSERVER_HPP

#include <cmath>

#include "imsmc/production/gains.hpp"
#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// Observer estimates at one sample.
template <typename T>
struct FluxLoadEstimate {
  T omega_hat;      ///< speed estimate [rad/s]
  T TL_hat;         ///< load-torque estimate [N m]
  T psi_hat_alpha;  ///< rotor-flux estimate [Wb]
  T psi_hat_beta;
};

/// w_hat+   = omega + c1 (i_b psi_hat_a - i_a psi_hat_b) - (T/J) TL_hat + l1 (omega - w_hat)
/// TL_hat+  = TL_hat + l2 (omega - w_hat)
/// psi_hat+ = G_k (a psi_hat + (1-a) M i),  G_k = R(np T omega)
/// Error dynamics (exact arithmetic): e_psi+ = a G_k e_psi, so |e_psi| shrinks by a per step.
template <typename T>
class FluxLoadObserver {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");

 public:
  using Gains = FluxLoadObserverGains<T>;
  using Estimate = FluxLoadEstimate<T>;
  struct Output {
    Estimate next;  ///< estimates for sample k+1 (the unchanged estimates on a fault)
    Status status;
  };

  /// Paper-2 initial estimates ([P2 scenario]): omega_hat = TL_hat = 0, psi_hat = (0.001, 0.001) Wb.
  static constexpr Estimate kPaperInitial{T(0), T(0), T(0.001), T(0.001)};

  explicit FluxLoadObserver(const Gains& g, const Estimate& initial = kPaperInitial) noexcept
      : gains_(g), gains_status_(g.validate()), initial_(initial), est_(initial) {}

  /// Advances the estimates with the measurements of sample k. On a fault nothing moves.
  Output step(T omega, T i_alpha, T i_beta) noexcept {
    if (gains_status_ != Status::kOk) return Output{est_, gains_status_};
    if (!internal::all_finite(omega, i_alpha, i_beta)) return Output{est_, Status::kNonFiniteInput};
    const Estimate n = advance(gains_, est_, omega, i_alpha, i_beta);
    if (!internal::all_finite(n.omega_hat, n.TL_hat, n.psi_hat_alpha, n.psi_hat_beta)) {
      return Output{est_, Status::kOverflow};
    }
    est_ = n;
    return Output{est_, Status::kOk};
  }

  /// One observer step from explicit estimates (pure; for differential tests).
  static Estimate advance(const Gains& g, const Estimate& e, T omega, T i_alpha, T i_beta) noexcept {
    // Error budget (u = eps_T/2; gains exact, their rounding raises each n by one):
    //  innovation d = omega - w_hat: u |d|
    const T d = omega - e.omega_hat;
    //  tau = i_b psi_a - i_a psi_b: gamma_2 (|i_b psi_a| + |i_a psi_b|)
    const T tau = i_beta * e.psi_hat_alpha - i_alpha * e.psi_hat_beta;
    //  w_hat+ = ((omega + c1 tau) - TJ TL) + l1 d: gamma_4 (|omega| + |c1 tau| + |TJ TL| + |l1 d|)
    //           + c1 |dtau| + |l1| u |d|
    const T w_next = omega + g.c1 * tau - g.T_over_J * e.TL_hat + g.l1 * d;
    //  TL_hat+ = TL + l2 d: gamma_2 (|TL| + |l2 d|) + |l2| u |d|
    const T tl_next = e.TL_hat + g.l2 * d;
    //  G_k: angle = npT omega (u), sincos <= 2u relative each (internal::sincos)
    const T angle = g.npT * omega;
    T c, s;
    internal::sincos(angle, c, s);
    //  q = a psi_hat + m_i i: gamma_2 (|a psi| + |m_i i|)
    const T qa = g.a * e.psi_hat_alpha + g.m_i * i_alpha;
    const T qb = g.a * e.psi_hat_beta + g.m_i * i_beta;
    //  psi_hat+ = R q: gamma_2 (|c qa| + |s qb|) + (|qa| + |qb|)(2u + u |angle|) + rotated |dq|
    return Estimate{w_next, tl_next, c * qa - s * qb, s * qa + c * qb};
  }

  void reset() noexcept { est_ = initial_; }
  const Estimate& estimate() const noexcept { return est_; }
  void set_estimate(const Estimate& e) noexcept { est_ = e; }
  Status gains_status() const noexcept { return gains_status_; }
  const Gains& gains() const noexcept { return gains_; }

 private:
  Gains gains_;
  Status gains_status_;
  Estimate initial_;
  Estimate est_;
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_FLUX_LOAD_OBSERVER_HPP
