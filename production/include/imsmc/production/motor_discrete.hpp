// Paper-2 discrete induction-motor model step ([P2 (4)], derived torque factor
// c1 = (mu/alpha)(1 - a), no printed M), for prediction and software-in-the-loop plants.
// Stationary alpha-beta frame; state [omega (rad/s), psi_a, psi_b (Wb), i_a, i_b (A), theta (rad)].
#ifndef IMSMC_PRODUCTION_MOTOR_DISCRETE_HPP
#define IMSMC_PRODUCTION_MOTOR_DISCRETE_HPP

#include <cmath>

#include "imsmc/production/gains.hpp"
#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// Motor state of the paper-2 model.
template <typename T>
struct MotorState {
  T omega;      ///< rotor speed [rad/s]
  T psi_alpha;  ///< rotor flux [Wb]
  T psi_beta;
  T i_alpha;    ///< stator current [A]
  T i_beta;
  T theta;      ///< rotor angle [rad] (not wrapped: the model's own coordinate)
};

/// x_{k+1} = step(x_k, u_k, TL_k):
///   tau = i_b psi_a - i_a psi_b;  omega+ = omega + c1 tau - (T/J) TL
///   dtheta = T omega + c_theta tau - T^2/(2J) TL;  theta+ = theta + dtheta
///   Psi+ = R(np dtheta)(a Psi + (1-a) M i)            (exact for i held over the step)
///   i+ = i + T(alpha beta Psi - np beta omega J Psi - gamma i) + (T/sigma) u   (Euler)
template <typename T>
class MotorDiscrete {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");

 public:
  using Gains = MotorDiscreteGains<T>;
  using State = MotorState<T>;
  struct Output {
    State x;        ///< x_{k+1} (the unchanged x_k on a fault)
    Status status;  ///< kOk, kNonFiniteInput, kOverflow, or the gains' fault
  };

  explicit MotorDiscrete(const Gains& g, const State& x0 = State{}) noexcept
      : gains_(g), gains_status_(g.validate()), x0_(x0), x_(x0) {}

  /// Advances the held state by one period with stator voltage (u_alpha, u_beta) [V] and load
  /// TL [N m]. On a fault the state does not move.
  Output step(T u_alpha, T u_beta, T load) noexcept {
    if (gains_status_ != Status::kOk) return Output{x_, gains_status_};
    const State& x = x_;
    if (!internal::all_finite(x.omega, x.psi_alpha, x.psi_beta, x.i_alpha, x.i_beta, x.theta,
                              u_alpha, u_beta, load)) {
      return Output{x_, Status::kNonFiniteInput};
    }
    const State next = advance(gains_, x, u_alpha, u_beta, load);
    if (!internal::all_finite(next.omega, next.psi_alpha, next.psi_beta, next.i_alpha,
                              next.i_beta, next.theta)) {
      return Output{x_, Status::kOverflow};
    }
    x_ = next;
    return Output{x_, Status::kOk};
  }

  /// One model step from an explicit state (no checks, no state): for prediction inside a
  /// controller and for differential tests at given inputs.
  static State advance(const Gains& g, const State& x, T u_alpha, T u_beta, T load) noexcept {
    // Error budget (u = eps_T/2, gamma_n = n u/(1 - n u); gains exact, their rounding to T
    // adds one u per coefficient, i.e. raises each n by one):
    //  tau:     |tau^ - tau| <= gamma_2 (|i_b psi_a| + |i_a psi_b|)
    const T tau = x.i_beta * x.psi_alpha - x.i_alpha * x.psi_beta;
    //  omega+:  ((omega + c1 tau^) - TJ TL): <= gamma_3 (|omega| + |c1 tau| + |TJ TL|) + c1 |dtau|
    const T omega_next = x.omega + g.c1 * tau - g.T_over_J * load;
    //  dtheta:  <= gamma_4 (|T omega| + |c_th tau| + |c_L TL|) + c_th |dtau|;  angle = np dtheta: +u
    const T dtheta = g.T_s * x.omega + g.c_theta * tau - g.c_load_theta * load;
    const T angle = g.np * dtheta;
    //  sincos:  |c^ - c|, |s^ - s| <= 2u |.| (internal::sincos) + |d angle| (Lipschitz 1)
    T c, s;
    internal::sincos(angle, c, s);
    //  q = a Psi + m_i i:  <= gamma_2 (|a psi| + |m_i i|) per component
    const T qa = g.a * x.psi_alpha + g.m_i * x.i_alpha;
    const T qb = g.a * x.psi_beta + g.m_i * x.i_beta;
    //  Psi+ = R q:  <= gamma_2 (|c qa| + |s qb|) + (|qa| + |qb|)(2u + |d angle|) + |c||dqa| + |s||dqb|
    //  current: 5 terms, 4 products (one a double product) and 3 sums: <= gamma_5 sum |terms|
    const T w_psi = g.phi_wpsi * x.omega;
    const State n{omega_next,
                  c * qa - s * qb,
                  s * qa + c * qb,
                  g.phi_ii * x.i_alpha + g.phi_ipsi * x.psi_alpha + w_psi * x.psi_beta +
                      g.T_over_sigma * u_alpha,
                  g.phi_ii * x.i_beta + g.phi_ipsi * x.psi_beta - w_psi * x.psi_alpha +
                      g.T_over_sigma * u_beta,
                  //  theta+: one more u |theta+|
                  x.theta + dtheta};
    return n;
  }

  void reset() noexcept { x_ = x0_; }
  const State& state() const noexcept { return x_; }
  void set_state(const State& x) noexcept { x_ = x; }
  Status gains_status() const noexcept { return gains_status_; }
  const Gains& gains() const noexcept { return gains_; }

 private:
  Gains gains_;
  Status gains_status_;
  State x0_;
  State x_;
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_MOTOR_DISCRETE_HPP
