// The evidence bundle's production-against-reference overlays (docs/scenarios.md, "Production
// against the reference"), through the real `imsmc evidence`: every controller scenario has its
// overlay figures, and its deviation table agrees with a recomputation from overlay.csv and lies
// within the bound derived from the scalar's unit roundoff.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/scenarios/overlay.hpp"
#include "support/run_command.hpp"
#include "support/shared_evidence_bundle.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> head;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < head.size(); ++i) {
      if (head[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line, cell;
  std::getline(in, line);
  for (std::istringstream h(line); std::getline(h, cell, ',');) csv.head.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::istringstream r(line); std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

double unit_roundoff(const std::string& impl) {
  return impl == "float" ? std::ldexp(1.0, -std::numeric_limits<float>::digits)
                         : std::ldexp(1.0, -std::numeric_limits<double>::digits);
}

// The deviation table of one scenario: each entry recomputed from overlay.csv (max |production -
// reference| over the samples, the scale max |reference|, the bound N * 32 * u_F * S), finite,
// and within the bound up to the first decision difference.
void check_table(const std::string& dir, const std::string& name, const Json& table) {
  const Csv csv = read_csv(test::read_text(dir + "/overlay.csv"));
  ASSERT_EQ(table["samples"].get<std::size_t>(), csv.rows.size()) << name;
  ASSERT_GT(csv.rows.size(), 100u) << name;
  const double n = static_cast<double>(csv.rows.size());
  for (const Json& d : table["deviations"]) {
    const std::string signal = d["signal"], impl = d["impl"];
    const std::size_t r = csv.column(signal + " reference"), p = csv.column(signal + " " + impl);
    double max_abs = 0, scale = 0;
    for (const auto& row : csv.rows) {
      max_abs = std::max(max_abs, std::abs(row[p] - row[r]));
      scale = std::max(scale, std::abs(row[r]));
    }
    SCOPED_TRACE(name + " " + signal + " " + impl);
    ASSERT_TRUE(std::isfinite(d["max_abs"].get<double>()));
    EXPECT_EQ(d["max_abs"].get<double>(), max_abs) << "the table's maximum is the one in overlay.csv";
    EXPECT_EQ(d["scale"].get<double>(), scale);
    // Metric: absolute deviation in the signal's unit. Bound: N samples, each adding at most the
    // per-sample budget 32 u_F S (docs/scenarios.md); computed here independently.
    const double bound = n * 32.0 * unit_roundoff(impl) * scale;
    EXPECT_DOUBLE_EQ(d["bound"].get<double>(), bound);
    EXPECT_LE(d["max_abs_before_divergence"].get<double>(), bound);
    EXPECT_LE(d["max_abs_before_divergence"].get<double>(), d["max_abs"].get<double>());
  }
}

TEST(OverlayEvidence, EveryControllerScenarioHasOverlaysWithinTheDerivedBounds) {
  const std::string& out = test::shared_evidence_bundle();  // read only
  const Json manifest = read_json_file(out + "/manifest.json");
  auto listed = [&](const std::string& rel) {
    for (const Json& f : manifest["files"]) {
      if (f["path"] == rel) return true;
    }
    return false;
  };
  const std::string report = test::read_text(out + "/report.md");
  std::size_t controller_scenarios = 0;
  for (const std::string& name : builtin_scenario_names()) {
    const ScenarioConfig config = builtin_scenario(name);
    const std::string rel = "scenarios/" + name + "/overlay/";
    if (!scenario_has_controller(config)) {
      EXPECT_FALSE(fs::exists(out + "/" + rel)) << name << " has no controller to compare";
      continue;
    }
    ++controller_scenarios;
    const Json table = Json::parse(test::read_text(out + "/" + rel + "deviation.json"));  // numbers as doubles
    EXPECT_EQ(table["reference"], "reference_mpdyn");
    ASSERT_TRUE(table["plots"]["written"].get<bool>()) << name << ": " << table["plots"].dump();
    const bool paper1 = name.rfind("paper1-", 0) == 0;
    const std::vector<std::string> signals =
        paper1 ? std::vector<std::string>{"x1", "x2", "u"} : std::vector<std::string>{"omega", "psi2", "u_alpha", "u_beta"};
    for (const std::string& s : signals) {
      const std::string png = rel + "overlay_" + s + ".png";
      EXPECT_TRUE(listed(png) && fs::file_size(out + "/" + png) > 1000) << png;
      EXPECT_NE(report.find("](" + png + ")"), std::string::npos) << png << " not in the report";
    }
    EXPECT_TRUE(listed(rel + "overlay_deviation.png")) << name;
    EXPECT_TRUE(listed(rel + "overlay.csv") && listed(rel + "deviation.json")) << name;
    ASSERT_EQ(table["deviations"].size(), 2 * signals.size()) << name;
    check_table(out + "/" + rel, name, table);
    // The double cores round 2^29 times finer than the float cores: on every signal where the
    // float run deviates, the double run's deviation (before any decision difference) is at
    // least 2^16 times smaller (2^13 of margin for the loop's different error constants).
    for (std::size_t i = 0; i < signals.size(); ++i) {
      const Json& dbl = table["deviations"][i];
      const Json& flt = table["deviations"][i + signals.size()];
      ASSERT_EQ(dbl["signal"], flt["signal"]);
      EXPECT_LE(dbl["max_abs_before_divergence"].get<double>(),
                std::ldexp(flt["max_abs_before_divergence"].get<double>(), -16))
          << name << " " << dbl["signal"];
    }
    for (const char* impl : {"double", "float"}) {
      const std::size_t at = report.find("| " + name + " | " + impl + " vs reference_mpdyn |");
      ASSERT_NE(at, std::string::npos) << name << " " << impl;
      const std::string row = report.substr(at, report.find('\n', at) - at);
      EXPECT_EQ(std::count(row.begin(), row.end(), '|'), 4) << "a row of three cells: " << row;
    }
  }
  EXPECT_GE(controller_scenarios, 8u);
}

}  // namespace
}  // namespace imsmc::oracle
