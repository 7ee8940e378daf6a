// integrate.hpp instantiated for float128 (one scalar per translation unit: RKF78 is heavy).
#include "integrate_impl.hpp"

namespace imsmc::reference {
IMSMC_INTEGRATE_INSTANTIATE(::imsmc::reference::Float128)
}  // namespace imsmc::reference
