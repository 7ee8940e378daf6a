// A firmware-style use of the installed production headers (C++17, no exceptions, no RTTI):
// one step of the discrete PR-sector law, checked against its closed form.
#include <imsmc/production.hpp>

#include <cstdio>

int main() {
  // Delta_d = 0 puts every x != 0 outside the sector (delta = 0), where u = -(F x) exactly:
  // F x = 0.5 * 1 + 0.25 * 2 = 1 (all values exact in binary).
  imsmc::production::PrSectorDiscreteGains<float, 2> gains{};
  gains.S_d = {1.0f, 0.0f};
  gains.F = {0.5f, 0.25f};
  gains.S_d_Gamma = 2.0f;
  gains.kd_over_abs_sg = 0.0f;
  imsmc::production::PrSectorDiscrete<float, 2> law(gains);
  const auto out = law.step({1.0f, 2.0f});
  const bool ok = out.status == imsmc::production::Status::kOk && out.active && out.u == -1.0f;
  std::printf("firmware consumer: u = %g, production %s: %s\n", static_cast<double>(out.u),
              imsmc::production::kVersion, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
