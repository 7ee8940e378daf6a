// The evidence bundle several test processes read instead of each writing its own
// (docs/testing.md, "Shared evidence bundle").
#ifndef IMSMC_TESTS_SUPPORT_SHARED_EVIDENCE_BUNDLE_HPP
#define IMSMC_TESTS_SUPPORT_SHARED_EVIDENCE_BUNDLE_HPP

#include <string>
#include <vector>

namespace imsmc::test {

/// The directory of the shared bundle. Under CTest, the one the fixture test
/// `evidence.shared_bundle` wrote (environment IMSMC_SHARED_EVIDENCE_BUNDLE); run alone, one
/// this process writes on the first call and removes at exit.
/// Read only: a test that changes a file works on copy_shared_evidence_bundle.
/// @throws std::runtime_error when the process's own `imsmc evidence` run fails.
const std::string& shared_evidence_bundle();

/// The `imsmc` arguments of the shared bundle's run, writing to `out`:
/// evidence --out OUT --cases N --seed S, N and S set once in tests/CMakeLists.txt.
std::vector<std::string> shared_evidence_bundle_arguments(const std::string& out);

/// A private copy of the shared bundle at `dir` (which must not exist).
void copy_shared_evidence_bundle(const std::string& dir);

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_SHARED_EVIDENCE_BUNDLE_HPP
