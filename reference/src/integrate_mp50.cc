// integrate.hpp instantiated for mp50 (one scalar per translation unit: RKF78 is heavy).
#include "integrate_impl.hpp"

namespace imsmc::reference {
IMSMC_INTEGRATE_INSTANTIATE(::imsmc::reference::Mp50)
}  // namespace imsmc::reference
