#include "support/run_command.hpp"
#include "support/run_timed.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

extern char** environ;

namespace imsmc::test {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string make_temp_dir(const std::string& tag) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("imsmc-" + tag + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

ScopedEnv::ScopedEnv(std::string name, const std::string& value) : name_(std::move(name)) {
  if (const char* old = std::getenv(name_.c_str()); old != nullptr) {
    had_value_ = true;
    previous_ = old;
  }
  ::setenv(name_.c_str(), value.c_str(), 1);
}

ScopedEnv::~ScopedEnv() {
  if (had_value_) {
    ::setenv(name_.c_str(), previous_.c_str(), 1);
  } else {
    ::unsetenv(name_.c_str());
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_text(const std::string& path) { return slurp(path); }

TempDir::~TempDir() {
  std::error_code ignored;  // a destructor does not throw; a leftover scratch dir is harmless
  std::filesystem::remove_all(dir, ignored);
}

std::string TempDir::put(const std::string& name, const std::string& text) const {
  write_text(dir + "/" + name, text);
  return dir + "/" + name;
}

namespace {

// Starts `exe` with `args`, stdin from `input` (written to a file), stdout and stderr to files
// (no pipes: no deadlock on large outputs, no threads); `wait(pid)` returns the wait status, then
// the outputs are collected and the scratch directory removed.
template <typename Wait>
CommandResult spawn_and_wait(const std::string& exe, const std::vector<std::string>& args, const std::string& input,
                             Wait wait) {
  const std::string dir = make_temp_dir("run");
  const std::string in_path = dir + "/stdin", out_path = dir + "/stdout", err_path = dir + "/stderr";
  write_text(in_path, input);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_storage{exe};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::filesystem::remove_all(dir);
    throw std::runtime_error("cannot start " + exe);
  }
  const int status = wait(pid);
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  std::filesystem::remove_all(dir);
  return result;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

CommandResult run_program(const std::string& exe, const std::vector<std::string>& args, const std::string& input) {
  return spawn_and_wait(exe, args, input, wait_for);
}

TimedResult run_program_timed(const std::string& exe, const std::vector<std::string>& args, const std::string& input,
                              double timeout_seconds) {
  TimedResult timed;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  static_cast<CommandResult&>(timed) = spawn_and_wait(exe, args, input, [&](pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (elapsed() > timeout_seconds) {
        kill(pid, SIGKILL);
        timed.timed_out = true;
        return wait_for(pid);
      }
      usleep(500);
    }
    return status;
  });
  timed.seconds = elapsed();
  return timed;
}

CommandResult run_imsmc(const std::vector<std::string>& args, const std::string& input) {
  return run_program(IMSMC_EXE, args, input);
}

CommandResult run_imsmc_interrupted(const std::vector<std::string>& args, int signal, double after_seconds) {
  return spawn_and_wait(IMSMC_EXE, args, {}, [&](pid_t pid) {
    usleep(static_cast<useconds_t>(after_seconds * 1e6));
    kill(pid, signal);
    return wait_for(pid);
  });
}

}  // namespace imsmc::test
