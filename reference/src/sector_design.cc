// PR-sector design instantiations for double and Float128 (bodies in sector_design_impl.hpp).
#include "sector_design_impl.hpp"

namespace imsmc::reference {
IMSMC_SECTOR_DESIGN_INSTANTIATE(double)
IMSMC_SECTOR_DESIGN_INSTANTIATE(Float128)
}  // namespace imsmc::reference
