// Runs the built `imsmc` executable (or another test program) for CLI tests: arguments, stdin
// text, captured output.
#ifndef IMSMC_TESTS_SUPPORT_RUN_COMMAND_HPP
#define IMSMC_TESTS_SUPPORT_RUN_COMMAND_HPP

#include <string>
#include <vector>

namespace imsmc::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs the executable at path `exe` with `args` (no shell), feeding `input` on stdin.
CommandResult run_program(const std::string& exe, const std::vector<std::string>& args, const std::string& input = {});

/// Runs IMSMC_EXE with `args` (no shell), feeding `input` on stdin.
CommandResult run_imsmc(const std::vector<std::string>& args, const std::string& input = {});

/// Runs IMSMC_EXE with `args` (stdin empty) and sends it `signal` after
/// `after_seconds` (if it is still running); the exit code is the process's own (128 + signal
/// when it died of the signal without handling it).
CommandResult run_imsmc_interrupted(const std::vector<std::string>& args, int signal, double after_seconds);

/// A fresh empty directory under the test's temporary area, removed by the caller or at exit.
std::string make_temp_dir(const std::string& tag);

/// Writes a file (test fixture), throwing on failure.
void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);

/// Sets the environment variable `name` to `value` for this process and the commands it runs,
/// until the object goes (then restores the previous value, or unsets it).
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::string& value);
  ~ScopedEnv();
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  bool had_value_ = false;
  std::string previous_;
};

/// Turns the figures of `imsmc simulate` and `imsmc evidence` off (an empty IMSMC_GNUPLOT,
/// docs/scenarios.md) for a test that reads none of them: gnuplot is most of a bundle's time.
struct NoFigures : ScopedEnv {
  NoFigures() : ScopedEnv("IMSMC_GNUPLOT", "") {}
};

/// A scratch directory (make_temp_dir) removed with everything in it when the object goes.
struct TempDir {
  explicit TempDir(const std::string& tag) : dir(make_temp_dir(tag)) {}
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// Writes `text` to DIR/name and returns that path.
  std::string put(const std::string& name, const std::string& text) const;
  const std::string dir;
};

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_RUN_COMMAND_HPP
