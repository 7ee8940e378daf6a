// Rigorous enclosures of the deployed per-step laws (docs/rigorous.md): for an input of exact
// binary numbers and the deployed coefficients of a scalar (exact dyadic rationals), a ball
// (Arb) that contains the exact real-number result of the law the production core evaluates,
// and three-valued decisions. Arb stays inside the room: these types hold exact rationals.
#ifndef IMSMC_ORACLE_RIGOROUS_ENCLOSURE_HPP
#define IMSMC_ORACLE_RIGOROUS_ENCLOSURE_HPP

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/rigorous/deployed.hpp"

namespace imsmc::oracle::rigorous {

/// A decision of the law: certain (true/false) or not decidable at the precision limit.
enum class Decision { kFalse, kTrue, kUndecided };

/// "true", "false" or "undecided" (JSON: true, false, "undecided").
Json decision_json(Decision d);

/// Closed interval [lo, hi] containing an exact real; lo, hi exact dyadic rationals.
struct Interval {
  reference::Rational lo, hi;
  std::string lo_text, hi_text;  ///< decimal, lo rounded down and hi rounded up
  bool contains(const reference::Rational& v) const { return lo <= v && v <= hi; }
};

/// One numeric output (a scalar or the components of a vector).
struct EnclosedOutput {
  std::string name;
  std::vector<Interval> values;
  bool vector = false;           ///< written as an array
  bool undecided_branch = false; ///< depends on an undecided decision: the hull of both branches
};

struct EnclosedDecision {
  std::string name;
  Decision value;
};

/// The enclosure of one step.
struct EnclosedStep {
  std::vector<EnclosedOutput> outputs;
  std::vector<EnclosedDecision> decisions;
  std::string region;        ///< pr_sector_continuous: inner, outer, outside ("" otherwise)
  long precision_bits = 0;   ///< the working precision that met the width bound (or the limit)
  const EnclosedOutput& output(const std::string& name) const;
  Decision decision(const std::string& name) const;
  /// {name: {"lo", "hi"} or array of them, decision: true/false/"undecided", "precision_bits"}.
  Json to_json() const;
};

/// The adaptive-precision schedule: start, doubled until every output off an undecided branch
/// has width <= 2^-width_bits max(1, |value|) and every decision is certain, up to max_bits.
struct EncloseOptions {
  long start_bits = 192;
  long max_bits = 6144;
  long width_bits = 142;  ///< 2^-142 = 1.8e-43: below 1e-40 after outward decimal rounding
  int digits = 48;        ///< decimal digits of lo_text / hi_text
};

/// pr_sector_discrete / pr_sector_continuous: state x (n entries), previous sigma (0/1; the
/// discrete law uses it only with hysteresis).
struct SectorInput {
  std::vector<double> x;
  int sigma_prev = 0;
};

/// block_control: the production BlockControlInput plus the observer state Im_hat.
struct BlockInput {
  double omega = 0, psi_alpha = 0, psi_beta = 0, i_alpha = 0, i_beta = 0, TL = 0, Im_hat = 0;
  std::array<double, 3> omega_r{}, psi_r{};
};

/// flux_load_observer: measurements and the estimates of sample k.
struct ObserverInput {
  double omega = 0, i_alpha = 0, i_beta = 0, omega_hat = 0, TL_hat = 0, psi_alpha = 0, psi_beta = 0;
};

/// motor_discrete: the state x_k, the voltage u_k and the load.
struct MotorInput {
  double omega = 0, psi_alpha = 0, psi_beta = 0, i_alpha = 0, i_beta = 0, theta = 0;
  double u_alpha = 0, u_beta = 0, TL = 0;
};

/// [P1 (47)] as PrSectorDiscrete evaluates it: outputs u, s, delta; decisions in_sector and,
/// with hysteresis, sigma (the active flag). @throws InputError on a size mismatch.
EnclosedStep enclose_pr_sector_discrete(const DeployedCoefficients& g, const SectorInput& in,
                                        const EncloseOptions& opt = {});
/// [P1 (38)], [P1 (39)] as PrSectorContinuous evaluates it: outputs u, s, delta; decision sigma;
/// region.
EnclosedStep enclose_pr_sector_continuous(const DeployedCoefficients& g, const SectorInput& in,
                                          const EncloseOptions& opt = {});
/// [P2 steps] as BlockControl evaluates it: outputs u, u_eq, S, Im_hat_next; decisions
/// saturated and flux_too_small (then the core's fault output: zeros, Im_hat unchanged).
EnclosedStep enclose_block_control(const DeployedCoefficients& g, const BlockInput& in,
                                   const EncloseOptions& opt = {});
/// [P2 (15)] as FluxLoadObserver::advance evaluates it: omega_hat, TL_hat, psi_hat.
EnclosedStep enclose_flux_load_observer(const DeployedCoefficients& g, const ObserverInput& in,
                                        const EncloseOptions& opt = {});
/// [P2 (4)] as MotorDiscrete::advance evaluates it: the state x_{k+1} (omega, psi_alpha,
/// psi_beta, i_alpha, i_beta, theta).
EnclosedStep enclose_motor_discrete(const DeployedCoefficients& g, const MotorInput& in,
                                    const EncloseOptions& opt = {});

/// The eval hook: a step op's request with "enclose": true and "gains": "float"|"double"
/// (docs/cli.md). `op` is one of pr_sector_discrete.step, pr_sector_continuous.step,
/// block_control.step, flux_load_observer.step, motor.discrete_step.
/// @throws InputError naming the field (gains, an input not exactly a value of the scalar, ...).
Json enclose_request(const std::string& op, const Json& request);

}  // namespace imsmc::oracle::rigorous

#endif  // IMSMC_ORACLE_RIGOROUS_ENCLOSURE_HPP
