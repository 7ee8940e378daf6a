// Deployments: a spec parsed once into a typed LawSpec, designed once by the reference at MpDyn,
// its coefficients formed once by the production builders' own formulas at MpDyn (exact
// rationals of those values) and rounded once, to nearest, to float and double. A Deployment is
// what `imsmc design --emit-gains/--emit-header` writes and what the proofs, the differential
// campaigns, the scenarios and the evidence bundle consume, so every layer judges the very
// coefficients firmware embeds, and none designs again what it was handed.
#ifndef IMSMC_ORACLE_DEPLOYMENT_HPP
#define IMSMC_ORACLE_DEPLOYMENT_HPP

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "imsmc/oracle/deploy/core.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/production.hpp"
#include "imsmc/reference/design_records.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle {

/// One coefficient (scalar, vector or matrix, row-major) with its exact reference value.
struct GainField {
  std::string name;                 ///< the production Gains member name
  std::vector<std::size_t> shape;   ///< {} scalar, {n} vector, {n, n} matrix
  std::vector<reference::Rational> exact;  ///< reference values (exact rationals of MpDyn values)
};

/// The gains of one production core.
struct GainsRecord {
  Core core = Core::kPrSectorContinuous;  ///< the core these gains are of (core_name: its name in files)
  std::string gains_type; ///< production type name, e.g. "PrSectorDiscreteGains"
  std::size_t n = 0;      ///< state dimension (sector laws), 0 otherwise
  std::vector<GainField> fields;
  bool hysteresis = false;           ///< pr_sector_discrete only
  std::string mode = "kFullState";   ///< block_control only
  const GainField& field(const std::string& name) const;
};

/// A spec parsed once, at MpDyn (the `--digits` precision in force when it was read).
using LawSpec = AnySpec<reference::MpDyn>;

/// The paper-2 design: the spec and the reference's constants ([P2 (1)], [P2 (5)-(8)]).
struct BlockControlDesign {
  reference::BlockControlSpec<reference::MpDyn> spec;
  reference::Paper2Constants<reference::MpDyn> constants;
};
/// A LawSpec designed once (the alternative follows LawSpec's; each design holds its spec).
using LawDesign = std::variant<reference::ContinuousSectorDesign<reference::MpDyn>,
                               reference::DiscreteSectorDesign<reference::MpDyn>, BlockControlDesign>;

/// The production Gains of a deployment, each value rounded once to F (float or double). A
/// core the law does not deploy is empty; the sector laws' Gains are formed for n = 2 (the
/// dimension the campaigns, proofs and scenarios run), other n only as exact records.
template <typename F>
struct DeployedGains {
  std::optional<production::PrSectorContinuousGains<F, 2>> pr_sector_continuous;
  std::optional<production::PrSectorDiscreteGains<F, 2>> pr_sector_discrete;
  std::optional<production::BlockControlGains<F>> block_control;
  std::optional<production::FluxLoadObserverGains<F>> flux_load_observer;
  std::optional<production::MotorDiscreteGains<F>> motor_discrete;
};

/// One spec, designed once. Consumers read it; none designs again.
struct Deployment {
  std::string spec_sha256;  ///< SHA-256 of the spec's bytes (as given to deploy)
  Law law = Law::kPrSectorContinuous;
  LawDesign design;         ///< the reference design (and, in it, the typed spec)
  /// The exact coefficients, one record per core in emission order: one for a PR-sector law;
  /// block_control, flux_load_observer, motor_discrete for a block-control spec.
  std::vector<GainsRecord> records;
  DeployedGains<float> float_gains;
  DeployedGains<double> double_gains;

  /// The record of `core`. @throws NumericalError if this deployment has none.
  const GainsRecord& record(Core core) const;
  /// The record of `core`, or nullptr if this deployment has none.
  const GainsRecord* find(Core core) const;
  /// float_gains or double_gains.
  template <typename F>
  const DeployedGains<F>& gains() const;
};

