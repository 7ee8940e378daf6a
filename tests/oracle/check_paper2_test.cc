// `imsmc check` on paper-2 traces recorded from the production cores in closed loop with the
// production discrete motor as plant (the software-in-the-loop use case): faithful block-control
// (both modes) and flux/load-observer traces pass, a corrupted sample is reported with its k and
// field, and malformed traces exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

struct Paper2CheckFiles : test::TempDir {
  Paper2CheckFiles() : TempDir("check_paper2") {}
};

std::string observer_mode_spec() {
  Json j = parse_json_exact(kPaper2BlockControlSpec);
  j["mode"] = "observer";
  return j.dump();
}

struct Traces {
  std::string block_control, observer;
};

// Plant: production MotorDiscrete; controller: production BlockControl fed the plant's flux and
// load (full state) or the production FluxLoadObserver's estimates (observer mode). Speed
// reference 100 rad/s, squared-flux reference 0.25 Wb^2, load 0.5 N m, initial flux (0.3, 0) Wb.
// `corrupt_k` >= 0 multiplies the recorded u_alpha (block control) resp. omega_hat_next
// (observer) of that sample by 1.001.
template <typename F>
Traces closed_loop(bool observer_mode, int steps, int corrupt_k = -1) {
  reference::ScopedDigits d(50);
  const auto rec = deploy(parse_json_exact(kPaper2BlockControlSpec), "").records;
  auto bg = block_control_gains<F>(rec[0]);
  bg.mode = observer_mode ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState;
  production::BlockControl<F> law(bg);
  production::FluxLoadObserver<F> obs(flux_load_observer_gains<F>(rec[1]),
                                      production::FluxLoadEstimate<F>{F(0), F(0), F(0.3), F(0)});
  production::MotorDiscrete<F> plant(motor_discrete_gains<F>(rec[2]),
                                     production::MotorState<F>{F(0), F(0.3), F(0), F(0), F(0), F(0)});
  const F TL = F(0.5);
  std::ostringstream bc, ob;
  bc << "k,omega,psi_alpha,psi_beta,i_alpha,i_beta,theta,TL,Im_hat,omega_r0,omega_r1,omega_r2,psi_r0,psi_r1,psi_r2,"
        "u_alpha,u_beta\n";
  ob << "k,omega,i_alpha,i_beta,u_alpha,u_beta,omega_hat,TL_hat,psi_hat_alpha,psi_hat_beta,omega_hat_next,"
        "TL_hat_next,psi_hat_alpha_next,psi_hat_beta_next\n";
  auto h = [](F v) { return reference::to_hex(v); };
  for (int k = 0; k < steps; ++k) {
    const auto x = plant.state();
    const auto est = obs.estimate();
    production::BlockControlInput<F> in{};
    in.omega = x.omega, in.i_alpha = x.i_alpha, in.i_beta = x.i_beta;
    in.psi_alpha = observer_mode ? est.psi_hat_alpha : x.psi_alpha;
    in.psi_beta = observer_mode ? est.psi_hat_beta : x.psi_beta;
    in.TL = observer_mode ? est.TL_hat : TL;
    in.omega_r = {F(100), F(100), F(100)};
    in.psi_r = {F(0.25), F(0.25), F(0.25)};
    const F im_hat = law.im_hat();
    const auto out = law.step(in);
    EXPECT_TRUE(out.status == production::Status::kOk || out.status == production::Status::kSaturated)
        << production::to_string(out.status) << " at k = " << k;
    F ua = out.u[0];
    if (k == corrupt_k) ua = std::nextafter(ua, F(1e9)) * F(1.001);
    bc << k << "," << h(in.omega) << "," << h(in.psi_alpha) << "," << h(in.psi_beta) << "," << h(in.i_alpha) << ","
       << h(in.i_beta) << "," << h(x.theta) << "," << h(in.TL) << "," << h(im_hat);
    for (F v : in.omega_r) bc << "," << h(v);
    for (F v : in.psi_r) bc << "," << h(v);
    bc << "," << h(ua) << "," << h(out.u[1]) << "\n";
    const auto on = obs.step(x.omega, x.i_alpha, x.i_beta);
    F wn = on.next.omega_hat;
    if (k == corrupt_k) wn = std::nextafter(wn, F(1e9)) * F(1.001);
    ob << k << "," << h(x.omega) << "," << h(x.i_alpha) << "," << h(x.i_beta) << "," << h(out.u[0]) << ","
       << h(out.u[1]) << "," << h(est.omega_hat) << "," << h(est.TL_hat) << "," << h(est.psi_hat_alpha) << ","
       << h(est.psi_hat_beta) << "," << h(wn) << "," << h(on.next.TL_hat) << "," << h(on.next.psi_hat_alpha) << ","
       << h(on.next.psi_hat_beta) << "\n";
    plant.step(out.u[0], out.u[1], TL);
  }
  return {bc.str(), ob.str()};
}

