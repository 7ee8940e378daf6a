// General PR-sector instantiations for Mp50 (bodies in general_sector_impl.hpp).
#include "general_sector_impl.hpp"

namespace imsmc::reference {
IMSMC_GENERAL_SECTOR_INSTANTIATE(Mp50)
}  // namespace imsmc::reference
