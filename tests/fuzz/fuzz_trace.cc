// Fuzz target `trace`: the bytes of a CSV trace as `imsmc check` reads them — the streaming
// TraceReader (header, rows, k, cells), then every cell as a float and as a double.
// The reader takes a path, so each input is written to one temporary file per process.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_contract.hpp"
#include "imsmc/oracle/io/trace_csv.hpp"

namespace imsmc::fuzz::trace_target {

namespace {

constexpr const char* kTarget = "trace";

const std::string& scratch_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string pattern = std::string(dir != nullptr ? dir : "/tmp") + "/imsmc-fuzz-trace-XXXXXX";
    const int fd = mkstemp(pattern.data());
    if (fd < 0) imsmc::fuzz::report_finding(kTarget, "harness: cannot create a temporary file");
    close(fd);
    std::atexit([] { std::remove(scratch_path().c_str()); });
    return pattern;
  }();
  return path;
}

void write_scratch(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(scratch_path().c_str(), "wb");
  if (f == nullptr || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) {
    imsmc::fuzz::report_finding(kTarget, "harness: cannot write the temporary file");
  }
}

}  // namespace

IMSMC_FUZZ_TARGET(kTarget) {
  imsmc::fuzz::set_current_input(data, size);
  write_scratch(data, size);
  imsmc::fuzz::expect_success_or_input_error(kTarget, [&] {
    imsmc::oracle::TraceReader reader(scratch_path());
    reader.require({"k"});
    imsmc::oracle::TraceRow row;
    while (reader.next(row)) {
      for (std::size_t c = 0; c < reader.columns().size(); ++c) {
        imsmc::fuzz::expect_success_or_input_error(kTarget, [&] {
          (void)imsmc::oracle::cell_value<float>(reader, row, c);
          (void)imsmc::oracle::cell_value<double>(reader, row, c);
        });
      }
    }
  });
  return 0;
}

}  // namespace imsmc::fuzz::trace_target
