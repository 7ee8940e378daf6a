// Tool and library versions, for `imsmc version` and evidence manifests.
#ifndef IMSMC_ORACLE_VERSION_INFO_HPP
#define IMSMC_ORACLE_VERSION_INFO_HPP

#include "imsmc/oracle/json_io.hpp"

namespace imsmc::oracle {

/// {"imsmc", "compiler", "eigen", "boost", "mpfr", "gmp", "nlohmann_json"}.
Json version_info();

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_VERSION_INFO_HPP
