// Runs a program under a wall-clock limit (the mutation campaign's per-run timeout), measuring
// how long it took. Apart from run_command.hpp so that the many CLI tests do not depend on it.
#ifndef IMSMC_TESTS_SUPPORT_RUN_TIMED_HPP
#define IMSMC_TESTS_SUPPORT_RUN_TIMED_HPP

#include <string>
#include <vector>

#include "support/run_command.hpp"

namespace imsmc::test {

struct TimedResult : CommandResult {
  bool timed_out = false;  ///< killed (SIGKILL) after the limit; exit_code is then 128 + 9
  double seconds = 0;      ///< wall-clock time from the start to the end of the wait
};

/// Runs the executable at path `exe` with `args` (no shell), feeding `input` on stdin, and kills
/// it when it is still running after `timeout_seconds` of wall-clock time.
TimedResult run_program_timed(const std::string& exe, const std::vector<std::string>& args, const std::string& input,
                              double timeout_seconds);

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_RUN_TIMED_HPP
