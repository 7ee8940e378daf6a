// Tool and library versions, recorded in every output that names its producer (summaries,
// gains files, headers, manifests) and printed by `imsmc version`.
#include "imsmc/oracle/io/version_info.hpp"

#include <Eigen/Core>
#include <boost/version.hpp>
#include <gmp.h>
#include <mpfr.h>
#include <nlohmann/json.hpp>

namespace imsmc::oracle {

std::string tool_version() { return IMSMC_VERSION_STRING; }

Json version_info() {
  return Json{
      {"imsmc", tool_version()},
      {"compiler", __VERSION__},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
      {"boost", std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) +
                    "." + std::to_string(BOOST_VERSION % 100)},
      {"mpfr", mpfr_get_version()},
      {"gmp", gmp_version},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
  };
}

}  // namespace imsmc::oracle
