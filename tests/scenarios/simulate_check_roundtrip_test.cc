// `imsmc simulate` -> `imsmc check` round trip through the real binary: the trace and spec.json
// a scenario writes replay, sample by sample, against the reference for every built-in scenario
// with a controller and both production scalars (the cores the scenario ran are the external
// controller; a failing row would be a wrongly recorded column or a production fault).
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

// Every built-in scenario with a controller, shortened by a scenario file (paper 1: 0.5 s =
// 50 samples of 10 ms; paper 2: 0.5 s = 500 samples of 1 ms) so that the default run stays fast.
TEST(SimulateCheckRoundTrip, EveryScenarioWithAControllerReplaysUnderCheck) {
  const std::string dir = make_temp_dir("sim-check");
  for (const std::string& name : oracle::builtin_scenario_names()) {
    if (!has_controller(name)) continue;
    const bool paper1 = name.find("paper1-") == 0;
    const std::string file = dir + "/" + name + ".json";
    write_text(file, json{{"scenario", name}, {"base", name}, {"duration", "0.5"}}.dump());
    for (const char* impl : {"float", "double"}) round_trip(dir, name, file, impl, paper1 ? 50 : 500);
  }
  fs::remove_all(dir);
}

// The field-weakening scenario at its full length: the shortened run above ends at 100 rad/s,
// below rated speed, so only the full 3 s (300 samples) replays the law while the flux is
// weakened (the law's input is the tracking error, its u excludes the feed-forward).
TEST(SimulateCheckRoundTrip, FieldWeakeningScenarioReplaysAboveRatedSpeed) {
  const std::string dir = make_temp_dir("sim-check-fw");
  for (const char* impl : {"float", "double"}) {
    round_trip(dir, "paper1-field-weakening-dq", "paper1-field-weakening-dq", impl, 300);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::test
