// `imsmc version`: tool, compiler and library versions (also recorded in evidence manifests).
#include <Eigen/Core>
#include <boost/version.hpp>
#include <gmp.h>
#include <iostream>
#include <mpfr.h>
#include <nlohmann/json.hpp>

#include "imsmc/oracle/commands.hpp"
#include "imsmc/oracle/contract.hpp"
#include "imsmc/oracle/version_info.hpp"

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

int run_version() {
  std::cout << version_info().dump(2) << std::endl;
  return kExitOk;
}

}  // namespace imsmc::oracle