Traces traces_of(const std::string& scalar, bool observer_mode, int steps, int corrupt_k = -1) {
  return scalar == "float" ? closed_loop<float>(observer_mode, steps, corrupt_k)
                           : closed_loop<double>(observer_mode, steps, corrupt_k);
}

TEST(CheckPaper2, FaithfulProductionTracesPass) {
  Paper2CheckFiles f;
  const std::string full = f.put("full.json", kPaper2BlockControlSpec);
  const std::string obs = f.put("obs.json", observer_mode_spec());
  for (const std::string scalar : {"double", "float"}) {
    for (bool observer_mode : {false, true}) {
      const Traces t = traces_of(scalar, observer_mode, 300);
      const std::string spec = observer_mode ? obs : full;
      for (const auto& [csv, core] : {std::pair{t.block_control, "block_control"}, std::pair{t.observer, "flux_load_observer"}}) {
        const std::string trace = f.put("t.csv", csv);
        const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--scalar", scalar,
                                        "--report", f.dir + "/report.json"});
        EXPECT_EQ(r.exit_code, 0) << scalar << " observer_mode=" << observer_mode << "\n" << r.out << r.err;
        const Json rep = parse_json_exact(test::read_text(f.dir + "/report.json"));
        EXPECT_EQ(rep.at("mismatch").get<int>(), 0);
        EXPECT_EQ(rep.at("core").get<std::string>(), core) << "the report names the core the trace records";
        EXPECT_EQ(rep.at("law").get<std::string>(), "block_control");
        EXPECT_EQ(rep.at("rows").get<int>(), 300);
        EXPECT_GT(rep.at("match").get<int>(), 250);
      }
    }
  }
}

TEST(CheckPaper2, ACorruptedSampleIsReportedWithItsKAndField) {
  Paper2CheckFiles f;
  const std::string spec = f.put("full.json", kPaper2BlockControlSpec);
  for (const std::string scalar : {"double", "float"}) {
    const Traces t = traces_of(scalar, false, 120, 77);
    const std::pair<std::string, std::string> cases[] = {{t.block_control, "u_alpha"}, {t.observer, "omega_hat_next"}};
    for (const auto& [csv, field] : cases) {
      const std::string trace = f.put("t.csv", csv);
      const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--scalar", scalar,
                                      "--report", f.dir + "/report.json"});
      EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
      const Json rep = parse_json_exact(test::read_text(f.dir + "/report.json"));
      EXPECT_EQ(rep.at("mismatch").get<int>(), 1) << rep.dump(1);
      const Json& m = rep.at("first_mismatch");
      EXPECT_EQ(m.at("k").get<int>(), 77);
      EXPECT_EQ(m.at("field").get<std::string>(), field);
      EXPECT_TRUE(m.contains("external") && m.contains("reference") && m.contains("tolerance"));
    }
  }
}

