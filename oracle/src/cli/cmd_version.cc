// `imsmc version`: tool, compiler and library versions (also recorded in evidence manifests).
#include <iostream>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/version_info.hpp"

namespace imsmc::oracle {

int run_version() {
  std::cout << version_info().dump(2) << std::endl;
  return kExitOk;
}

}  // namespace imsmc::oracle
