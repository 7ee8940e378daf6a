// One program, built several times with different flags (tests/production/CMakeLists.txt): with
// the project's flags, as every other test; with IMSMC_TIMED_PRODUCTION_OPTIONS, the extra flags
// of the benchmark's timed production translation unit; and with -ffast-math, a control that
// must change bits. It prints the running hash of every production output bit after each block
// of samples; vectoriser_bitwise_test.cc compares the copies' outputs. Separate programs, not
// one binary with two object files: inline functions (the cores' step()) are COMDAT and the
// linker would keep one copy for both.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "all_cores_loop.hpp"
#include "production_inputs.hpp"

namespace imsmc::production::test {
namespace {

constexpr int kBlock = 1000;  // samples between two printed hashes

/// Block control (full-state mode) stepped as the benchmark's step/block_control/<impl> loop
/// steps it: its gains, and its 1024 samples (bench/production_inputs.hpp) cycled. The
/// samples include saturated and unsaturated ones.
template <typename T>
class BlockControlSweep {
 public:
  void run(int samples, BitHash& h) noexcept {
    for (int k = 0; k < samples; ++k) {
      const auto out = core_.step(inputs_[next_]);
      next_ = (next_ + 1) % inputs_.size();
      h.add(out.u), h.add(out.u_eq), h.add(out.S), h.add(out.Im_hat_next), h.add(out.saturated), h.add(out.status);
    }
  }

 private:
  BlockControl<T> core_{BlockControlGains<T>::from_motor({14, 0.4, 0.377, 10.1, 0.4128, 2, 0.01}, 0.001, 0.9, 0.9,
                                                         330.0, 1.9, BlockControlMode::kFullState)
                            .gains};
  std::vector<BlockControlInput<T>> inputs_ = imsmc::bench::block_control_inputs<T>();
  std::size_t next_ = 0;
};

/// Prints "<name> <samples so far> <hash>" after every kBlock samples.
template <typename Loop>
void print_hashes(const char* name, int samples) {
  Loop loop;
  BitHash h;
  for (int done = 0; done < samples; done += kBlock) {
    loop.run(kBlock, h);
    std::printf("%s %d %016llx\n", name, done + kBlock, static_cast<unsigned long long>(h.value()));
  }
}

}  // namespace
}  // namespace imsmc::production::test

int main() {
  using namespace imsmc::production::test;
  print_hashes<AllCoresLoop<float>>("all_cores_float", 20000);
  print_hashes<AllCoresLoop<double>>("all_cores_double", 20000);
  print_hashes<BlockControlSweep<float>>("block_control_float", 100000);
  print_hashes<BlockControlSweep<double>>("block_control_double", 100000);
  return 0;
}
