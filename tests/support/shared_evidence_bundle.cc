// The shared evidence bundle (see shared_evidence_bundle.hpp).
#include "support/shared_evidence_bundle.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

// The bundle this process wrote itself, removed with the process's static objects.
struct OwnBundle {
  TempDir dir{"shared-evidence"};
  std::string bundle = dir.dir + "/b";
  OwnBundle() {
    // The same run as tests/make_shared_evidence_bundle.cmake, the fixture's script.
    const CommandResult r = run_imsmc(shared_evidence_bundle_arguments(bundle));
    if (r.exit_code != 0) {
      throw std::runtime_error("imsmc evidence for the shared bundle exited " + std::to_string(r.exit_code) + ":\n" +
                               r.out + r.err);
    }
  }
};

}  // namespace

std::vector<std::string> shared_evidence_bundle_arguments(const std::string& out) {
  return {"evidence", "--out", out, "--cases", IMSMC_SHARED_EVIDENCE_CASES, "--seed", IMSMC_SHARED_EVIDENCE_SEED};
}

const std::string& shared_evidence_bundle() {
  static const std::string from_fixture = [] {
    const char* dir = std::getenv("IMSMC_SHARED_EVIDENCE_BUNDLE");
    return std::string(dir != nullptr ? dir : "");
  }();
  if (!from_fixture.empty()) return from_fixture;
  static const OwnBundle own;
  return own.bundle;
}

void copy_shared_evidence_bundle(const std::string& dir) {
  std::filesystem::copy(shared_evidence_bundle(), dir, std::filesystem::copy_options::recursive);
}

}  // namespace imsmc::test
