// CARE/DARE instantiation for MpDyn (one multiprecision scalar per translation unit).
#include "riccati_impl.hpp"

namespace imsmc::reference {
IMSMC_RICCATI_INSTANTIATE(MpDyn)
}  // namespace imsmc::reference