TEST(CheckPaper2, MalformedTracesExit2) {
  Paper2CheckFiles f;
  const std::string spec = f.put("full.json", kPaper2BlockControlSpec);
  const Traces t = traces_of("double", false, 5);
  // Missing column: the header names "u_b" instead of "u_beta" (rows stay as long as the header).
  std::string missing = t.block_control;
  missing.replace(missing.find(",u_beta"), 7, ",u_b");
  // Ragged row: cut the last cell of line 3.
  std::string ragged = t.block_control;
  const std::size_t l3 = ragged.find('\n', ragged.find('\n', ragged.find('\n') + 1) + 1);
  ragged.erase(ragged.rfind(',', l3), l3 - ragged.rfind(',', l3));
  // Non-number in the observer trace.
  std::string nan_cell = t.observer;
  nan_cell.replace(nan_cell.rfind(','), 1, ",abc");
  for (const auto& [csv, code] : {std::pair{missing, "missing_column"}, std::pair{ragged, "ragged_row"},
                                  std::pair{nan_cell, "not_a_number"}, std::pair{std::string(), "empty_trace"}}) {
    const std::string trace = f.put("bad.csv", csv);
    const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace});
    EXPECT_EQ(r.exit_code, 2) << code << "\n" << r.out << r.err;
    EXPECT_NE((r.out + r.err).find(code), std::string::npos) << r.out << r.err;
  }
}

// Every mismatch is counted; the first 20 are listed in file order with k, line, field, both
// values, the tolerance, its kind and basis. u_alpha is off by a relative 2^-20 on every 7th
// sample: far beyond the double tolerance (a few running-error bounds of the formula).
TEST(CheckPaper2, EveryMismatchIsCountedAndTheFirst20Listed) {
  Paper2CheckFiles f;
  const std::string spec = f.put("full.json", kPaper2BlockControlSpec);
  std::istringstream lines(traces_of("double", false, 300).block_control);
  std::string csv, line;
  std::getline(lines, line);
  csv = line + "\n";
  std::vector<int> corrupted;
  for (int k = 0; std::getline(lines, line); ++k) {
    if (k % 7 == 0) {  // u_alpha is the second-to-last cell
      const std::size_t last = line.rfind(','), prev = line.rfind(',', last - 1);
      const double ua = reference::parse_scalar<double>(line.substr(prev + 1, last - prev - 1), "u_alpha");
      line.replace(prev + 1, last - prev - 1, reference::to_hex(ua * (1 + std::ldexp(1.0, -20))));
      corrupted.push_back(k);
    }
    csv += line + "\n";
  }
  const std::string trace = f.put("t.csv", csv);
  const std::string junit = f.dir + "/junit.xml";
  const auto r = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--junit", junit, "--threads", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["mismatch"], corrupted.size());
  ASSERT_EQ(report["mismatches"].size(), 20u);
  EXPECT_EQ(report["mismatches_listed"], 20);
  for (std::size_t i = 0; i < 20; ++i) {
    const Json& m = report["mismatches"][i];
    EXPECT_EQ(m["k"], corrupted[i]);
    EXPECT_EQ(m["line"], corrupted[i] + 2);
    EXPECT_EQ(m["field"], "u_alpha");
    EXPECT_EQ(m["tolerance_kind"], "absolute");
    EXPECT_FALSE(m["tolerance_basis"].get<std::string>().empty());
    // external = reference (1 + 2^-20) up to the rounding of both: a relative gap of ~2^-20.
    const double ext = reference::parse_scalar<double>(m["external"].get<std::string>(), "external");
    const double ref = reference::parse_scalar<double>(m["reference"].get<std::string>(), "reference");
    EXPECT_NEAR(ext / ref - 1, std::ldexp(1.0, -20), 1e-12) << m.dump();
  }
  EXPECT_EQ(report["first_mismatch"], report["mismatches"][0]);
  // The same verdict whatever the thread count.
  const auto one = test::run_imsmc({"check", "--spec", spec, "--trace", trace, "--threads", "1"});
  EXPECT_EQ(Json::parse(one.out), report);
  // JUnit: one failing testcase per listed mismatch plus the failing summary.
  const std::string xml = test::read_text(junit);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("tests=\"21\" failures=\"21\""), std::string::npos) << xml.substr(0, 400);
  EXPECT_NE(xml.find("name=\"summary\""), std::string::npos);
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout '" + junit + "'").c_str()), 0) << xml;
  }
}

}  // namespace
}  // namespace imsmc::oracle
