// Exit codes, the JSON error object, atomic outputs and the interrupt cleanup of the
// command-line contract (docs/cli.md, "Common rules").
#include "imsmc/oracle/io/contract.hpp"

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>
#include <set>
#include <system_error>
#include <thread>

#include <pthread.h>
#include <unistd.h>

#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace fs = std::filesystem;
namespace {

// A name unique enough for siblings of one output (pid + random suffix).
std::string unique_suffix() {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  char buf[32];
  std::snprintf(buf, sizeof buf, "%d-%08llx", static_cast<int>(getpid()),
                static_cast<unsigned long long>(rng() & 0xffffffffULL));
  return buf;
}

// Paths of partial outputs (temporary files, staging directories) that an interrupt removes.
// The mutex also orders an interrupt against a commit: a path is either moved into place or
// removed, never half of each.
struct PartialOutputs {
  std::mutex mutex;
  std::set<fs::path> paths;
};
PartialOutputs& partial_outputs() {
  static PartialOutputs registry;
  return registry;
}

void track(const fs::path& p) {
  std::lock_guard<std::mutex> lock(partial_outputs().mutex);
  partial_outputs().paths.insert(p);
}
void untrack(const fs::path& p) {
  std::lock_guard<std::mutex> lock(partial_outputs().mutex);
  partial_outputs().paths.erase(p);
}

const char* kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::symlink: return "a symbolic link";
    default: return "not a regular file";
  }
}

fs::path parent_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

}  // namespace

Json error_object(const std::string& code, const std::string& field, const std::string& message) {
  // Fields and messages may quote user input: never let an ill-formed byte make the error
  // object itself undumpable.
  return Json{{"error", {{"code", sanitize_text(code)}, {"field", sanitize_text(field)}, {"message", sanitize_text(message)}}}};
}

fs::path resolve_output_file(const fs::path& path, const std::string& option) {
  if (path.empty()) throw InputError("usage", option, "empty file name");
  std::error_code ec;
  fs::path target = path;
  // A symbolic link is written through to the regular file it names; the link stays.
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    if (hops == 40) throw InputError("io_error", path.string(), "too many levels of symbolic links");
    const fs::path next = fs::read_symlink(target, ec);
    if (ec) throw InputError("io_error", path.string(), "cannot read the symbolic link");
    target = next.is_absolute() ? next : parent_of(target) / next;
    if (!fs::exists(fs::symlink_status(target, ec))) {
      throw InputError("io_error", path.string(), "is a dangling symbolic link (to " + target.string() + ")");
    }
  }
  const fs::file_status status = fs::symlink_status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw InputError("not_a_regular_file", path.string(),
                     std::string("exists and is ") + kind_of(status.type()) + "; imsmc writes regular files only");
  }
  const fs::path dir = parent_of(target);
  if (!fs::is_directory(dir, ec)) throw InputError("io_error", path.string(), "directory " + dir.string() + " does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw InputError("io_error", path.string(), "directory " + dir.string() + " is not writable");
  return target;
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  const fs::path target = resolve_output_file(path, path.string());
  const fs::path tmp = parent_of(target) / ("." + target.filename().string() + ".tmp-" + unique_suffix());
  track(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      untrack(tmp);
      throw InputError("io_error", path.string(), "cannot create a file in " + parent_of(target).string());
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      untrack(tmp);
      throw InputError("io_error", path.string(), "write failed (disk full?)");
    }
  }
  std::lock_guard<std::mutex> lock(partial_outputs().mutex);
  std::error_code ec;
  fs::rename(tmp, target, ec);
  partial_outputs().paths.erase(tmp);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError("io_error", path.string(), "cannot rename into place: " + ec.message());
  }
}

bool written_by_imsmc(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(dir / kOutputMarker, ec));
}

void check_output_directory(const fs::path& target, bool force, const std::string& option) {
  if (target.empty()) throw InputError("usage", option, "empty output directory name");
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) return;
  if (fs::is_symlink(status) || !fs::is_directory(status)) {
    throw InputError("output_exists", target.string(),
                     std::string("exists and is ") + (fs::is_regular_file(status) ? "a regular file" : kind_of(status.type())) +
                         "; imsmc writes a new directory and will not replace it (choose another " + option + ")");
  }
  if (!force && !written_by_imsmc(target)) {
    throw InputError("output_exists", target.string(),
                     "exists and was not written by imsmc (it has no " + std::string(kOutputMarker) +
                         " marker); choose another " + option + ", remove it, or pass --force to replace it");
  }
}

StagedDirectory::StagedDirectory(fs::path target, bool force, const std::string& option)
    : target_(std::move(target)), force_(force) {
  if (!target_.empty() && target_.filename().empty()) target_ = target_.parent_path();  // "out/" -> "out"
  check_output_directory(target_, force_, option);
  const fs::path parent = parent_of(target_);
  std::error_code ec;
  fs::create_directories(parent, ec);
  staging_ = parent / ("." + target_.filename().string() + ".tmp-" + unique_suffix());
  track(staging_);
  if (!fs::create_directory(staging_, ec) || ec) {
    untrack(staging_);
    throw InputError("io_error", target_.string(), "cannot create a staging directory in " + parent.string());
  }
  std::ofstream marker(staging_ / kOutputMarker, std::ios::binary);
  marker << "Written by imsmc. imsmc may replace this directory when it is named by --out again.\n";
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::lock_guard<std::mutex> lock(partial_outputs().mutex);
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    partial_outputs().paths.erase(staging_);
  }
}

void StagedDirectory::commit() {
  // Re-checked: the target may have appeared while the run went on.
  check_output_directory(target_, force_, "--out");
  std::lock_guard<std::mutex> lock(partial_outputs().mutex);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    // Swap the old directory out first, so a failed rename keeps it.
    const fs::path old = parent_of(target_) / ("." + target_.filename().string() + ".old-" + unique_suffix());
    fs::rename(target_, old, ec);
    if (ec) throw InputError("io_error", target_.string(), "cannot replace existing output: " + ec.message());
    fs::rename(staging_, target_, ec);
    if (ec) {
      std::error_code ignored;
      fs::rename(old, target_, ignored);
      throw InputError("io_error", target_.string(), "cannot move output into place: " + ec.message());
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, target_, ec);
    if (ec) throw InputError("io_error", target_.string(), "cannot move output into place: " + ec.message());
  }
  partial_outputs().paths.erase(staging_);
  committed_ = true;
}

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    sigaddset(&signals, SIGHUP);
    // Blocked in every thread (the workers inherit the mask); one thread waits for them and
    // cleans up in ordinary, not signal-handler, context.
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    std::thread([signals] {
      int signal = 0;
      if (sigwait(&signals, &signal) != 0) return;
      std::lock_guard<std::mutex> lock(partial_outputs().mutex);
      std::error_code ignored;
      for (const fs::path& p : partial_outputs().paths) fs::remove_all(p, ignored);
      const char* name = signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "SIGHUP";
      std::cerr << "imsmc: interrupted by " << name << ": partial output removed" << std::endl;
      _exit(128 + signal);
    }).detach();
  });
}

}  // namespace imsmc::oracle
