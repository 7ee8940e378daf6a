// Consistency of deployed coefficients with the spec (`imsmc prove SPEC --gains GAINS.json`):
// for every coefficient a firmware holds, the obligation `deployed.<core>.<field>` claims that
// each given value lies within one unit in the last place of the chosen scalar of the exact
// value the spec implies. Exact values are enclosures [lower, upper]: a point for rational
// coefficients, a rigorous interval for transcendental ones (a = exp(-alpha T), [P2 (3)]).
// Claims, derivation and what is trusted: proofs/docs/deployed_gains.md.
#ifndef IMSMC_PROOFS_DEPLOYED_GAINS_HPP
#define IMSMC_PROOFS_DEPLOYED_GAINS_HPP

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "imsmc/proofs/obligations.hpp"

namespace imsmc::proofs {

/// An exact enclosure lower <= x <= upper.
struct Interval {
  Rational lower, upper;
  static Interval point(const Rational& v) { return {v, v}; }
};

/// One coefficient of one core: the deployed entries (row-major, each exactly a value of the
/// scalar) and the enclosures of their exact values (same length).
struct DeployedCoefficient {
  std::string core;   ///< "block_control", "flux_load_observer", "motor_discrete", "pr_sector_discrete", ...
  std::string field;  ///< the production Gains member, e.g. "c1"
  std::vector<Rational> given;
  std::vector<Interval> exact;
};

/// The exact spec values of a block-control design (paper 2, Table 1 and Table 2), as written
/// in the spec (decimal text read exactly). Units as in reference::MotorParams.
struct BlockControlSpecValues {
  Rational Rs, Ls, M, Rr, Lr, np, J, T, k1, k2, u0, g, l1, l2;
};

/// Enclosures of every coefficient the deployment writes for the block_control,
/// flux_load_observer and motor_discrete cores (`given` left empty), in the order of
/// `imsmc design --emit-gains`: closed forms of [P2 (1)], [P2 (3)], [P2 (5)-(8)] in exact
/// rational interval arithmetic, a from exp_neg_enclosure(alpha T).
/// @throws InputError("out_of_range", "alpha_T", ...) for alpha T outside (0, kMaxAlphaT],
/// InputError("out_of_range", "spec", ...) for a quotient whose divisor encloses 0.
std::vector<DeployedCoefficient> block_control_exact_coefficients(const BlockControlSpecValues& spec);

/// "core.field" of every coefficient a law's deployment has, in emission order; empty for an
/// unknown law ("block_control", "pr_sector_continuous", "pr_sector_discrete").
std::vector<std::string> deployed_coefficient_names(const std::string& law);

/// One unit in the last place of `scalar` ("float" or "double") at x: 2^(e - p + 1) with
/// 2^e <= |x| < 2^(e+1), e clamped below at the smallest normal exponent (so ulp(0) is the
/// smallest subnormal). @throws InputError("wrong_value", "scalar", ...) for another name.
Rational ulp_of(const Rational& x, const std::string& scalar);

/// The obligation `deployed.<core>.<field>`: for every entry i, |given_i - x_i| <= ulp(x_i) for
/// every x_i in exact_i. Proved when the farthest point of the enclosure is within the
/// smallest ulp over it; refuted when the nearest point is farther than the largest ulp
/// (witness: the offending entry); unknown otherwise.
/// @throws InputError("dimension_mismatch", "gains.<core>.<field>", ...) when given and exact
/// differ in length.
ObligationResult prove_deployed_coefficient(const DeployedCoefficient& c, const std::string& scalar);
std::vector<ObligationResult> prove_deployed(const std::vector<DeployedCoefficient>& coefficients,
                                             const std::string& scalar);

/// What a certificate carries about the gains file (the "gains" section).
struct DeployedGainsInput {
  std::string sha256;  ///< SHA-256 of the gains file as read
  std::string scalar;
  std::vector<DeployedCoefficient> coefficients;
  /// Block control: the spec values the enclosures are re-derived from. Sector laws carry the
  /// reference's enclosures in `coefficients` instead (no closed form exists).
  std::optional<BlockControlSpecValues> block_control_spec;
};

/// {"sha256", "scalar", "spec"?, "coefficients": [{"core", "field", "given": [hex], "exact"?:
/// [[lower, upper]]}]}: given values as exact hex floats; "exact" only where it cannot be
/// re-derived (sector laws).
nlohmann::json deployed_to_json(const DeployedGainsInput& in);

/// Inverse of deployed_to_json; for block control the enclosures are re-derived from "spec".
/// @throws InputError naming the field ("gains.spec.M", "gains.coefficients[3].given", ...).
DeployedGainsInput deployed_from_json(const nlohmann::json& j, const std::string& law);

/// Re-decides an emitted deployed.* obligation against the inputs: the fresh verdict and
/// witness must equal the carried ones. False for an unknown id or malformed JSON.
bool recheck_deployed(const DeployedGainsInput& in, const nlohmann::json& obligation);

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_DEPLOYED_GAINS_HPP
