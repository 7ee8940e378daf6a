// `imsmc simulate` (not implemented yet: see the open issues).
#include <stdexcept>

#include "imsmc/oracle/commands.hpp"

namespace imsmc::oracle {

int run_simulate(const SimulateOptions&) { throw std::runtime_error("imsmc simulate is not implemented yet"); }

}  // namespace imsmc::oracle
