// The C99 gains header of `imsmc design --emit-header F.h --lang c`: the deployment records as
// the gains records of the C interface (production/include/imsmc/production_c.h).
#ifndef IMSMC_ORACLE_GAINS_HEADER_C_HPP
#define IMSMC_ORACLE_GAINS_HEADER_C_HPP

#include <string>
#include <vector>

#include "imsmc/oracle/deploy/deployment.hpp"

namespace imsmc::oracle {

/// A C99 header with one `static inline` function per core, `<prefix>_<core>_gains()`, returning
/// the imsmc_<core>_gains_f/_d record (designated initializers, exact hex-float literals), and
/// `<PREFIX>_SPEC_SHA256`. The prefix is the namespace's identifiers joined by '_'
/// ("fw::gains" -> fw_gains), validated as for the C++ header.
/// @throws InputError("invalid_value", "--lang", ...) for a sector law of dimension other than 2
///         (the C interface's n).
std::string gains_header_c(const std::vector<GainsRecord>& records, const std::string& scalar,
                           const std::string& spec_sha256, const std::string& ns = "imsmc_generated");

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_GAINS_HEADER_C_HPP
