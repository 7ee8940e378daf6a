// The discrete PR-sector law ([P1 (47)]) in closed loop with the paper-1 design model
// x' = A x + B u, A = [[0, 1], [0, -0.1]], B = [0, 182.655] ([P1 defaults]), sampled exactly at
// Ts = 0.01 s, from x0 = (-3.14, 0). Prints the `imsmc check` trace k,x1,x2,u with exact hex
// floats over semihosting; on hardware, send the same lines over a UART (docs/target.md).
#include <imsmc/production.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "gains.hpp"
#include "pil_runtime.h"

namespace {

void put(const char* s) { pil_puts(s); }

// The exact hex-float literal of a float ("-0x1.8p+1"; "0x0p+0"; subnormals "0x0.<f>p-126").
void put_hex(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (bits >> 31) put("-");
  const int biased = static_cast<int>((bits >> 23) & 0xFF);
  std::uint32_t fraction = (bits & 0x7FFFFF) << 1;  // 24 bits: six hex digits
  if (biased == 0 && fraction == 0) return put("0x0p+0");
  put(biased == 0 ? "0x0" : "0x1");
  char text[16];
  int n = 0;
  int digits = 6;
  while (digits > 0 && (fraction & 0xF) == 0) fraction >>= 4, --digits;
  if (digits > 0) {
    text[n++] = '.';
    for (int i = digits - 1; i >= 0; --i) text[n + i] = "0123456789abcdef"[(fraction >> (4 * (digits - 1 - i))) & 0xF];
    n += digits;
  }
  const int e = biased == 0 ? -126 : biased - 127;
  text[n++] = 'p';
  text[n++] = e < 0 ? '-' : '+';
  const int a = e < 0 ? -e : e;
  if (a >= 100) text[n++] = static_cast<char>('0' + a / 100);
  if (a >= 10) text[n++] = static_cast<char>('0' + a / 10 % 10);
  text[n++] = static_cast<char>('0' + a % 10);
  pil_write(text, static_cast<std::size_t>(n));
}

void put_uint(unsigned v) {
  char d[12];
  int n = 0;
  do d[n++] = static_cast<char>('0' + v % 10), v /= 10;
  while (v != 0);
  while (n > 0) pil_write(&d[--n], 1);
}

}  // namespace

int main() {
  imsmc::production::PrSectorDiscrete<float, 2> law(fw::gains::make_pr_sector_discrete_gains());
  if (law.gains_status() != imsmc::production::Status::kOk) return 1;
  // Exact sampling of the design model: with e = (e^{aT} - 1)/a,
  // Phi = [[1, e], [0, e^{aT}]], Gamma = b [(e - T)/a, e] (a = -0.1, b = 182.655, T = 0.01).
  const double a = -0.1, b = 182.655, T = 0.01, e = std::expm1(a * T) / a;
  const double phi01 = e, phi11 = std::exp(a * T), gamma0 = b * (e - T) / a, gamma1 = b * e;
  std::array<double, 2> x{-3.14, 0.0};
  put("k,x1,x2,u\n");
  for (unsigned k = 0; k < 300; ++k) {
    const std::array<float, 2> xs{static_cast<float>(x[0]), static_cast<float>(x[1])};
    const auto out = law.step(xs);
    if (imsmc::production::is_fault(out.status)) return 1;
    put_uint(k);
    for (float v : {xs[0], xs[1], out.u}) {
      put(",");
      put_hex(v);
    }
    put("\n");
    const double u = out.u;
    x = {x[0] + phi01 * x[1] + gamma0 * u, phi11 * x[1] + gamma1 * u};
  }
  return 0;
}
