// The production cores a deployment carries gains for: records, rounded Gains and the rigorous
// room's coefficients are found by this enum; its name is written only to files and messages.
#ifndef IMSMC_ORACLE_DEPLOY_CORE_HPP
#define IMSMC_ORACLE_DEPLOY_CORE_HPP

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace imsmc::oracle {

/// The production cores a deployment can carry gains for.
enum class Core { kPrSectorContinuous, kPrSectorDiscrete, kBlockControl, kFluxLoadObserver, kMotorDiscrete };

/// Every Core, in the enum's order: the one list that name lookups and loops over the cores use.
/// A new core goes at the enum's end and here (core_name's switch, compiled with -Wswitch, names
/// the third place).
inline constexpr std::array<Core, 5> kAllCores{Core::kPrSectorContinuous, Core::kPrSectorDiscrete, Core::kBlockControl,
                                               Core::kFluxLoadObserver, Core::kMotorDiscrete};
static_assert(static_cast<std::size_t>(kAllCores.back()) + 1 == kAllCores.size(),
              "kAllCores lists the enum's values in order, the last one last");

/// The core's name in gains files and headers ("pr_sector_continuous", ..., "motor_discrete").
const char* core_name(Core core);

/// The core a gains file or a campaign names (core_name's inverse); nullopt for any other text.
std::optional<Core> core_from_name(const std::string& name);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_DEPLOY_CORE_HPP
