// The command-line contract shared by every subcommand: exit codes, the JSON error object,
// atomic output files and staged output directories (docs/cli.md, "Exit codes").
#ifndef IMSMC_ORACLE_CONTRACT_HPP
#define IMSMC_ORACLE_CONTRACT_HPP

#include <filesystem>
#include <string>

#include "imsmc/oracle/json_io.hpp"

namespace imsmc::oracle {

/// Exit codes of `imsmc` (documented in README.md and docs/cli.md).
enum ExitCode : int {
  kExitOk = 0,            ///< success, all checks passed
  kExitViolation = 1,     ///< a check ran and found a violation (mismatch, failed obligation)
  kExitInvalidInput = 2,  ///< invalid input or usage
  kExitInternal = 3,      ///< internal error (a bug, or a numerical method that failed)
};

/// {"error": {"code": ..., "field": ..., "message": ...}}
Json error_object(const std::string& code, const std::string& field, const std::string& message);

/// Writes `content` to `path` atomically: a temporary file in the same directory, flushed and
/// closed, then renamed over `path`. On any failure the temporary is removed and
/// InputError("io_error", path, ...) is thrown; `path` is then untouched.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// An output directory built in a hidden sibling (DIR.tmp-XXXX) and renamed into place by
/// commit(). Without commit() (an exception, an early return) the staging directory is removed,
/// so a failed run leaves nothing behind. An existing DIR is replaced only on commit.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  /// Where to write files now.
  const std::filesystem::path& staging() const { return staging_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_CONTRACT_HPP
