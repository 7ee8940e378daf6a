// `imsmc evidence` (not implemented yet: see the open issues).
#include <stdexcept>

#include "imsmc/oracle/commands.hpp"

namespace imsmc::oracle {

int run_evidence(const EvidenceOptions&) { throw std::runtime_error("imsmc evidence is not implemented yet"); }

}  // namespace imsmc::oracle
