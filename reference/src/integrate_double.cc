// integrate.hpp instantiated for double (one scalar per translation unit: RKF78 is heavy).
#include "integrate_impl.hpp"

namespace imsmc::reference {
IMSMC_INTEGRATE_INSTANTIATE(double)
}  // namespace imsmc::reference
