// The constants the scenario tests derive their bounds from, written out once as the independent
// source (not read from the scenarios under test): paper 1's position step and controller period
// ([P1 defaults]) and the machine of paper 2's Table 1 (also paper 1's defaults).
#ifndef IMSMC_TESTS_SCENARIOS_SCENARIO_CONSTANTS_HPP
#define IMSMC_TESTS_SCENARIOS_SCENARIO_CONSTANTS_HPP

#include <numbers>

namespace imsmc::test::scenario_constants {

inline constexpr double kStep = 3.14;  ///< paper 1's position step [rad]
inline constexpr double kTs = 0.01;    ///< paper 1's controller period [s]
inline constexpr double kLm = 0.377, kLr = 0.4128, kRr = 10.1;  ///< [H], [H], [Ohm]
inline constexpr double kTr = kLr / kRr;                         ///< rotor time constant [s]
inline constexpr double kOmegaC = 2.0 * std::numbers::pi * 500.0;  ///< PI bandwidth [rad/s] ([P1 defaults])

}  // namespace imsmc::test::scenario_constants

#endif  // IMSMC_TESTS_SCENARIOS_SCENARIO_CONSTANTS_HPP
