// Uses one thing from each installed layer and checks it, so a broken install fails the test.
#include <imsmc/production.hpp>
#include <imsmc/reference/numeric_io.hpp>

#include <cstdio>
#include <cstring>

int main() {
  const double x = imsmc::reference::parse_scalar<double>("0x1.8p+1");
  const bool ok = x == 3.0 && std::strcmp(imsmc::production::kVersion, "") != 0;
  std::printf("consumer: parse_scalar(0x1.8p+1) = %g, production %s: %s\n", x,
              imsmc::production::kVersion, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
