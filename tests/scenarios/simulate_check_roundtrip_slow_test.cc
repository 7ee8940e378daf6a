// The simulate -> check round trip of roundtrip.hpp at the built-in scenarios' full length
// (label slow; the default run replays them shortened, simulate_check_roundtrip_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "roundtrip.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double scenario_number(const json& j) { return j.is_string() ? std::stod(j.get<std::string>()) : j.get<double>(); }

// The built-in scenarios at their full length (label slow).
TEST(SimulateCheckRoundTripSlow, FullLengthScenariosReplayUnderCheck) {
  const std::string dir = make_temp_dir("sim-check-full");
  for (const std::string& name : oracle::builtin_scenario_names()) {
    if (!has_controller(name)) continue;
    const oracle::ScenarioConfig c = oracle::builtin_scenario(name);
    const double period = name.find("paper1-discrete") == 0 ? scenario_number(c.spec.at("Ts"))
                          : name.find("paper1-") == 0      ? c.Ts
                                                           : scenario_number(c.spec.at("T"));
    const auto rows = static_cast<std::size_t>(std::llround(c.duration / period));
    for (const char* impl : {"float", "double"}) round_trip(dir, name, name, impl, rows);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::test
