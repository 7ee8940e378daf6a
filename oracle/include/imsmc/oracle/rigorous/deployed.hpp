// The deployed coefficients the rigorous room encloses the laws at: the one adapter onto the
// deploy room (deployed.cc), so that a change of the deployment API touches one file.
#ifndef IMSMC_ORACLE_RIGOROUS_DEPLOYED_HPP
#define IMSMC_ORACLE_RIGOROUS_DEPLOYED_HPP

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "imsmc/oracle/deploy/core.hpp"
#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {
struct GainsRecord;  // imsmc/oracle/deploy/deployment.hpp
}  // namespace imsmc::oracle

namespace imsmc::oracle::rigorous {

/// The production scalar whose rounded coefficients are enclosed.
enum class GainsScalar { kFloat, kDouble };

/// The coefficients of one core, each exactly the float or double the core holds (a float is
/// stored as the double of the same value).
struct DeployedCoefficients {
  Core core = Core::kPrSectorContinuous;
  GainsScalar scalar = GainsScalar::kDouble;
  std::size_t n = 0;           ///< state dimension (sector laws)
  bool hysteresis = false;     ///< pr_sector_discrete
  bool observer_mode = false;  ///< block_control: psi, TL are observer estimates (angle np T omega)
  std::map<std::string, std::vector<double>> values;  ///< member name -> entries (row-major)
  /// Entry k of a member. @throws InputError("missing_field", core.name) when absent.
  double at(const std::string& name, std::size_t k = 0) const;
  /// The core's name, for messages (core_name).
  std::string name() const;
};

/// The deployed coefficients of `core` for a spec (designed at the working precision, rounded
/// once to the scalar), cached per spec, precision and scalar.
/// @throws InputError for an invalid spec (fields under `path`) or a core the spec has not.
DeployedCoefficients deployed_coefficients(const Json& spec, const std::string& path, GainsScalar scalar, Core core);

/// The coefficients of one record of a deployment already made (e.g. paper_deployment's, whose
/// records the diff bindings' production gains are rounded from), each rounded once to the scalar.
DeployedCoefficients deployed_coefficients(const GainsRecord& record, GainsScalar scalar);

/// "float" -> kFloat, "double" -> kDouble. @throws InputError("invalid_value", field, ...).
GainsScalar read_gains_scalar(const Json& j, const std::string& field);

}  // namespace imsmc::oracle::rigorous

#endif  // IMSMC_ORACLE_RIGOROUS_DEPLOYED_HPP
