// gnuplot scripts for the scenario figures (see plots.hpp).
#include "imsmc/oracle/scenarios/plots.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "imsmc/oracle/io/contract.hpp"

namespace imsmc::oracle {
namespace {

class Script {
 public:
  Script(const ScenarioTrace& trace, std::vector<std::string>& files) : trace_(trace), files_(files) {
    out_ << "set terminal pngcairo size 900,600 noenhanced font 'Sans,10'\n"
         << "set datafile separator ','\nset grid\nset key top right\n";
  }
  std::string col(const std::string& name) const { return std::to_string(trace_.column(name) + 1); }
  /// One figure: file name, title, axis labels, and plot clauses "X:Y|title|style".
  void figure(const std::string& file, const std::string& title, const std::string& xlabel,
              const std::string& ylabel, const std::vector<std::string>& clauses, const std::string& extra = {}) {
    files_.push_back(file);
    out_ << "set output '" << file << "'\nset title \"" << title << "\"\nset xlabel \"" << xlabel
         << "\"\nset ylabel \"" << ylabel << "\"\n"
         << extra << "plot ";
    for (std::size_t i = 0; i < clauses.size(); ++i) out_ << (i ? ", \\\n     " : "") << clauses[i];
    out_ << "\nunset arrow\nunset label\n";
  }
  /// A data clause 'trace.csv' skip 1 using X:Y.
  std::string data(const std::string& x, const std::string& y, const std::string& title,
                   const std::string& style = "lines") const {
    return "'trace.csv' skip 1 using " + col(x) + ":" + col(y) + " with " + style + " title \"" + title + "\"";
  }
  std::string text() const { return out_.str(); }
  /// Script text as is (a second panel of a multiplot figure).
  void raw(const std::string& text) { out_ << text; }

