// Version of the production cores (kept in step with the project version).
#ifndef IMSMC_PRODUCTION_VERSION_HPP
#define IMSMC_PRODUCTION_VERSION_HPP

namespace imsmc::production {

/// Semantic version of the production cores and of the Gains record layout.
inline constexpr const char* kVersion = "0.1.0";

}  // namespace imsmc::production

#endif  // IMSMC_PRODUCTION_VERSION_HPP
