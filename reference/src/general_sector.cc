// General PR-sector instantiations for double and Float128 (bodies in general_sector_impl.hpp).
#include "general_sector_impl.hpp"

namespace imsmc::reference {
IMSMC_GENERAL_SECTOR_INSTANTIATE(double)
IMSMC_GENERAL_SECTOR_INSTANTIATE(Float128)
}  // namespace imsmc::reference
