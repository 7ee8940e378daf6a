// The plant of the check tests' discrete-law traces: paper 1's design model (6) with ZOH in
// closed form ([P1 (41)]: a_f = 0.1, b = 182.655, T = 0.01), and the rows of a faithful trace of
// the production double law of paper 1's discrete spec on it, one 300-sample trajectory from
// x = (-3.14, 0).
#ifndef IMSMC_TESTS_ORACLE_DISCRETE_LAW_TRACE_HPP
#define IMSMC_TESTS_ORACLE_DISCRETE_LAW_TRACE_HPP

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::test {

/// x+ = Phi x + Gamma u of the design model (6) sampled with ZOH, Phi and Gamma in closed form.
struct Paper1DiscretePlant {
  double a = 0.1, b = 182.655, T = 0.01, e = std::exp(-a * T);
  double phi01 = (1 - e) / a, phi11 = e, g0 = b * (T - (1 - e) / a) / a, g1 = b * (1 - e) / a;
  std::array<double, 2> next(double x1, double x2, double u) const {
    return {x1 + phi01 * x2 + g0 * u, phi11 * x2 + g1 * u};
  }
};

/// The cells after k of each row ("," x1 "," x2 "," u, hex floats), one entry per sample.
inline std::vector<std::string> discrete_law_cycle() {
  reference::ScopedDigits digits(50);
  const auto records = oracle::deploy(oracle::parse_json_exact(oracle::kPaper1DiscreteSpec), "").records;
  production::PrSectorDiscrete<double, 2> law(oracle::discrete_sector_gains<double, 2>(records[0]));
  const Paper1DiscretePlant plant;
  std::vector<std::string> cycle;
  double x1 = -3.14, x2 = 0;
  for (int k = 0; k < 300; ++k) {
    const double u = law.step({x1, x2}).u;
    cycle.push_back("," + reference::to_hex(x1) + "," + reference::to_hex(x2) + "," + reference::to_hex(u));
    const auto next = plant.next(x1, x2, u);
    x1 = next[0], x2 = next[1];
  }
  return cycle;
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_ORACLE_DISCRETE_LAW_TRACE_HPP
