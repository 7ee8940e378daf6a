// Discrete PR-sector law of paper 1 sec. 5 ([P1 (47)]) as a fixed-size per-step core.
// State x in R^N (paper: x = [theta_m - theta_m*, omega_m]), scalar input u (paper: iqs* [A]).
#ifndef IMSMC_PRODUCTION_PR_SECTOR_DISCRETE_HPP
#define IMSMC_PRODUCTION_PR_SECTOR_DISCRETE_HPP

#include <cmath>
#include <cstddef>

#include "imsmc/production/gains.hpp"
#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// Discrete PR-sector controller
///   u_k = 0 if |s_k| <= delta_k, else u_k = -(S_d Gamma)^{-1}(S_d Phi x_k + K_d sign(S_d Gamma s_k) delta_k)
/// evaluated as u_k = -(F x_k + kd_over_abs_sg sign(s_k) delta_k) (see PrSectorDiscreteGains).
/// For the linear plant x+ = Phi x + Gamma u this gives |s_{k+1}| = K_d delta_k after every
/// active step. With Gains::hysteresis the active flag follows the hysteresis sigma of [P1 (38)]
/// (off inside |s| <= alpha delta, kept in alpha delta < |s| <= delta, on outside |s| > delta),
/// starting from "off" (sigma(0-) = 0) after construction and reset().
/// @tparam T float or double.  @tparam N state dimension.
template <typename T, std::size_t N>
class PrSectorDiscrete {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");

 public:
  using Gains = PrSectorDiscreteGains<T, N>;
  using State = Vector<T, N>;

  /// Result of one step.
  struct Output {
    T u;             ///< control (input units of Gamma); 0 when inactive or on a fault
    T s;             ///< s_k = S_d x_k (0 on a fault)
    T delta;         ///< delta_k = sqrt(x_k^T Delta_d x_k) (0 on a fault)
    bool in_sector;  ///< |s_k| <= delta_k (false on a fault)
    bool active;     ///< the switching law was applied (u != 0 possible)
    Status status;   ///< kOk or a fault (then u = s = delta = 0, state unchanged)
  };

  /// Takes the gains by value; if gains.validate() fails, every step returns that status
  /// with the safe output.
  explicit PrSectorDiscrete(const Gains& gains) noexcept
      : gains_(gains),
        gains_status_(gains.validate()),
        packed_delta_(internal::pack_quadratic_form(gains_.Delta_d)) {}

  /// One controller sample at state x_k.
  Output step(const State& x) noexcept {
    if (gains_status_ != Status::kOk) return safe(gains_status_);
    if (!internal::all_finite_array(x)) return safe(Status::kNonFiniteInput);

    // Error budget (u = eps_T/2, gamma_n = n u/(1 - n u); the gains are taken as exact, their
    // rounding adds one u to each coefficient and is covered by raising every n below by one):
    //  s:      recursive dot product,  |s^ - s| <= gamma_N sum_i |S_i x_i|.
    //  delta2: each term x_i (row_i) has N - i + 1 roundings, then N - 1 additions:
    //          |d2^ - d2| <= gamma_{N+1} |x|^T |Delta| |x|   (|.| entrywise; 2*Delta_ij exact).
    //  delta:  sqrt adds u: |delta^ - delta| <= (gamma_{N+1} |x|^T|Delta||x| / (2 delta^2) + u) delta
    //          for delta > 0 (the clamp at 0 only removes a negative rounding residue).
    //  u:      F x as s (gamma_N sum|F_i x_i|), kappa*delta one product, one final sum:
    //          |u^ - u| <= gamma_{N+1} sum_i |F_i x_i| + kappa (|delta^ - delta| + 2u delta^).
    //  The branch |s| <= delta is taken on s^, delta^; it can differ from the exact decision
    //  only when ||s| - delta| is below the sum of the two bounds above.
    const T s = internal::dot(gains_.S_d, x);
    const T fx = internal::dot(gains_.F, x);
    const T delta2 = internal::packed_quadratic<T, N>(packed_delta_, x);
    const T delta = std::sqrt(delta2 > T(0) ? delta2 : T(0));
    const T abs_s = std::fabs(s);
    const bool in_sector = abs_s <= delta;

    bool active = !in_sector;
    if (gains_.hysteresis) {
      active = in_sector ? (abs_s > gains_.alpha * delta ? active_ : false) : true;
    }
    T u = T(0);
    if (active) {
      const T switching = gains_.kd_over_abs_sg * delta;
      u = -(fx + (s > T(0) ? switching : -switching));
    }
    if (!internal::all_finite(u, s, delta)) return safe(Status::kOverflow);
    active_ = active;
    return Output{u, s, delta, in_sector, active, Status::kOk};
  }

  /// Back to the initial state: hysteresis flag off (sigma(0-) = 0, [P1 (38)]).
  void reset() noexcept { active_ = false; }

  /// Hysteresis memory (meaningful with Gains::hysteresis), e.g. for bumpless start-up or to
  /// replay a reference trajectory from a given sigma.
  bool active() const noexcept { return active_; }
  void set_active(bool on) noexcept { active_ = on; }

  Status gains_status() const noexcept { return gains_status_; }
  const Gains& gains() const noexcept { return gains_; }

 private:
  static constexpr std::size_t kPacked = N * (N + 1) / 2;

  static Output safe(Status st) noexcept { return Output{T(0), T(0), T(0), false, false, st}; }

  Gains gains_;
  Status gains_status_;
  Vector<T, kPacked> packed_delta_{};
  bool active_ = false;
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_PR_SECTOR_DISCRETE_HPP
