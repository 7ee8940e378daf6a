// The simulate -> check round trip through the real binary, shared by the shortened runs
// (simulate_check_roundtrip_test.cc) and the full-length ones (label slow,
// simulate_check_roundtrip_slow_test.cc).
#ifndef IMSMC_TESTS_SCENARIOS_ROUNDTRIP_HPP
#define IMSMC_TESTS_SCENARIOS_ROUNDTRIP_HPP

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace imsmc::test {

/// The core a scenario's trace records, as `check` names it.
inline std::string expected_core(const std::string& scenario) {
  if (scenario.find("paper1-discrete") == 0) return "pr_sector_discrete";
  if (scenario.find("paper1-") == 0) return "pr_sector_continuous";
  if (scenario == "paper2-observer") return "block_control+flux_load_observer";
  return "block_control";
}

/// Simulates `scenario` (a name or file) with `impl` and checks the trace at the same scalar.
inline void round_trip(const std::string& dir, const std::string& label, const std::string& scenario,
                       const std::string& impl, std::size_t expected_rows) {
  SCOPED_TRACE(label + " --impl " + impl);
  const std::string out = dir + "/" + label + "-" + impl;
  const auto sim = [&] {
    const NoFigures no_figures;
    return run_imsmc({"simulate", scenario, "--out", out, "--impl", impl});
  }();
  ASSERT_EQ(sim.exit_code, 0) << sim.out << sim.err;
  ASSERT_TRUE(std::filesystem::exists(out + "/spec.json"));
  const auto r = run_imsmc({"check", "--spec", out + "/spec.json", "--trace", out + "/trace.csv", "--scalar", impl,
                            "--threads", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.out.substr(0, 4000) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report.at("rows"), expected_rows);
  EXPECT_EQ(report.at("mismatch"), 0);
  EXPECT_EQ(report.at("core"), expected_core(label));
  // The plotted columns (with units) are not read, and the report says so.
  const auto& ignored = report.at("ignored_columns");
  EXPECT_NE(std::find(ignored.begin(), ignored.end(), "t [s]"), ignored.end()) << ignored.dump();
  EXPECT_EQ(std::find(ignored.begin(), ignored.end(), "k"), ignored.end()) << ignored.dump();
  std::filesystem::remove_all(out);
}

inline bool has_controller(const std::string& name) { return name != "paper2-open-loop"; }

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SCENARIOS_ROUNDTRIP_HPP
