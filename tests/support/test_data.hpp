// The project's own test data (tests/data/): one reader for every test that needs it.
#ifndef IMSMC_TESTS_SUPPORT_TEST_DATA_HPP
#define IMSMC_TESTS_SUPPORT_TEST_DATA_HPP

#include <string>
#include <vector>

namespace imsmc::test {

/// Absolute path of `name` in tests/data/ of the source tree.
std::string test_data_path(const std::string& name);

/// One data line of a JSON Lines file, with its 1-based line number (for messages).
struct DataLine {
  int number = 0;
  std::string text;
};

/// The data lines of tests/data/reference-vectors.jsonl (comments and blank lines dropped),
/// read once. Provenance and coverage: tests/data/README.md.
/// @throws std::runtime_error naming the file when it is missing, unreadable or has no data,
///         so a test that needs it fails with that message instead of running on nothing.
const std::vector<DataLine>& reference_vector_lines();

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_TEST_DATA_HPP
