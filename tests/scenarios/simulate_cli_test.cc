// `imsmc simulate` CLI contract (docs/scenarios.md): exit codes, outputs, atomic output directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

namespace fs = std::filesystem;

std::size_t line_count(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(SimulateCli, UnknownScenarioIsInvalidInputNamingTheField) {
  const std::string dir = make_temp_dir("sim-unknown");
  const auto r = run_imsmc({"simulate", "paper3-nonsense", "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("error").at("code"), "unknown_scenario");
  EXPECT_EQ(j.at("error").at("field"), "scenario");
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

// The high-precision reference controllers are reachable from the command line, and a
// float128 run agrees with the double reference run to within the double's rounding carried
// by the loop (the trajectories are the same sampled law; 1e-9 rad is ~1e6 ulps of 3.14 rad:
// generous against rounding, tiny against any logic difference such as a missed switch,
// which moves x1 by ~1e-2 rad).
TEST(SimulateCli, ReferenceFloat128ImplIsSelectable) {
  const std::string dir = make_temp_dir("sim-f128");
  for (const char* impl : {"reference_float128", "reference"}) {
    const auto r = run_imsmc({"simulate", "paper1-discrete", "--out", dir + "/" + impl, "--impl", impl});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_EQ(nlohmann::json::parse(read_text(dir + "/" + impl + "/summary.json")).at("impl"), impl);
  }
  const auto a = nlohmann::json::parse(read_text(dir + "/reference_float128/summary.json")).at("metrics");
  const auto b = nlohmann::json::parse(read_text(dir + "/reference/summary.json")).at("metrics");
  EXPECT_EQ(a.at("active_samples"), b.at("active_samples"));
  EXPECT_NEAR(a.at("final_abs_x1_rad").get<double>(), b.at("final_abs_x1_rad").get<double>(), 1e-9);
  fs::remove_all(dir);
}

TEST(SimulateCli, DiscreteScenarioWritesTraceSummaryAndPlots) {
  const std::string dir = make_temp_dir("sim-discrete");
  const std::string out = dir + "/out";
  const auto r = run_imsmc({"simulate", "paper1-discrete", "--out", out, "--impl", "double"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string trace = read_text(out + "/trace.csv");
  EXPECT_EQ(line_count(trace), 301u);  // header + 300 samples (3 s at 0.01 s)
  EXPECT_EQ(trace.rfind("t [s],", 0), 0u) << "header row with units";
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary.at("scenario"), "paper1-discrete");
  EXPECT_EQ(summary.at("impl"), "double");
  EXPECT_TRUE(summary.at("metrics").contains("settling_time_2pct_s"));
  const auto& plots = summary.at("plots");
  if (plots.at("written").get<bool>()) {
    for (const auto& f : plots.at("files")) EXPECT_TRUE(fs::exists(out + "/" + f.get<std::string>())) << f;
    EXPECT_TRUE(fs::exists(out + "/fig3d_phase_plane.png"));
  } else {
    EXPECT_TRUE(plots.contains("skipped"));
  }
  EXPECT_TRUE(fs::exists(out + "/plots.gp"));
  // No staging directory is left next to the output.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
}

TEST(SimulateCli, WithoutGnuplotTheRunSucceedsAndSaysPlotsWereSkipped) {
  // run_imsmc inherits the environment; an empty IMSMC_GNUPLOT disables plotting.
  const NoFigures no_figures;
  const std::string dir = make_temp_dir("sim-noplot");
  const auto r = run_imsmc({"simulate", "paper1-continuous", "--out", dir + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_text(dir + "/out/summary.json"));
  EXPECT_FALSE(summary.at("plots").at("written").get<bool>());
  EXPECT_TRUE(summary.at("plots").contains("skipped"));
  EXPECT_FALSE(summary.at("K_ok").get<bool>());  // Q = 100 I, K = 45: flagged
}

TEST(SimulateCli, ScenarioFileWithBadFieldFailsWithExit2AndLeavesNoDirectory) {
  const std::string dir = make_temp_dir("sim-badfile");
  write_text(dir + "/bad.json", R"({"base": "paper1-discrete", "duration": "-1"})");
  const auto r = run_imsmc({"simulate", dir + "/bad.json", "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("error").at("field"), "scenario.duration");
  EXPECT_FALSE(fs::exists(dir + "/out"));

  write_text(dir + "/bad2.json", R"({"kind": "paper1-discrete", "spec": {"law": "block_control"}})");
  const auto r2 = run_imsmc({"simulate", dir + "/bad2.json", "--out", dir + "/out"});
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
  EXPECT_EQ(nlohmann::json::parse(r2.out).at("error").at("field"), "scenario.spec.law");

  write_text(dir + "/bad3.json", R"({"base": "paper1-discrete", "durration": 1})");
  const auto r3 = run_imsmc({"simulate", dir + "/bad3.json", "--out", dir + "/out"});
  EXPECT_EQ(r3.exit_code, 2) << r3.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(SimulateCli, ScenarioFileOverridesTheBuiltInFields) {
  const std::string dir = make_temp_dir("sim-file");
  write_text(dir + "/short.json",
             R"({"scenario": "short-observer", "base": "paper2-observer", "duration": "0.05"})");
  const auto r = run_imsmc({"simulate", dir + "/short.json", "--out", dir + "/out", "--impl", "float"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_count(read_text(dir + "/out/trace.csv")), 51u);  // header + 50 samples of 1 ms
  const auto summary = nlohmann::json::parse(read_text(dir + "/out/summary.json"));
  EXPECT_EQ(summary.at("scenario"), "short-observer");
  EXPECT_EQ(summary.at("mode"), "observer");
  EXPECT_EQ(summary.at("impl"), "float");
}

TEST(SimulateCli, DqScenarioWritesTheDqColumnsAndTheFluxFigures) {
  const std::string dir = make_temp_dir("sim-dq");
  const std::string out = dir + "/out";
  const auto r = run_imsmc({"simulate", "paper1-continuous-dq", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string trace = read_text(out + "/trace.csv");
  EXPECT_EQ(line_count(trace), 301u);
  const std::string header = trace.substr(0, trace.find('\n'));
  for (const char* col : {"psi_dr [Wb]", "psi_qr [Wb]", "i_ds [A]", "i_qs [A]", "T_e [N m]", "omega_m [rad/s]"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col;
  }
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary.at("plant_model"), "dq_pi");
  EXPECT_EQ(summary.at("plant_details").at("scalar"), "double");
  EXPECT_EQ(summary.at("plant_details").at("substeps_per_sample"), 1000);  // Ts / dt = 0.01 / 1e-5
  const auto& plots = summary.at("plots");
  if (plots.at("written").get<bool>()) {
    EXPECT_TRUE(fs::exists(out + "/fig2g_psi_dr.png"));
    EXPECT_TRUE(fs::exists(out + "/fig2h_psi_qr.png"));
  }
}

TEST(SimulateCli, NoisyLoadIsReproducibleFromTheSeedInTheScenarioFile) {
  const std::string dir = make_temp_dir("sim-noise");
  write_text(dir + "/a.json", R"({"base": "paper2-full-state", "duration": "0.1", "load_noise_std": "0.05", "seed": 99})");
  const NoFigures no_figures;
  const auto r1 = run_imsmc({"simulate", dir + "/a.json", "--out", dir + "/out1"});
  const auto r2 = run_imsmc({"simulate", dir + "/a.json", "--out", dir + "/out2"});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(read_text(dir + "/out1/trace.csv"), read_text(dir + "/out2/trace.csv"));
  const auto summary = nlohmann::json::parse(read_text(dir + "/out1/summary.json"));
  EXPECT_EQ(summary.at("load").at("seed"), 99);
  EXPECT_EQ(summary.at("load").at("noise_std_Nm"), 0.05);
}

TEST(SimulateCli, AFailedRunKeepsAnExistingOutputDirectoryUntouched) {
  const std::string dir = make_temp_dir("sim-keep");
  fs::create_directories(dir + "/out");
  write_text(dir + "/out/marker", "x");
  const auto r = run_imsmc({"simulate", "nope", "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(dir + "/out/marker"), "x");
}

}  // namespace
}  // namespace imsmc::test
