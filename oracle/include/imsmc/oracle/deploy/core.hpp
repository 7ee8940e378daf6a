// The production cores a deployment carries gains for: records, rounded Gains and the rigorous
// room's coefficients are found by this enum; its name is written only to files and messages.
#ifndef IMSMC_ORACLE_DEPLOY_CORE_HPP
#define IMSMC_ORACLE_DEPLOY_CORE_HPP

#include <optional>
#include <string>

namespace imsmc::oracle {

/// The production cores a deployment can carry gains for.
enum class Core { kPrSectorContinuous, kPrSectorDiscrete, kBlockControl, kFluxLoadObserver, kMotorDiscrete };

/// The core's name in gains files and headers ("pr_sector_continuous", ..., "motor_discrete").
const char* core_name(Core core);

/// The core a gains file or a campaign names (core_name's inverse); nullopt for any other text.
std::optional<Core> core_from_name(const std::string& name);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_DEPLOY_CORE_HPP
