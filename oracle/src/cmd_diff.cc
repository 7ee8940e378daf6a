// `imsmc diff` (not implemented yet: see the open issues).
#include <stdexcept>

#include "imsmc/oracle/commands.hpp"

namespace imsmc::oracle {

int run_diff(const DiffOptions&) { throw std::runtime_error("imsmc diff is not implemented yet"); }

}  // namespace imsmc::oracle
