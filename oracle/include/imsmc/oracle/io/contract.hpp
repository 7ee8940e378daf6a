// The command-line contract shared by every subcommand: exit codes, the JSON error object,
// atomic output files, staged output directories and the interrupt cleanup (docs/cli.md).
#ifndef IMSMC_ORACLE_CONTRACT_HPP
#define IMSMC_ORACLE_CONTRACT_HPP

#include <filesystem>
#include <string>

#include "imsmc/oracle/io/json_io.hpp"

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

/// Name of the marker file in every directory `--out` writes: such a directory may be
/// replaced by a later run; any other existing path is refused (docs/cli.md, "Output files").
inline constexpr const char* kOutputMarker = ".imsmc-output";

/// The regular file to write for `path`: `path` itself, or the file a symbolic link names
/// (written through; the link stays). @throws InputError naming `path` ("usage" for an empty
/// name under `option`, "not_a_regular_file" for a directory, FIFO, device or socket,
/// "io_error" for a missing or unwritable directory or a dangling link). Call it before
/// expensive work to fail early.
std::filesystem::path resolve_output_file(const std::filesystem::path& path, const std::string& option);

/// Writes `content` to `path` atomically: a temporary file in the target's directory, flushed
/// and closed, then renamed over the target (see resolve_output_file). On any failure the
/// temporary is removed and InputError("io_error", path, ...) is thrown; the target is then
/// untouched. An interrupt (install_interrupt_cleanup) removes the temporary too.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// Whether `dir` carries the marker of a directory imsmc wrote.
bool written_by_imsmc(const std::filesystem::path& dir);

/// The rule for an output directory named by `option`: a missing path is fine; an existing
/// directory written by imsmc may be replaced, any other existing directory only with `force`;
/// a file, link, FIFO or device is refused. @throws InputError("output_exists"|"usage", ...).
void check_output_directory(const std::filesystem::path& target, bool force, const std::string& option);

/// An output directory built in a hidden sibling (DIR.tmp-XXXX, holding the marker) and
/// renamed into place by commit(). The constructor applies check_output_directory, so a run
/// that cannot deliver fails before its work. Without commit() (an exception, an early return,
/// an interrupt) the staging directory is removed, so a failed run leaves nothing behind. An
/// existing DIR is replaced only on commit.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target, bool force = false, const std::string& option = "--out");
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  /// Where to write files now.
  const std::filesystem::path& staging() const { return staging_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool force_ = false;
  bool committed_ = false;
};

/// SIGINT, SIGTERM and SIGHUP remove every partial output (temporary files, staging
/// directories) and end the process with exit code 128 + signal (130, 143, 129). Call once,
/// from main, before any thread starts.
void install_interrupt_cleanup();

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_CONTRACT_HPP
