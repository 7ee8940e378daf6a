// General PR-sector instantiations for MpDyn (bodies in general_sector_impl.hpp).
#include "general_sector_impl.hpp"

namespace imsmc::reference {
IMSMC_GENERAL_SECTOR_INSTANTIATE(MpDyn)
}  // namespace imsmc::reference
