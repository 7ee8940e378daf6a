// PR-sector design instantiations for Mp50 (bodies in sector_design_impl.hpp).
#include "sector_design_impl.hpp"

namespace imsmc::reference {
IMSMC_SECTOR_DESIGN_INSTANTIATE(Mp50)
}  // namespace imsmc::reference
