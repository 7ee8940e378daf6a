#include "support/run_command.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_text(const std::string& path) { return slurp(path); }

namespace {

// Runs `exe` with `args`, stdin from `input` (written to a file), stdout and stderr to files
// (no pipes: no deadlock on large outputs, no threads); `while_running(pid)` runs between the
// start and the wait.
template <typename WhileRunning>
CommandResult spawn_and_wait(const std::string& exe, const std::vector<std::string>& args, const std::string& input,
                             WhileRunning while_running) {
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
  if (rc != 0) throw std::runtime_error("cannot start " + exe);
  while_running(pid);
  int status = 0;
  waitpid(pid, &status, 0);
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace

CommandResult run_program(const std::string& exe, const std::vector<std::string>& args, const std::string& input) {
  return spawn_and_wait(exe, args, input, [](pid_t) {});
}

CommandResult run_imsmc(const std::vector<std::string>& args, const std::string& input) {
  return run_program(IMSMC_EXE, args, input);
}

CommandResult run_imsmc_interrupted(const std::vector<std::string>& args, int signal, double after_seconds) {
  return spawn_and_wait(IMSMC_EXE, args, {}, [&](pid_t pid) {
    usleep(static_cast<useconds_t>(after_seconds * 1e6));
    kill(pid, signal);
  });
}

}  // namespace imsmc::test