/// The Gains `g` of `core` if the deployment has them.
/// @throws InputError("wrong_type", core name) if not (another law, or a sector law of n != 2).
template <typename G>
const G& required(const std::optional<G>& g, Core core) {
  if (!g) throw InputError("wrong_type", core_name(core), "the deployment has no gains of this core at dimension 2");
  return *g;
}

/// The rounded Gains of `records` (each value rounded once to F; sector records of n = 2 only).
/// @throws InputError for a record lacking a coefficient.
template <typename F>
DeployedGains<F> deployed_gains(const std::vector<GainsRecord>& records);

/// The reference design of a parsed spec: design_continuous_sector ([P1 (30)], [P1 (39)]),
/// design_discrete_sector ([P1 (47)]) or paper2_constants ([P2 (1)], [P2 (5)-(8)]), at MpDyn.
/// @throws InputError naming a bare spec field ("B": uncontrollable, ...), NumericalError.
LawDesign design_law(const LawSpec& spec);

/// Parses, validates and designs `spec` once at MpDyn (the `--digits` in force), forms every
/// coefficient with the production builders' formulas at MpDyn and rounds each once to float
/// and double. `path` names the spec object in error messages ("" or "spec").
/// @throws InputError naming the field (invalid spec), NumericalError (a design failure).
Deployment deploy(const Json& spec, const std::string& spec_sha256, const std::string& path = {});

/// The deployment of a compiled-in paper spec (paper_specs.hpp) at 50 digits, designed once per
/// process: what the campaigns run on.
const Deployment& paper_deployment(const char* spec_text);

/// {"tool", "spec_sha256", "scalar", "gains": [{"core", "type", "n", "fields": {name: hex or
/// array of hex}, "decimal": {...}}]}: every value as the exact hex float of its rounded value.
Json gains_json(const std::vector<GainsRecord>& records, const std::string& scalar,
                const std::string& spec_sha256);

/// A C++17 header with one constexpr factory per core, hex-float literals, the spec's hash and
/// the tool version in a comment, everything in namespace `ns` (a C++ nested-namespace name such
/// as "firmware::gains"); the include guard names the namespace, the scalar and the spec hash,
/// so headers of different namespaces can share a translation unit.
/// @throws InputError("invalid_value", "--header-namespace", ...) for a name that is not an
///         identifier sequence separated by "::" (or a reserved one: leading "__" or "_[A-Z]").
std::string gains_header(const std::vector<GainsRecord>& records, const std::string& scalar,
                         const std::string& spec_sha256, const std::string& ns = "imsmc_generated");

/// The identifiers of a C++ namespace name ("fw::gains" -> {"fw", "gains"}).
/// @throws InputError("invalid_value", "--header-namespace", ...) for anything that cannot
///         name a namespace: not identifiers separated by "::", reserved ("__", "_X"), a keyword.
std::vector<std::string> header_namespace_parts(const std::string& ns);

/// Rounded production Gains from a record (each value rounded once to F), field by field through
/// the Gains' own field list (production::for_each_field).
/// @throws InputError for a record of another core or dimension, or lacking a coefficient.
template <typename F, std::size_t N>
production::PrSectorDiscreteGains<F, N> discrete_sector_gains(const GainsRecord& record);
template <typename F, std::size_t N>
production::PrSectorContinuousGains<F, N> continuous_sector_gains(const GainsRecord& record);
template <typename F>
production::BlockControlGains<F> block_control_gains(const GainsRecord& record);
template <typename F>
production::FluxLoadObserverGains<F> flux_load_observer_gains(const GainsRecord& record);
template <typename F>
production::MotorDiscreteGains<F> motor_discrete_gains(const GainsRecord& record);

/// Records read back from a gains JSON (as written by gains_json): the exact values of the
/// emitted hex floats, so the Gains built from them are bit-identical to what was emitted.
/// @throws InputError naming the missing or invalid field.
std::vector<GainsRecord> records_from_gains_json(const Json& gains, const std::string& path);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_DEPLOYMENT_HPP
