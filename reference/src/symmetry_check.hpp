// The exact symmetry check of the spec validation (not installed): defined and instantiated for
// every reference scalar in validate.cc (which check_spd uses), also used by the general sector
// design (general_sector_impl.hpp).
#ifndef IMSMC_REFERENCE_SRC_SYMMETRY_CHECK_HPP
#define IMSMC_REFERENCE_SRC_SYMMETRY_CHECK_HPP

#include <string>

#include "imsmc/reference/specs.hpp"

namespace imsmc::reference::detail {

/// M(i, j) == M(j, i) bit for bit.
/// @throws InputError("not_symmetric", field, ...) naming the first differing entry.
template <typename T>
void check_exactly_symmetric(const Mat<T>& M, const std::string& field);

}  // namespace imsmc::reference::detail

#endif  // IMSMC_REFERENCE_SRC_SYMMETRY_CHECK_HPP
