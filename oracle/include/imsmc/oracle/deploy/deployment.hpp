// Deployment gains: the coefficients a production core runs on, computed by the
// reference at working precision and rounded once, to nearest, to float or double. The records
// are what `imsmc design --emit-gains/--emit-header` writes and what the oracle's differential
// campaigns and the proofs run on, so every layer judges the very coefficients firmware embeds.
#ifndef IMSMC_ORACLE_DEPLOYMENT_HPP
#define IMSMC_ORACLE_DEPLOYMENT_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/production.hpp"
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
  std::string core;       ///< pr_sector_discrete, pr_sector_continuous, block_control, flux_load_observer, motor_discrete
  std::string gains_type; ///< production type name, e.g. "PrSectorDiscreteGains"
  std::size_t n = 0;      ///< state dimension (sector laws), 0 otherwise
  std::vector<GainField> fields;
  bool hysteresis = false;           ///< pr_sector_discrete only
  std::string mode = "kFullState";   ///< block_control only
  const GainField& field(const std::string& name) const;
};

/// The records of a spec, computed at MpDyn (the `--digits` precision in force): one record for
/// a PR-sector law; block_control, flux_load_observer and motor_discrete for a block-control spec.
std::vector<GainsRecord> deployment_records(const Json& spec, const std::string& path);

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

/// Rounded production Gains from a record (each value rounded once to F).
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
