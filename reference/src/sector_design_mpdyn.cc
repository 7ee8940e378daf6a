// PR-sector design instantiations for MpDyn (bodies in sector_design_impl.hpp).
#include "sector_design_impl.hpp"

namespace imsmc::reference {
IMSMC_SECTOR_DESIGN_INSTANTIATE(MpDyn)
}  // namespace imsmc::reference
