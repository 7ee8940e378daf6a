#include "support/test_data.hpp"

#include <fstream>
#include <stdexcept>

namespace imsmc::test {

std::string test_data_path(const std::string& name) { return std::string(IMSMC_TEST_DATA_DIR) + "/" + name; }

namespace {

std::vector<DataLine> read_data_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("missing test data file " + path + " (tests/data/README.md)");
  std::vector<DataLine> lines;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    lines.push_back({number, line});
  }
  if (in.bad()) throw std::runtime_error("cannot read test data file " + path);
  if (lines.empty()) throw std::runtime_error("test data file " + path + " holds no data lines");
  return lines;
}

}  // namespace

const std::vector<DataLine>& reference_vector_lines() {
  static const std::vector<DataLine> lines = read_data_lines(test_data_path("reference-vectors.jsonl"));
  return lines;
}

}  // namespace imsmc::test
