// integrate.hpp instantiated for mpdyn (one scalar per translation unit: RKF78 is heavy).
#include "integrate_impl.hpp"

namespace imsmc::reference {
IMSMC_INTEGRATE_INSTANTIATE(::imsmc::reference::MpDyn)
}  // namespace imsmc::reference
