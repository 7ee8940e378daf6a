// Exit codes, the JSON error object and atomic outputs of the command-line contract.
#include "imsmc/oracle/contract.hpp"

#include <cstdio>
#include <fstream>
#include <random>
#include <system_error>

#include <unistd.h>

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

}  // namespace

Json error_object(const std::string& code, const std::string& field, const std::string& message) {
  return Json{{"error", {{"code", code}, {"field", field}, {"message", message}}}};
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp-" + unique_suffix());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("io_error", path.string(), "cannot create a file in " + dir.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw InputError("io_error", path.string(), "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError("io_error", path.string(), "cannot rename into place: " + ec.message());
  }
}

StagedDirectory::StagedDirectory(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" -> "out"
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  staging_ = parent / ("." + target_.filename().string() + ".tmp-" + unique_suffix());
  if (!fs::create_directory(staging_, ec) || ec) {
    throw InputError("io_error", target_.string(), "cannot create a staging directory in " + parent.string());
  }
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagedDirectory::commit() {
  std::error_code ec;
  if (fs::exists(target_)) {
    // Swap the old directory out first, so a failed rename keeps it.
    const fs::path old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + unique_suffix());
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
  committed_ = true;
}

}  // namespace imsmc::oracle
