// Status codes returned by every production per-step core (imsmc::production).
// Each value states the condition that triggers it and the safe output the core produces.
#ifndef IMSMC_PRODUCTION_STATUS_HPP
#define IMSMC_PRODUCTION_STATUS_HPP

#include <cstdint>

namespace imsmc::production {

/// Outcome of a `step(...)` call or of a Gains validation. Only kOk and kSaturated mean that
/// the output was computed by the law; every other value is a fault: the core then returns
/// its documented safe output (control u = 0, monitoring outputs 0, flags false) and leaves
/// its internal state (hysteresis sigma, observer estimates, Im_hat) unchanged, so one bad
/// sample cannot poison later ones.
enum class Status : std::uint8_t {
  /// Inputs finite, output computed by the law, no limit active.
  kOk = 0,
  /// Information, not a fault (block control only): ||u_eq||_2 > u0, so u = u0 u_eq/||u_eq||_2
  /// was applied ([P2 (12)]).
  kSaturated = 1,
  /// A step input (state, measurement, reference, load) is NaN or +-Inf.
  kNonFiniteInput = 2,
  /// Block control: |Psi_k|^2 or the predicted |Psi_{k+1}|^2 is below Gains::psi2_min
  /// (W(Psi) = [[-psi_b, psi_a],[psi_a, psi_b]] has det -|Psi|^2, so B_1 is singular or
  /// numerically meaningless there; [P2 (5)-(8)]).
  kFluxTooSmall = 3,
  /// Gains: the scalar that the sector law divides by (S_d Gamma, SB) is zero, or its
  /// precomputed reciprocal products are not finite, or a builder found it at rounding-noise
  /// level relative to its factors (|S_d Gamma| <= 64 eps ||S_d||_1 ||Gamma||_1, resp. SB).
  kSingularGain = 4,
  /// Gains: a field is NaN/Inf or out of its documented range (e.g. Kd < 0, alpha not in
  /// (0, 1), u0 <= 0, T <= 0). A core built from such gains always returns the safe output.
  kInvalidGains = 5,
  /// Inputs finite, but an intermediate overflowed (Inf/NaN result, e.g. |x| ~ 1e200 squared).
  kOverflow = 6,
};

/// True for every fault value (the output is the safe output, the state did not advance).
constexpr bool is_fault(Status s) noexcept { return s != Status::kOk && s != Status::kSaturated; }

/// Stable lower-case name of a status value (for logs and the JSON of differential tests).
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kSaturated: return "saturated";
    case Status::kNonFiniteInput: return "non_finite_input";
    case Status::kFluxTooSmall: return "flux_too_small";
    case Status::kSingularGain: return "singular_gain";
    case Status::kInvalidGains: return "invalid_gains";
    case Status::kOverflow: return "overflow";
  }
  return "unknown";
}

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_STATUS_HPP
