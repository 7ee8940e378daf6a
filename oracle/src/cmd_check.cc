// `imsmc check` (not implemented yet: see the open issues).
#include <stdexcept>

#include "imsmc/oracle/commands.hpp"

namespace imsmc::oracle {

int run_check(const CheckOptions&) { throw std::runtime_error("imsmc check is not implemented yet"); }

}  // namespace imsmc::oracle
