// `imsmc prove` (not implemented yet: see the open issues).
#include <stdexcept>

#include "imsmc/oracle/commands.hpp"

namespace imsmc::oracle {

int run_prove(const ProveOptions&) { throw std::runtime_error("imsmc prove is not implemented yet"); }

}  // namespace imsmc::oracle
