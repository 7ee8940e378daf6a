// `imsmc check --rigorous` through the real binary, on traces `imsmc simulate` records from the
// production cores in closed loop (the external controller) for every core `check` supports and
// both scalars: a clean trace is all proved_match (the runs stay off the switching boundaries,
// as the plain check's zero `boundary` count confirms, so no row can be undecided) apart from an
// exact tie added on purpose; one output cell multiplied by (1 + 2^-20) (float: 1 + 2^-12, see
// change()) is exactly one proved_mismatch naming its row and field; hostile inputs exit 2 naming the field; without the
// flag the report is the plain one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace imsmc::test {
namespace {

using nlohmann::json;

/// A trace as lines; the header is the first line that is neither blank nor a comment.
struct Trace {
  std::vector<std::string> lines;
  std::size_t header = 0;

  explicit Trace(const std::string& text) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    while (header < lines.size() && (lines[header].empty() || lines[header][0] == '#')) ++header;
  }
  static std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> c;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) c.push_back(cell);
    return c;
  }
  static std::string join(const std::vector<std::string>& c) {
    std::string s;
    for (std::size_t i = 0; i < c.size(); ++i) s += (i ? "," : "") + c[i];
    return s;
  }
  std::size_t column(const std::string& name) const {
    const auto h = cells(lines[header]);
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (h[i].find_first_not_of(' ') != std::string::npos && h[i].substr(h[i].find_first_not_of(' ')) == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  bool data(std::size_t i) const { return i > header && !lines[i].empty() && lines[i][0] != '#'; }
  std::string text() const {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
  }
};

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

/// The relative change of a corrupted cell: 2^-20 in double. In float it must exceed the
/// tolerance judged (the plain check's): gamma_8 of the term sizes is just above 2^-20 |u| at the
/// sector traces' active rows (2^-19.99 measured), and the block control's 4 x running-error
/// budget is above 2^-15.6 |u|, so a float cell is changed by 2^-12 (2^11 float ulps).
double change(bool is_float) { return is_float ? 0x1p-12 : 0x1p-20; }

/// `v` times (1 + change), rounded once to the scalar (IEEE multiplication).
double corrupt(double v, bool is_float) {
  return is_float ? static_cast<double>(static_cast<float>(v) * (1.0f + static_cast<float>(change(true))))
                  : v * (1.0 + change(false));
}

struct Corrupted {
  std::string text;
  long k = -1;
  double value = 0;
};

/// Multiplies the cell of `field` by (1 + change) in the row where |cell| is largest: there the
/// tolerance, a bound on rounding errors of the output's terms, is smallest relative to |y|.
Corrupted corrupted(const std::string& text, const std::string& field, bool is_float) {
  Trace t(text);
  const std::size_t col = t.column(field), kcol = t.column("k");
  std::size_t best = 0;
  double best_abs = -1;
  for (std::size_t i = 0; i < t.lines.size(); ++i) {
    if (!t.data(i)) continue;
    const double v = std::fabs(std::strtod(Trace::cells(t.lines[i])[col].c_str(), nullptr));
    if (v > best_abs) best_abs = v, best = i;
  }
  auto c = Trace::cells(t.lines[best]);
  Corrupted out;
  out.value = corrupt(std::strtod(c[col].c_str(), nullptr), is_float);
  out.k = std::strtol(c[kcol].c_str(), nullptr, 10);
  c[col] = hex(out.value);
  t.lines[best] = Trace::join(c);
  out.text = t.text();
  return out;
}

struct Simulated {
  std::string spec, trace;  // paths
};

/// `imsmc simulate` of a built-in scenario shortened to 0.5 s (paper 1: 50 samples, paper 2: 500).
Simulated simulate(const TempDir& dir, const std::string& scenario, const std::string& impl) {
  const std::string file = dir.put(scenario + ".json", json{{"scenario", scenario}, {"base", scenario}, {"duration", "0.5"}}.dump());
  const std::string out = dir.dir + "/" + scenario + "-" + impl;
  const auto sim = [&] {
    const NoFigures no_figures;
    return run_imsmc({"simulate", file, "--out", out, "--impl", impl});
  }();
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  return {out + "/spec.json", out + "/trace.csv"};
}

json check(const std::string& spec, const std::string& trace, const std::string& scalar, int expected_exit,
           std::vector<std::string> extra = {"--rigorous"}) {
  std::vector<std::string> args{"check", "--spec", spec, "--trace", trace, "--scalar", scalar, "--threads", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_imsmc(args);
  EXPECT_EQ(r.exit_code, expected_exit) << r.out.substr(0, 3000) << r.err;
  if (r.exit_code == 2) return json();
  json report = json::parse(r.out);
  // A proved mismatch is announced as the proof it is, and only then.
  const bool proved = report.contains("rigorous") && report["rigorous"]["proved_mismatch"].get<long>() > 0;
  EXPECT_EQ(r.err.find("a proof of a defect") != std::string::npos, proved) << r.err;
  return report;
}

/// The observer-only form of an observer-mode loop's trace: without an omega_r0 column the
/// header says flux_load_observer (the block-control columns are then not read).
std::string observer_only(const std::string& text) {
  Trace t(text);
  auto h = Trace::cells(t.lines[t.header]);
  h[t.column("omega_r0")] = "omega_r0 (not read)";
  t.lines[t.header] = Trace::join(h);
  return t.text();
}

/// The continuous trace with one more row at x = 0 reporting sigma = 1: there s = delta = 0, the
/// law's sigma is 0 (the inner region, ties inside) and the margin's sensitivity is 0, so the row
/// is on the boundary (plain `boundary`) and, its sides differing, `undecided`.
std::string with_exact_tie(const std::string& text) {
  Trace t(text);
  std::size_t last = t.lines.size() - 1;
  while (!t.data(last)) --last;
  auto c = Trace::cells(t.lines[last]);
  c[t.column("k")] = std::to_string(std::strtol(c[t.column("k")].c_str(), nullptr, 10) + 1);
  for (const char* x : {"x1", "x2", "u"}) c[t.column(x)] = "0x0p+0";
  c[t.column("sigma_prev")] = c[t.column("sigma")] = "1";
  t.lines.insert(t.lines.begin() + static_cast<long>(last) + 1, Trace::join(c));
  return t.text();
}

struct Case {
  const char* scenario;
  const char* core;
  std::vector<const char*> fields;  // the output cells corrupted, one at a time
  bool observer_only = false;
};

const std::vector<Case> kCases = {
    {"paper1-discrete", "pr_sector_discrete", {"u"}},
    {"paper1-continuous", "pr_sector_continuous", {"u"}},
    {"paper2-full-state", "block_control", {"u_alpha", "u_beta"}},
    {"paper2-observer", "block_control+flux_load_observer", {"u_alpha", "omega_hat_next", "TL_hat_next"}},
    {"paper2-observer", "flux_load_observer", {"psi_hat_alpha_next", "psi_hat_beta_next"}, true},
};

TEST(CheckRigorous, CleanTracesOfEveryCoreAreProvedMatchesApartFromAnExactTie) {
  TempDir dir("check-rigorous-clean");
  for (const Case& c : kCases) {
    for (const std::string scalar : {"float", "double"}) {
      SCOPED_TRACE(std::string(c.core) + " " + scalar);
      const Simulated run = simulate(dir, c.scenario, scalar);
      std::string text = read_text(run.trace);
      if (c.observer_only) text = observer_only(text);
      const bool tie = std::string(c.core) == "pr_sector_continuous";
      if (tie) text = with_exact_tie(text);
      const json r = check(run.spec, dir.put("t.csv", text), scalar, 0);
      const int rows = std::string(c.scenario).find("paper1") == 0 ? 50 : 500;
      EXPECT_EQ(r.at("core"), c.core);
      EXPECT_EQ(r.at("rows"), rows + (tie ? 1 : 0));
      EXPECT_EQ(r.at("mismatch"), 0);
      EXPECT_EQ(r.at("boundary"), tie ? 1 : 0) << "the construction: off the boundary but for the tie";
      const json& g = r.at("rigorous");
      EXPECT_EQ(g.at("gains"), scalar);
      EXPECT_EQ(g.at("undecided"), tie ? 1 : 0);
      EXPECT_EQ(g.at("proved_match"), rows);
      EXPECT_EQ(g.at("proved_mismatch"), 0);
      EXPECT_TRUE(g.at("proved_mismatches").empty());
      EXPECT_NE(g.at("what_is_proved").get<std::string>().find("deployed coefficients"), std::string::npos);
    }
  }
}

TEST(CheckRigorous, OneCorruptedOutputIsExactlyOneProvedMismatch) {
  TempDir dir("check-rigorous-corrupt");
  for (const Case& c : kCases) {
    for (const std::string scalar : {"float", "double"}) {
      const Simulated run = simulate(dir, c.scenario, scalar);
      std::string text = read_text(run.trace);
      if (c.observer_only) text = observer_only(text);
      for (const char* field : c.fields) {
        SCOPED_TRACE(std::string(c.core) + " " + scalar + " " + field);
        const Corrupted bad = corrupted(text, field, scalar == "float");
        SCOPED_TRACE("corrupted k = " + std::to_string(bad.k) + ", " + hex(bad.value));
        const std::string junit = dir.dir + "/junit.xml";
        const json r = check(run.spec, dir.put("bad.csv", bad.text), scalar, 1, {"--rigorous", "--junit", junit});
        const json& g = r.at("rigorous");
        EXPECT_EQ(g.at("proved_mismatch"), 1);
        EXPECT_EQ(g.at("undecided"), 0);
        EXPECT_EQ(g.at("proved_match"), r.at("rows").get<int>() - 1);
        ASSERT_EQ(g.at("proved_mismatches").size(), 1u);
        const json& m = g.at("proved_mismatches")[0];
        EXPECT_EQ(m.at("k"), bad.k);
        EXPECT_EQ(m.at("field"), field);
        EXPECT_EQ(m.at("kind"), "output");
        EXPECT_EQ(std::strtod(m.at("external").get<std::string>().c_str(), nullptr), bad.value);
        EXPECT_TRUE(m.at("enclosure").contains("lo") && m.at("enclosure").contains("hi")) << m.dump();
        EXPECT_TRUE(m.contains("tolerance") && m.contains("line")) << m.dump();
        const std::string x = read_text(junit);
        EXPECT_NE(x.find("name=\"rigorous summary\">\n      <failure message=\"1 of"), std::string::npos) << x;
      }
    }
  }
}

/// The trace with the first row's branch switched off: sigma (when recorded) and u set to 0.
std::string switched_off_first_row(const std::string& text, bool has_sigma) {
  Trace t(text);
  std::size_t first = t.header + 1;
  while (!t.data(first)) ++first;
  auto c = Trace::cells(t.lines[first]);
  c[t.column("u")] = "0x0p+0";
  if (has_sigma) c[t.column("sigma")] = "0";
  t.lines[first] = Trace::join(c);
  return t.text();
}

// The first sample of both paper-1 runs is far outside the sector (x0 = (-3.14, 0): |s| - delta
// is of the order of |s| = 31), where the law is active: a row that reports the branch off is a
// decision proved wrong, its margin far beyond the rounding sensitivity.
TEST(CheckRigorous, ABranchTakenAgainstTheLawFarFromTheBoundaryIsAProvedMismatch) {
  TempDir dir("check-rigorous-branch");
  for (const bool continuous : {false, true}) {
    SCOPED_TRACE(continuous ? "continuous" : "discrete");
    const Simulated run = simulate(dir, continuous ? "paper1-continuous" : "paper1-discrete", "double");
    const std::string text = switched_off_first_row(read_text(run.trace), continuous);
    const json r = check(run.spec, dir.put("off.csv", text), "double", 1);
    const json& g = r.at("rigorous");
    EXPECT_EQ(g.at("proved_mismatch"), 1);
    ASSERT_EQ(g.at("proved_mismatches").size(), 1u);
    const json& m = g.at("proved_mismatches")[0];
    EXPECT_EQ(m.at("k"), 0);
    EXPECT_EQ(m.at("kind"), "decision");
    EXPECT_EQ(m.at("field"), continuous ? "sigma" : "u");
    EXPECT_EQ(m.at("law_decision"), true);
    EXPECT_EQ(m.at("external_decision"), false);
    EXPECT_TRUE(m.at("enclosure").contains("s") && m.at("enclosure").contains("delta")) << m.dump();
    EXPECT_EQ(r.at("mismatch"), 1) << "the plain check sees the wrong branch too";
  }
}

TEST(CheckRigorous, HostileInputsExit2NamingTheField) {
  TempDir dir("check-rigorous-hostile");
  // A spec whose gains the trace's scalar cannot hold: K = 1e43 makes the deployed G overflow
  // float; the plain check (at Float128) runs, the enclosure cannot be formed.
  const Simulated cont = simulate(dir, "paper1-continuous", "float");
  json spec = json::parse(read_text(cont.spec));
  spec["K"] = "1e43";
  const std::string big = dir.put("big_k.json", spec.dump());
  const std::string report = dir.dir + "/report.json";
  auto r = run_imsmc({"check", "--spec", big, "--trace", cont.trace, "--scalar", "float", "--rigorous", "--report", report});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("\"field\":\"G\""), std::string::npos) << r.out;
  EXPECT_FALSE(std::ifstream(report).good()) << "nothing half-written";
  EXPECT_NE(run_imsmc({"check", "--spec", big, "--trace", cont.trace, "--scalar", "float"}).exit_code, 2);
  // The hysteresis law (alpha) needs the trace's sigma_prev, which the printed law's trace lacks.
  const Simulated disc = simulate(dir, "paper1-discrete", "double");
  json alpha = json::parse(read_text(disc.spec));
  alpha["alpha"] = "0.28";
  const std::string with_alpha = dir.put("alpha.json", alpha.dump());
  r = run_imsmc({"check", "--spec", with_alpha, "--trace", disc.trace, "--rigorous"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("\"code\":\"missing_column\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sigma_prev"), std::string::npos) << r.out;
  // A scalar that has no deployed gains.
  r = run_imsmc({"check", "--spec", disc.spec, "--trace", disc.trace, "--scalar", "half", "--rigorous"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("--scalar"), std::string::npos) << r.out;
}

TEST(CheckRigorous, WithoutTheFlagTheReportIsThePlainOne) {
  TempDir dir("check-plain");
  const Simulated run = simulate(dir, "paper2-full-state", "float");
  const Corrupted bad = corrupted(read_text(run.trace), "u_alpha", true);
  const std::string trace = dir.put("bad.csv", bad.text);
  const std::string junit_plain = dir.dir + "/plain.xml", junit_rig = dir.dir + "/rig.xml";
  const auto plain = run_imsmc({"check", "--spec", run.spec, "--trace", trace, "--scalar", "float", "--junit", junit_plain});
  const auto rig = run_imsmc(
      {"check", "--spec", run.spec, "--trace", trace, "--scalar", "float", "--junit", junit_rig, "--rigorous"});
  EXPECT_EQ(plain.exit_code, 1);
  EXPECT_EQ(rig.exit_code, 1);
  json rig_report = json::parse(rig.out);
  EXPECT_FALSE(json::parse(plain.out).contains("rigorous"));
  rig_report.erase("rigorous");
  EXPECT_EQ(rig_report.dump(2) + "\n", plain.out) << "the plain members are unchanged, byte for byte";
  EXPECT_EQ(read_text(junit_plain).find("rigorous summary"), std::string::npos);
  EXPECT_NE(read_text(junit_rig).find("rigorous summary"), std::string::npos);
}

}  // namespace
}  // namespace imsmc::test
