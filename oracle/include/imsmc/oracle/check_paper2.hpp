// Back-to-back checking of external paper-2 controllers (`imsmc check`, issue 7 item 4):
// block_control traces (either mode, from the spec's `mode`) and flux_load_observer traces.
#ifndef IMSMC_ORACLE_CHECK_PAPER2_HPP
#define IMSMC_ORACLE_CHECK_PAPER2_HPP

#include <cstdint>
#include <string>

#include "imsmc/oracle/json_io.hpp"

namespace imsmc::oracle {

/// Counts of a checked trace; `first_mismatch` has k, line, field, both values (hex), tolerance.
struct Paper2TraceTally {
  std::uint64_t match = 0, boundary = 0, mismatch = 0;
  double max_error_ulps = 0;
  Json first_mismatch = nullptr;
  std::string trace_kind;  ///< "block_control" or "flux_load_observer"
};

/// Checks a trace recorded from an external block controller or flux/load observer against the
/// reference at Float128. The kind is told by the header: a trace with an `omega_hat` column is a
/// flux_load_observer trace, otherwise a block_control trace (columns of issue 7).
/// `scalar` is "float" or "double". @throws InputError for a malformed trace (exit 2).
Paper2TraceTally check_paper2_trace(const Json& spec, const std::string& trace_path, const std::string& scalar);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_CHECK_PAPER2_HPP
