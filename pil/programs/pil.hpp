// Shared part of the target-in-the-loop programs (docs/target.md): exact hex-float output of
// trace cells in the `imsmc check` format (docs/cli.md, "Traces for `imsmc check`"), and the
// per-step instruction count from SysTick under QEMU's -icount. C++17, no heap, no exceptions.
#ifndef IMSMC_PIL_PROGRAMS_PIL_HPP
#define IMSMC_PIL_PROGRAMS_PIL_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "pil_runtime.h"

#ifndef IMSMC_PIL_FAULT
#define IMSMC_PIL_FAULT 0
#endif

namespace pil {

/// 1 + 2^-12: the relative error of the injected gain fault (IMSMC_PIL_FAULT=1).
inline constexpr double kFaultFactor = 1.0 + 1.0 / 4096.0;

/// The gain as built, or off by 2^-12 relative when the program is the fault-injection build.
template <typename T>
constexpr T maybe_faulty(T gain) {
  return IMSMC_PIL_FAULT ? static_cast<T>(static_cast<double>(gain) * kFaultFactor) : gain;
}

inline void put(const char* s) { pil_puts(s); }

inline void put_uint(std::uint64_t v) {
  char digits[24];
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  char out[24];
  for (std::size_t i = 0; i < n; ++i) out[i] = digits[n - 1 - i];
  pil_write(out, n);
}

inline void put_int(long long v) {
  if (v < 0) {
    pil_write("-", 1);
    put_uint(static_cast<std::uint64_t>(-(v + 1)) + 1);
  } else {
    put_uint(static_cast<std::uint64_t>(v));
  }
}

/// The exact hex-float literal of a finite float or double ("-0x1.8p+1", "0x0p+0"; subnormals
/// as "0x0.<fraction>p-126" resp. "p-1022"), which `imsmc check` reads exactly.
template <typename T>
void put_hex(T value) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
  using Bits = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
  constexpr int kFractionBits = std::is_same_v<T, float> ? 23 : 52;
  constexpr int kBias = std::is_same_v<T, float> ? 127 : 1023;
  Bits bits;
  std::memcpy(&bits, &value, sizeof bits);
  const bool negative = (bits >> (sizeof(Bits) * 8 - 1)) != 0;
  const int biased = static_cast<int>((bits >> kFractionBits) & ((Bits(1) << (sizeof(Bits) * 8 - 1 - kFractionBits)) - 1));
  // The fraction left-aligned on a hex-digit boundary (23 bits -> 6 digits, 52 -> 13).
  constexpr int kDigits = (kFractionBits + 3) / 4;
  Bits fraction = (bits & ((Bits(1) << kFractionBits) - 1)) << (kDigits * 4 - kFractionBits);
  if (negative) pil_write("-", 1);
  if (biased == 0 && fraction == 0) {
    pil_write("0x0p+0", 6);
    return;
  }
  pil_write(biased == 0 ? "0x0" : "0x1", 3);
  int digits = kDigits;
  while (digits > 0 && (fraction & 0xF) == 0) {
    fraction >>= 4;
    --digits;
  }
  if (digits > 0) {
    char hex[16];
    for (int i = digits - 1; i >= 0; --i) {
      hex[i] = "0123456789abcdef"[fraction & 0xF];
      fraction >>= 4;
    }
    pil_write(".", 1);
    pil_write(hex, static_cast<std::size_t>(digits));
  }
  const int exponent = biased == 0 ? 1 - kBias : biased - kBias;
  pil_write(exponent < 0 ? "p-" : "p+", 2);
  put_uint(static_cast<std::uint64_t>(exponent < 0 ? -exponent : exponent));
}

/// One trace cell: a comma, then the value.
template <typename T>
void cell(T value) {
  pil_write(",", 1);
  put_hex(value);
}

/// SysTick ticks taken by body(); the compiler barriers keep the body between the two reads.
template <typename Body>
std::uint32_t ticks_of(Body&& body) {
  const std::uint32_t start = pil_timer_now();
  __asm__ volatile("" ::: "memory");
  body();
  __asm__ volatile("" ::: "memory");
  return pil_ticks_between(start, pil_timer_now());
}

/// Converts SysTick ticks to executed instructions. Under -icount every instruction advances
/// the guest clock by the same time, so an interval's ticks are proportional to its instruction
/// count; the factor is measured on 1000 NOPs, and the reads' own cost on an empty interval.
class InstructionCounter {
 public:
  // Out of line: GCC sizes an asm statement by its line count, not by what .rept expands to, so
  // inlined into a caller the 2000 bytes of NOPs push the caller's literal pool out of vldr range
  // (assembler: "co-processor offset out of range", seen on the Cortex-M7 build).
  [[gnu::noinline]] InstructionCounter() {
    pil_timer_start();
    empty_ = ticks_of([] {});
    const std::uint32_t nops = ticks_of([] { __asm__ volatile(".rept 1000\n\tnop\n\t.endr"); });
    per_1000_ = nops - empty_;
  }
  /// Instructions executed by body() (to the nearest; exact when ticks per instruction > 4).
  template <typename Body>
  std::uint32_t count(Body&& body) const {
    const std::uint32_t t = ticks_of(body);
    const std::uint32_t net = t > empty_ ? t - empty_ : 0;
    return static_cast<std::uint32_t>((2000ull * net + per_1000_) / (2ull * per_1000_));
  }
  std::uint32_t ticks_per_1000() const { return per_1000_; }
  std::uint32_t empty_ticks() const { return empty_; }

 private:
  std::uint32_t empty_ = 0, per_1000_ = 1;
};

/// The first comment lines of a trace: which program, scalar, flags, and the calibration.
inline void header_comment(const char* core, const char* scalar, const InstructionCounter& counter) {
  put("# imsmc-pil core=");
  put(core);
  put(" scalar=");
  put(scalar);
  put(" cpu=" IMSMC_PIL_CPU " fp_contract=" IMSMC_PIL_FP_CONTRACT " fault=");
  put_uint(IMSMC_PIL_FAULT);
  put("\n# imsmc-pil calibration ticks_per_1000_insns=");
  put_uint(counter.ticks_per_1000());
  put(" empty_ticks=");
  put_uint(counter.empty_ticks());
  put("\n");
}

/// The end of a row: the step's instruction count (extra column `insns`) and the newline.
inline void end_row(std::uint32_t insns) {
  put(",");
  put_uint(insns);
  put("\n");
}

/// The closing comment: sample count and the number of fault statuses the core returned.
inline void footer_comment(int samples, int faults) {
  put("# imsmc-pil end samples=");
  put_uint(static_cast<std::uint64_t>(samples));
  put(" faults=");
  put_uint(static_cast<std::uint64_t>(faults));
  put("\n");
}

}  // namespace pil

#endif  // IMSMC_PIL_PROGRAMS_PIL_HPP