 private:
  const ScenarioTrace& trace_;
  std::vector<std::string>& files_;
  std::ostringstream out_;
};

/// Paper 1 sec. 3 above rated speed ([P1 field weakening]): speed against its set point and the
/// rated speed, and the rotor flux against the weakened reference.
/// The phase plane's ranges: x1 from x0 to 0, x2 over the run, padded (the sector lines would
/// otherwise stretch the axes).
std::string phase_plane_ranges(const ScenarioConfig& c, const ScenarioResult& r) {
  double xmin = std::min(0.0, c.x0[0]), xmax = std::max(0.0, c.x0[0]);
  if (xmax - xmin == 0.0) xmax = xmin + 1.0;
  const double pad = 0.1 * (xmax - xmin);
  const auto x2 = r.trace.values("x2 [rad/s]");
  double ymin = 0.0, ymax = 0.0;
  for (double v : x2) {
    ymin = std::min(ymin, v);
    ymax = std::max(ymax, v);
  }
  if (ymax - ymin == 0.0) ymax = ymin + 1.0;
  const double ypad = 0.2 * (ymax - ymin);
  std::ostringstream out;
  out << "set xrange [" << xmin - pad << ":" << xmax + pad << "]\nset yrange [" << ymin - ypad << ":" << ymax + ypad
      << "]\n";
  return out.str();
}

/// A number for a legend or a title (6 significant digits, no trailing zeros).
std::string short_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void field_weakening_figures(Script& p, const ScenarioConfig& c, const std::string& f) {
  std::vector<std::string> speed{p.data("t [s]", "omega_m [rad/s]", "omega_m"),
                                 p.data("t [s]", "omega_ref [rad/s]", "omega_ref (set point " +
                                                                            short_number(c.speed_set_point) + " rad/s)",
                                        "lines dt 2")};
  if (c.omega_rated > 0.0) {
    speed.push_back(std::to_string(c.omega_rated) + " with lines dt 3 lc rgb 'red' title \"rated speed " +
                    short_number(c.omega_rated) + " rad/s\"");
  }
  p.figure(f + "_fw_speed.png", "speed above rated (field weakening, dq plant)", "t [s]", "omega_m [rad/s]", speed,
           "set autoscale y\nset key bottom right\n");
  p.figure(f + "_fw_flux.png", "rotor flux and the field-weakening reference psi_r*(omega_m)", "t [s]", "[Wb]",
           {p.data("t [s]", "psi_ref [Wb]", "psi_r* = psi_rated min(1, omega_rated/|omega_m|)", "steps dt 2"),
            p.data("t [s]", "psi_norm [Wb]", "|psi_r|"), p.data("t [s]", "psi_dr [Wb]", "psi_dr", "lines dt 3"),
            std::to_string(c.psi_r_ref) + " with lines dt 4 lc rgb 'gray' title \"psi_rated\""},
           "set autoscale y\nset offsets 0, 0, 0.05, 0.05\nset key top right\n");
  p.raw("set offsets 0, 0, 0, 0\n");
}

/// Paper 1 Fig. 1: the hysteresis characteristic sigma(s/delta) of [P1 (38)] with the inner sector
/// |s| <= alpha delta and the outer band alpha delta < |s| <= delta, for the design's alpha; and
/// the same sectors in the phase plane (the design's boundary lines) with the run's samples
/// coloured by sigma.
void sigma_characteristic_figure(Script& p, const ScenarioConfig& c, const ScenarioResult& r) {
  const double alpha = r.summary.at("design").at("alpha").get<double>();
  const std::string a = short_number(alpha);
  std::ostringstream extra;
  extra << "set multiplot layout 1,2 title \"Fig. 1: sigma characteristic (alpha = " << a
        << ") and the sectors of the design\"\n"
        << "set xrange [-1.6:1.6]\nset yrange [-0.2:1.3]\nset key bottom center\n"
        << "set object 1 rect from -" << a << ",-0.2 to " << a << ",1.3 fc rgb '#c8e6c9' fs solid 0.6 behind\n"
        << "set object 2 rect from " << a << ",-0.2 to 1,1.3 fc rgb '#fff3c4' fs solid 0.6 behind\n"
        << "set object 3 rect from -1,-0.2 to -" << a << ",1.3 fc rgb '#fff3c4' fs solid 0.6 behind\n"
        << "set label 1 'inner' at 0,1.22 center\nset label 2 'outer band' at " << (1.0 + alpha) / 2.0
        << ",1.1 center\nset label 3 'outside' at 1.3,1.22 center\n"
        << "set arrow 1 from 1,0 to 1,1 lw 2\nset arrow 2 from -1,0 to -1,1 lw 2\n"
        << "set arrow 3 from " << a << ",1 to " << a << ",0 lw 2\nset arrow 4 from -" << a << ",1 to -" << a
        << ",0 lw 2\n";
  // The two branches: sigma = 0 on |s| <= delta (entered from the inner sector), sigma = 1 on
  // |s| > alpha delta (entered from outside); the vertical arrows are the switches.
  const std::string lower = "(abs(x) <= 1 ? 0 : 1/0) with lines lw 3 lc rgb 'blue' title \"sigma = 0 branch\"";
  const std::string upper =
      "(abs(x) >= " + a + " ? 1 : 1/0) with lines lw 3 lc rgb 'red' title \"sigma = 1 branch\"";
  p.figure("fig1_sigma_characteristic.png", "sigma against s/delta (on at |s| > delta, off at |s| <= alpha delta)",
           "s/delta [-]", "sigma [-]", {lower, upper}, extra.str() + "set samples 2001\n");
  std::ostringstream plane;
  plane << "unset object 1\nunset object 2\nunset object 3\n" << phase_plane_ranges(c, r)
        << "set key top right\nset cbrange [0:1]\nset cblabel 'sigma'\nset palette defined (0 'blue', 1 'red')\n"
        << "set title \"phase plane: |s| = delta (outer) and |s| = alpha delta (inner)\"\n"
        << "set xlabel \"x1 [rad]\"\nset ylabel \"x2 [rad/s]\"\n";
  std::string clauses = "plot '" + std::string("trace.csv") + "' skip 1 using " + p.col("x1 [rad]") + ":" +
                        p.col("x2 [rad/s]") + ":" + p.col("sigma") + " with points pt 7 ps 0.5 palette title \"samples\"";
  bool first = true;
  for (double m : r.sector_slopes) {
    clauses += ", " + std::to_string(m) + "*x with lines lw 2 lc rgb 'dark-orange' " +
               (first ? "title \"|s| = delta\"" : "notitle");
    first = false;
  }
  first = true;
  for (double m : r.inner_sector_slopes) {
    clauses += ", " + std::to_string(m) + "*x with lines lw 2 lc rgb 'dark-green' " +
               (first ? "title \"|s| = alpha delta\"" : "notitle");
    first = false;
  }
  p.raw(plane.str() + clauses + "\nunset multiplot\nunset cblabel\n");
}

void dq_figures(Script& p, const ScenarioConfig& c, const std::string& f);

void paper1_figures(Script& p, const ScenarioConfig& c, const ScenarioResult& r) {
  const bool cont = c.kind == ScenarioKind::kPaper1Continuous;
  const std::string f = cont ? "fig2" : "fig3";
  const std::string law = cont ? "continuous PR-sector law (39), sampled Ts" : "discrete PR-sector law";
  p.figure(f + "a_position.png", "(a) position, " + law, "t [s]", "theta [rad]",
           {p.data("t [s]", "theta [rad]", "theta"), std::to_string(c.position_step) + " with lines dt 2 title \"reference\""});
  p.figure(f + "b_speed.png", "(b) speed", "t [s]", "omega [rad/s]", {p.data("t [s]", "x2 [rad/s]", "x2 = d theta/dt")});
  p.figure(f + "c_control.png", "(c) control iqs* (held over each sample)", "t [s]", "u [A]",
           {p.data("t [s]", "u [A]", "u", "steps")});
  std::vector<std::string> phase{p.data("x1 [rad]", "x2 [rad/s]", "trajectory", "linespoints pt 7 ps 0.3")};
  std::ostringstream extra;
  extra << phase_plane_ranges(c, r) << "set samples 1000\n";
  bool first = true;
  for (double m : r.sector_slopes) {
    phase.push_back(std::to_string(m) + "*x with lines dt 2 lc rgb 'red' " +
                    (first ? "title \"sector boundary |s| = delta\"" : "notitle"));
    first = false;
  }
  first = true;
  for (double m : r.inner_sector_slopes) {
    phase.push_back(std::to_string(m) + "*x with lines dt 3 lc rgb 'blue' " +
                    (first ? "title \"inner sector |s| = alpha delta\"" : "notitle"));
    first = false;
  }
  p.figure(f + "d_phase_plane.png", "(d) phase plane with sector boundaries", "x1 [rad]", "x2 [rad/s]", phase,
           extra.str());
  std::vector<std::string> surf{p.data("t [s]", "s [-]", "s = S x"), p.data("t [s]", "delta [-]", "delta"),
                                "'trace.csv' skip 1 using " + p.col("t [s]") + ":(-$" + p.col("delta [-]") +
                                    ") with lines title \"-delta\""};
  p.figure(f + "e_surface.png", "(e) switching function and sector half-width", "t [s]", "s, delta", surf,
           "set autoscale x\nset autoscale y\n");
  p.figure(f + "f_pnorm.png", "(f) P-norm x^T P x", "t [s]", "L [-]", {p.data("t [s]", "L [-]", "x^T P x")},
           "set logscale y\n");
  p.figure(f + "_sigma.png", "hysteresis state sigma (1 = control active)", "t [s]", "sigma",
           {p.data("t [s]", "sigma", "sigma", "steps")}, "unset logscale y\nset yrange [-0.1:1.1]\n");
  if (c.plant == "dq_pi") dq_figures(p, c, f);
  if (cont) sigma_characteristic_figure(p, c, r);  // last: its multiplot leaves ranges set
}

/// The dq plant's figures (paper 1 Fig. 2 g-h and the currents, torque and voltages).
void dq_figures(Script& p, const ScenarioConfig& c, const std::string& f) {
  // dq plant (paper 1 Fig. 2 g-h: the rotor flux components held at psi_dr = 1 Wb, psi_qr = 0).
  const bool moving = c.speed_set_point != 0.0 || c.omega_rated > 0.0;
  const std::string ref = moving ? p.data("t [s]", "psi_ref [Wb]", "psi_r* (held over Ts)", "steps dt 2")
                                 : std::to_string(c.psi_r_ref) + " with lines dt 2 title \"psi_r*\"";
  p.figure(f + "g_psi_dr.png", "(g) direct rotor flux psi_dr (dq plant, PI current loops)", "t [s]", "psi_dr [Wb]",
           {p.data("t [s]", "psi_dr [Wb]", "psi_dr"), ref}, "set autoscale y\n");
  p.figure(f + "h_psi_qr.png", "(h) quadrature rotor flux psi_qr (dq plant, PI current loops)", "t [s]",
           "psi_qr [Wb]", {p.data("t [s]", "psi_qr [Wb]", "psi_qr"), "0 with lines dt 2 title \"reference 0\""});
  p.figure(f + "_dq_currents.png", "stator currents and their references (dq frame)", "t [s]", "[A]",
           {p.data("t [s]", "i_ds [A]", "i_ds"), p.data("t [s]", "i_ds_ref [A]", "i_ds*", "lines dt 2"),
            p.data("t [s]", "i_qs [A]", "i_qs"), p.data("t [s]", "i_qs_ref [A]", "i_qs* = u", "steps")});
  p.figure(f + "_dq_torque.png", "electromagnetic torque T_e = np (Lm/Lr)(psi_dr i_qs - psi_qr i_ds)", "t [s]",
           "T_e [N m]", {p.data("t [s]", "T_e [N m]", "T_e")});
  p.figure(f + "_dq_voltages.png", "PI current-loop voltages (at t_k+, for the new reference)", "t [s]", "[V]",
           {p.data("t [s]", "v_ds [V]", "v_ds"), p.data("t [s]", "v_qs [V]", "v_qs")});
  if (moving) field_weakening_figures(p, c, f);
}

void paper2_figures(Script& p, const ScenarioConfig& c) {
  if (c.kind == ScenarioKind::kPaper2OpenLoop) {
    p.figure("fig1_speed_comparison.png", "Fig. 1: open-loop speed, continuous vs discrete model (4)", "t [s]",
             "omega [rad/s]",
             {p.data("t [s]", "omega_continuous [rad/s]", "continuous"),
              p.data("t [s]", "omega_discrete [rad/s]", "discrete (4)")});
    p.figure("fig1_speed_difference.png", "continuous minus discrete speed", "t [s]", "delta omega [rad/s]",
             {p.data("t [s]", "omega_difference [rad/s]", "omega_c - omega_d")});
    return;
  }
  const bool obs = c.kind == ScenarioKind::kPaper2Observer;
  p.figure("fig2_current_magnitude_observer.png", "Fig. 2: |i| and its observer Im_hat", "t [s]", "[A]",
           {p.data("t [s]", "Im [A]", "|i|"), p.data("t [s]", "Im_hat [A]", "Im hat")}, "set xrange [0:0.2]\n");
  p.figure("fig3_load.png", "Fig. 3: load torque", "t [s]", "T_L [N m]", {p.data("t [s]", "TL [N m]", "T_L", "steps")},
           "set autoscale x\nset yrange [-1.5:1.5]\n");
  p.figure("fig4_speed.png", "Fig. 4: speed and reference", "t [s]", "omega [rad/s]",
           {p.data("t [s]", "omega [rad/s]", "omega"), p.data("t [s]", "omega_r [rad/s]", "omega_r")},
           "set autoscale y\n");
  p.figure("fig5_speed_error.png", "Fig. 5: speed tracking error", "t [s]", "e_omega [rad/s]",
           {p.data("t [s]", "e_omega [rad/s]", "omega - omega_r")}, "set yrange [-2:2]\n");
  p.figure("fig6_flux.png", "Fig. 6: squared flux magnitude and reference", "t [s]", "|Psi|^2 [Wb^2]",
           {p.data("t [s]", "psi2 [Wb^2]", "|Psi|^2"), p.data("t [s]", "psi2_r [Wb^2]", "psi_r")}, "set autoscale y\n");
  p.figure("fig7_flux_error.png", "Fig. 7: squared flux tracking error", "t [s]", "e_psi [Wb^2]",
           {p.data("t [s]", "e_psi2 [Wb^2]", "|Psi|^2 - psi_r")}, "set yrange [-0.05:0.05]\n");
  if (obs) {
    p.figure("fig8_flux_observer.png", "Fig. 8: rotor flux and its estimate", "t [s]", "[Wb]",
             {p.data("t [s]", "psi_alpha [Wb]", "psi alpha"), p.data("t [s]", "psi_hat_alpha [Wb]", "psi hat alpha"),
              p.data("t [s]", "psi_beta [Wb]", "psi beta"), p.data("t [s]", "psi_hat_beta [Wb]", "psi hat beta")},
             "set autoscale y\nset xrange [3.5:4]\n");
    p.figure("fig9_load_observer.png", "Fig. 9: load torque and its estimate", "t [s]", "[N m]",
             {p.data("t [s]", "TL [N m]", "T_L", "steps"), p.data("t [s]", "TL_hat [N m]", "T_L hat"),
              "'trace.csv' skip 1 using " + p.col("t [s]") + ":($" + p.col("TL [N m]") + "-$" + p.col("TL_hat [N m]") +
                  ") with lines title \"error\""},
             "set autoscale x\nset autoscale y\n");
  }
  p.figure("currents.png", "stator currents", "t [s]", "[A]",
           {p.data("t [s]", "i_alpha [A]", "i alpha"), p.data("t [s]", "i_beta [A]", "i beta")},
           "set autoscale x\nset autoscale y\n");
  p.figure("voltages.png", "stator voltages (||u|| <= u0)", "t [s]", "[V]",
           {p.data("t [s]", "u_alpha [V]", "u alpha"), p.data("t [s]", "u_beta [V]", "u beta"),
            p.data("t [s]", "u_norm [V]", "||u||")});
  p.figure("sliding_variable.png", "sliding variable S_k = x2d_k - i_k", "t [s]", "[A]",
           {p.data("t [s]", "S_alpha [A]", "S alpha"), p.data("t [s]", "S_beta [A]", "S beta")}, "set yrange [-5:5]\n");
}

std::string find_on_path(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return std::filesystem::exists(exe) ? exe : std::string();
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const auto candidate = std::filesystem::path(dir) / exe;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate.string();
  }
  return {};
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace

std::string gnuplot_script(const ScenarioConfig& config, const ScenarioResult& result, std::vector<std::string>& files) {
  Script p(result.trace, files);
  if (config.kind == ScenarioKind::kPaper1Continuous || config.kind == ScenarioKind::kPaper1Discrete) {
    paper1_figures(p, config, result);
  } else {
    paper2_figures(p, config);
  }
  return p.text();
}

PlotOutcome run_gnuplot(const std::filesystem::path& dir, const std::string& script,
                        const std::vector<std::string>& files) {
  PlotOutcome outcome;
  const std::string log = std::filesystem::path(script).stem().string() + ".log";
  const char* env = std::getenv("IMSMC_GNUPLOT");
  const std::string exe_name = env != nullptr ? std::string(env) : std::string("gnuplot");
  if (exe_name.empty()) {
    outcome.reason = "plotting disabled (IMSMC_GNUPLOT is empty)";
    return outcome;
  }
  const std::string exe = find_on_path(exe_name);
  if (exe.empty()) {
    outcome.reason = "gnuplot not found on PATH; " + script + " written, PNGs skipped";
    return outcome;
  }
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && " + shell_quote(exe) + " " + shell_quote(script) +
                          " > " + shell_quote(log) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  bool all = rc == 0;
  for (const auto& f : files) all = all && std::filesystem::exists(dir / f);
  if (!all) {
    outcome.reason = "gnuplot failed (exit " + std::to_string(rc) + "); see " + log;
    return outcome;
  }
  std::error_code ec;
  std::filesystem::remove(dir / log, ec);
  outcome.written = true;
  outcome.files = files;
  return outcome;
}

PlotOutcome write_plots(const std::filesystem::path& dir, const ScenarioConfig& config, const ScenarioResult& result) {
  std::vector<std::string> files;
  write_file_atomic(dir / "plots.gp", gnuplot_script(config, result, files));
  return run_gnuplot(dir, "plots.gp", files);
}

}  // namespace imsmc::oracle
