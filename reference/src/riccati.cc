// CARE/DARE instantiations for double and Float128 (bodies in riccati_impl.hpp).
#include "riccati_impl.hpp"

namespace imsmc::reference {
IMSMC_RICCATI_INSTANTIATE(double)
IMSMC_RICCATI_INSTANTIATE(Float128)
}  // namespace imsmc::reference
