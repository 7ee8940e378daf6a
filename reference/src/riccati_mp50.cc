// CARE/DARE instantiation for Mp50 (one multiprecision scalar per translation unit).
#include "riccati_impl.hpp"

namespace imsmc::reference {
IMSMC_RICCATI_INSTANTIATE(Mp50)
}  // namespace imsmc::reference
