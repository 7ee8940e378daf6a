// Tool and library versions, for `imsmc version` and evidence manifests.
#ifndef IMSMC_ORACLE_VERSION_INFO_HPP
#define IMSMC_ORACLE_VERSION_INFO_HPP

#include <string>

#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {

/// The tool's version (CMake's PROJECT_VERSION), e.g. "0.1.0".
std::string tool_version();

/// {"imsmc", "compiler", "eigen", "boost", "mpfr", "gmp", "nlohmann_json"}.
Json version_info();

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_VERSION_INFO_HPP
