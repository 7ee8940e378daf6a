// `imsmc simulate` -> `imsmc check` round trip through the real binary: the trace and spec.json
// a scenario writes replay, sample by sample, against the reference for every built-in scenario
// with a controller and both production scalars (the cores the scenario ran are the external
// controller; a failing row would be a wrongly recorded column or a production fault).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "imsmc/oracle/scenarios/scenarios.hpp"
#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The core a scenario's trace records, as `check` names it.
std::string expected_core(const std::string& scenario) {
  if (scenario.find("paper1-discrete") == 0) return "pr_sector_discrete";
  if (scenario.find("paper1-") == 0) return "pr_sector_continuous";
  if (scenario == "paper2-observer") return "block_control+flux_load_observer";
  return "block_control";
}

/// Simulates `scenario` (a name or file) with `impl` and checks the trace at the same scalar.
void round_trip(const std::string& dir, const std::string& label, const std::string& scenario,
                const std::string& impl, std::size_t expected_rows) {
  SCOPED_TRACE(label + " --impl " + impl);
  const std::string out = dir + "/" + label + "-" + impl;
  ::setenv("IMSMC_GNUPLOT", "", 1);  // no figures needed
  const auto sim = run_imsmc({"simulate", scenario, "--out", out, "--impl", impl});
  ::unsetenv("IMSMC_GNUPLOT");
  ASSERT_EQ(sim.exit_code, 0) << sim.out << sim.err;
  ASSERT_TRUE(fs::exists(out + "/spec.json"));
  const auto r = run_imsmc({"check", "--spec", out + "/spec.json", "--trace", out + "/trace.csv", "--scalar", impl,
                            "--threads", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.out.substr(0, 4000) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report.at("rows"), expected_rows);
  EXPECT_EQ(report.at("mismatch"), 0);
  EXPECT_EQ(report.at("core"), expected_core(label));
  // The plotted columns (with units) are not read, and the report says so.
  const auto& ignored = report.at("ignored_columns");
  EXPECT_NE(std::find(ignored.begin(), ignored.end(), "t [s]"), ignored.end()) << ignored.dump();
  EXPECT_EQ(std::find(ignored.begin(), ignored.end(), "k"), ignored.end()) << ignored.dump();
  fs::remove_all(out);
}

bool has_controller(const std::string& name) { return name != "paper2-open-loop"; }

#ifndef IMSMC_ROUNDTRIP_FULL_LENGTH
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
#else
double number(const json& j) { return j.is_string() ? std::stod(j.get<std::string>()) : j.get<double>(); }

// The built-in scenarios at their full length (label slow).
TEST(SimulateCheckRoundTripSlow, FullLengthScenariosReplayUnderCheck) {
  const std::string dir = make_temp_dir("sim-check-full");
  for (const std::string& name : oracle::builtin_scenario_names()) {
    if (!has_controller(name)) continue;
    const oracle::ScenarioConfig c = oracle::builtin_scenario(name);
    const double period = name.find("paper1-discrete") == 0 ? number(c.spec.at("Ts"))
                          : name.find("paper1-") == 0      ? c.Ts
                                                           : number(c.spec.at("T"));
    const auto rows = static_cast<std::size_t>(std::llround(c.duration / period));
    for (const char* impl : {"float", "double"}) round_trip(dir, name, name, impl, rows);
  }
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace imsmc::test
