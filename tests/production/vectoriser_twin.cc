// One program, built several times with different flags (tests/production/CMakeLists.txt): with
// the project's flags, as every other test; with IMSMC_TIMED_PRODUCTION_OPTIONS, the extra flags
// of the benchmark's timed production translation unit; and with -ffast-math, a control that
// must change bits. It prints the running hash of every production output bit after each block
// of samples; vectoriser_bitwise_test.cc compares the copies' outputs. Separate programs, not
// one binary with two object files: inline functions (the cores' step()) are COMDAT and the
// linker would keep one copy for both.
#include <cstdint>
#include <cstdio>
#include <random>

#include "all_cores_loop.hpp"

namespace imsmc::production::test {
namespace {

constexpr int kBlock = 1000;  // samples between two printed hashes

/// Block control (full-state mode, as timed by the benchmark) on independent uniform draws of
/// the benchmark's ranges: |omega| <= 150 rad/s, |psi| <= 0.6 Wb (|psi| >= 0.1), |i| <= 6 A,
/// |T_L| <= 1.1 N m; both saturated and unsaturated samples occur.
template <typename T>
class BlockControlSweep {
 public:
  void run(int samples, BitHash& h) noexcept {
    for (int k = 0; k < samples; ++k) {
      const double omega = draw(-150, 150), ia = draw(-6, 6), ib = draw(-6, 6), TL = draw(-1.1, 1.1);
      double pa = draw(-0.6, 0.6);
      const double pb = draw(-0.6, 0.6);
      if (pa * pa + pb * pb < 0.01) pa = 0.3;
      const T w = T(omega), p = T(0.2);
      const auto out =
          core_.step({w, T(ia), T(ib), T(pa), T(pb), T(TL), {w, T(w + T(0.1)), T(w + T(0.2))}, {p, p, p}});
      h.add(out.u), h.add(out.u_eq), h.add(out.S), h.add(out.Im_hat_next), h.add(out.saturated), h.add(out.status);
    }
  }

 private:
  /// U[lo, hi) from the top 53 bits of mt19937_64 (portable, unlike <random>'s distributions).
  double draw(double lo, double hi) noexcept {
    return lo + (hi - lo) * (static_cast<double>(gen_() >> 11) * 0x1p-53);
  }
  BlockControl<T> core_{BlockControlGains<T>::from_motor({14, 0.4, 0.377, 10.1, 0.4128, 2, 0.01}, 0.001, 0.9, 0.9,
                                                         330.0, 1.9, BlockControlMode::kFullState)
                            .gains};
  std::mt19937_64 gen_{20261217};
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
