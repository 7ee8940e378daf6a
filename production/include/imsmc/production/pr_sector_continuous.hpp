// Sampled continuous PR-sector law of paper 1 sec. 4 ([P1 (39)], [P1 (38)]) with the
// hysteresis state sigma, evaluated at each controller sample and held (ZOH) in between.
// State x in R^N (paper: x = [theta_m - theta_m*, omega_m]); scalar input u (paper: iqs* [A]).
#ifndef IMSMC_PRODUCTION_PR_SECTOR_CONTINUOUS_HPP
#define IMSMC_PRODUCTION_PR_SECTOR_CONTINUOUS_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "imsmc/production/gains.hpp"
#include "imsmc/production/math_internal.hpp"
#include "imsmc/production/status.hpp"

namespace imsmc::production {

/// Where the sample lies relative to the sector ([P1 (38)]).
enum class SectorRegion : std::uint8_t {
  kInner = 0,    ///< |s| <= alpha delta (S_i): sigma := 0
  kOuter = 1,    ///< alpha delta < |s| <= delta (S_o): sigma kept
  kOutside = 2,  ///< |s| > delta (x not in S): sigma := 1
};

/// u = -sigma (SB)^{-1}(S A x + K s) = -sigma G x (G precomputed, see PrSectorContinuousGains).
/// sigma starts at 0 (sigma(0-) = 0, [P1 (38)] convention) after construction and reset(), so the
/// first sample switches the law on iff |s_0| > delta_0.
/// @tparam T float or double.  @tparam N state dimension.
template <typename T, std::size_t N>
class PrSectorContinuous {
  static_assert(internal::kIsProductionScalar<T>, "production cores support float and double");

 public:
  using Gains = PrSectorContinuousGains<T, N>;
  using State = Vector<T, N>;

  struct Output {
    T u;                  ///< control held over the next sample period; 0 if sigma = 0 or fault
    T s;                  ///< s = S x (0 on a fault)
    T delta;              ///< delta = sqrt(x^T Delta x) (0 on a fault)
    bool sigma;           ///< hysteresis state after this sample (false on a fault)
    SectorRegion region;  ///< region of x (kInner on a fault)
    Status status;        ///< kOk or a fault (safe output, sigma state unchanged)
  };

  explicit PrSectorContinuous(const Gains& gains) noexcept
      : gains_(gains),
        gains_status_(gains.validate()),
        packed_delta_(internal::pack_quadratic_form(gains_.Delta)) {}

  Output step(const State& x) noexcept {
    if (gains_status_ != Status::kOk) return safe(gains_status_);
    if (!internal::all_finite_array(x)) return safe(Status::kNonFiniteInput);

    // Error budget (u = eps_T/2, gamma_n = n u/(1 - n u); gains exact, their rounding to T
    // raises each n by one):
    //  s:      |s^ - s| <= gamma_N sum_i |S_i x_i|                    (recursive dot product)
    //  delta2: |d2^ - d2| <= gamma_{N+1} |x|^T |Delta| |x|            (packed form, 2 Delta_ij exact)
    //  delta:  |delta^ - delta| <= (gamma_{N+1} |x|^T|Delta||x|/(2 delta^2) + u) delta
    //  alpha delta: one more u relative.
    //  u:      |u^ - u| <= gamma_N sum_i |G_i x_i|  when sigma agrees (G x is a plain dot product;
    //          the exact-arithmetic form (SB)^{-1}(S A x + K s) differs from G x only by the
    //          rounding of G, i.e. one more u per term).
    //  Region decisions use s^, delta^ and can differ from exact ones only within these bounds.
    const T s = internal::dot(gains_.S, x);
    const T gx = internal::dot(gains_.G, x);
    const T delta2 = internal::packed_quadratic<T, N>(packed_delta_, x);
    const T delta = std::sqrt(delta2 > T(0) ? delta2 : T(0));
    const T abs_s = std::fabs(s);
    SectorRegion region = SectorRegion::kOuter;
    bool sigma = sigma_;
    if (abs_s > delta) {
      region = SectorRegion::kOutside;
      sigma = true;
    } else if (abs_s <= gains_.alpha * delta) {
      region = SectorRegion::kInner;
      sigma = false;
    }
    const T u = sigma ? -gx : T(0);
    if (!internal::all_finite(u, s, delta, gx)) return safe(Status::kOverflow);
    sigma_ = sigma;
    return Output{u, s, delta, sigma, region, Status::kOk};
  }

  /// sigma := 0 ([P1 (38)] initial-value convention).
  void reset() noexcept { sigma_ = false; }

  /// Hysteresis state, e.g. to evaluate one step from a given sigma_prev.
  bool sigma() const noexcept { return sigma_; }
  void set_sigma(bool on) noexcept { sigma_ = on; }

  Status gains_status() const noexcept { return gains_status_; }
  const Gains& gains() const noexcept { return gains_; }

 private:
  static constexpr std::size_t kPacked = N * (N + 1) / 2;
  static Output safe(Status st) noexcept {
    return Output{T(0), T(0), T(0), false, SectorRegion::kInner, st};
  }

  Gains gains_;
  Status gains_status_;
  Vector<T, kPacked> packed_delta_{};
  bool sigma_ = false;
};

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_PR_SECTOR_CONTINUOUS_HPP
