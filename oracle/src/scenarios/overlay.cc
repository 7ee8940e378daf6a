// Production against reference for one scenario (see overlay.hpp): the three runs, the
// deviations, overlay.csv, the gnuplot script and deviation.json.
#include "imsmc/oracle/scenarios/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

bool is_paper1(const ScenarioConfig& c) {
  return c.kind == ScenarioKind::kPaper1Continuous || c.kind == ScenarioKind::kPaper1Discrete;
}

/// Paper 1: position error, speed, control iqs*; paper 2: speed, squared flux magnitude (the
/// controlled quantity of [P2 step 1]), the two stator voltages.
std::vector<OverlaySignal> signals_of(const ScenarioConfig& c) {
  if (is_paper1(c)) {
    return {{"x1 [rad]", "x1 = theta - theta_ref (position error)"},
            {"x2 [rad/s]", "x2 = d theta/dt (speed)"},
            {"u [A]", "u = iqs* (control)"}};
  }
  return {{"omega [rad/s]", "omega (speed)"},
          {"psi2 [Wb^2]", "|Psi|^2 (squared rotor flux magnitude)"},
          {"u_alpha [V]", "u alpha (stator voltage)"},
          {"u_beta [V]", "u beta (stator voltage)"}};
}

/// The file-name stem of a column: its name before the unit ("u_alpha [V]" -> "u_alpha").
std::string stem_of(const std::string& column) { return column.substr(0, column.find(' ')); }
/// The unit of a column without brackets ("x1 [rad]" -> "rad").
std::string unit_of(const std::string& column) {
  const auto open = column.find('['), close = column.find(']');
  return open == std::string::npos || close == std::string::npos ? "-" : column.substr(open + 1, close - open - 1);
}

/// The first sample whose decision column differs between the runs (rows.size() if none).
std::size_t first_divergence(const ScenarioTrace& production, const ScenarioTrace& reference, const std::string& col) {
  const auto p = production.values(col), r = reference.values(col);
  for (std::size_t k = 0; k < std::min(p.size(), r.size()); ++k) {
    if (p[k] != r[k]) return k;
  }
  return r.size();
}

void add_deviations(OverlayResult& o, const ScenarioTrace& production, const char* impl, double unit_roundoff,
                    std::optional<double>& divergence) {
  const ScenarioTrace& ref = o.reference.trace;
  if (production.rows.size() != ref.rows.size()) throw NumericalError("overlay: runs of different lengths");
  const auto t = ref.values("t [s]");
  const std::size_t k_div = first_divergence(production, ref, o.decision);
  if (k_div < t.size()) divergence = t[k_div];
  const double n = static_cast<double>(t.size());
  for (const OverlaySignal& s : o.signals) {
    const auto p = production.values(s.column), r = ref.values(s.column);
    SignalDeviation d;
    d.column = s.column;
    d.impl = impl;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double e = std::abs(p[k] - r[k]);
      if (!(e <= d.max_abs)) d.max_abs = e, d.t_at_max = t[k];  // NaN propagates as the maximum
      if (k < k_div) d.max_abs_agreed = std::max(d.max_abs_agreed, e);
      d.scale = std::max(d.scale, std::abs(r[k]));
    }
    d.bound = n * kOverlayBudgetUlps * unit_roundoff * d.scale;
    o.deviations.push_back(d);
  }
}

Json optional_time(const std::optional<double>& t) { return t ? Json(*t) : Json(nullptr); }

std::string overlay_csv(const OverlayResult& o) {
  ScenarioTrace table;
  table.columns = {"t [s]"};
  for (const OverlaySignal& s : o.signals) {
    for (const char* run : {" reference", " double", " float"}) table.columns.push_back(s.column + run);
  }
  const auto t = o.reference.trace.values("t [s]");
  table.rows.assign(t.size(), {});
  for (std::size_t k = 0; k < t.size(); ++k) table.rows[k].push_back(t[k]);
  for (const OverlaySignal& s : o.signals) {
    for (const ScenarioResult* run : {&o.reference, &o.production_double, &o.production_float}) {
      const auto v = run->trace.values(s.column);
      for (std::size_t k = 0; k < t.size(); ++k) table.rows[k].push_back(v[k]);
    }
  }
  return trace_csv(table);
}

/// overlay.gp: one overlay figure per signal (reference thick grey solid, double blue dashed,
/// float red dotted) and one deviation figure, a panel per signal on a log axis.
std::string overlay_script(const ScenarioConfig& c, const OverlayResult& o, std::vector<std::string>& files) {
  std::ostringstream gp;
  const std::string ref_title = "reference laws at MpDyn (" + std::to_string(o.digits) + " digits)";
  gp << "set terminal pngcairo size 1000,650 noenhanced font 'Sans,11'\nset datafile separator ','\nset grid\n"
     << "set key top right box opaque\nset xlabel \"t [s]\"\n";
  const std::string style = is_paper1(c) ? "steps" : "lines";
  for (std::size_t i = 0; i < o.signals.size(); ++i) {
    const OverlaySignal& s = o.signals[i];
    const std::size_t col = 2 + 3 * i;  // reference; double col + 1, float col + 2 (gnuplot counts from 1)
    const std::string file = "overlay_" + stem_of(s.column) + ".png";
    files.push_back(file);
    gp << "set output '" << file << "'\nset title \"" << c.name << ": " << s.name
       << ", production against reference\"\nset ylabel \"" << s.column << "\"\n"
       << "plot 'overlay.csv' skip 1 using 1:" << col << " with " << style << " lw 5 lc rgb '#a0a0a0' title \""
       << ref_title << "\", \\\n     'overlay.csv' skip 1 using 1:" << col + 1 << " with " << style
       << " lw 2 dt 2 lc rgb '#1f4fbf' title \"production double\", \\\n     'overlay.csv' skip 1 using 1:" << col + 2
       << " with " << style << " lw 1.5 dt 3 lc rgb '#d02020' title \"production float\"\n";
  }
  files.push_back("overlay_deviation.png");
  gp << "set terminal pngcairo size 1000," << 260 * o.signals.size() << " noenhanced font 'Sans,10'\n"
     << "set output 'overlay_deviation.png'\nset logscale y\nset format y '%.0e'\nset key top right box opaque\n"
     << "set multiplot layout " << o.signals.size() << ",1 title \"" << c.name
     << ": |production - reference| per signal (zero deviations not drawn)\"\n";
  for (std::size_t i = 0; i < o.signals.size(); ++i) {
    const std::size_t col = 2 + 3 * i;
    auto dev = [col](std::size_t other) {
      return "(abs($" + std::to_string(other) + "-$" + std::to_string(col) + ") > 0 ? abs($" + std::to_string(other) +
             "-$" + std::to_string(col) + ") : 1/0)";
    };
    gp << "set title \"" << o.signals[i].name << "\"\nset ylabel \"|delta| [" << unit_of(o.signals[i].column)
       << "]\"\nplot 'overlay.csv' skip 1 using 1:" << dev(col + 2)
       << " with points pt 7 ps 0.3 lc rgb '#d02020' title \"|float - reference|\", \\\n     'overlay.csv' skip 1 using 1:"
       << dev(col + 1) << " with points pt 5 ps 0.3 lc rgb '#1f4fbf' title \"|double - reference|\"\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

std::string three_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

bool scenario_has_controller(const ScenarioConfig& config) { return config.kind != ScenarioKind::kPaper2OpenLoop; }

OverlayResult run_overlay(const ScenarioConfig& config, unsigned digits) {
  if (!scenario_has_controller(config)) throw InputError("invalid_value", "scenario", "overlay needs a controller");
  OverlayResult o;
  o.digits = digits;
  o.signals = signals_of(config);
  o.decision = is_paper1(config) ? "sigma" : "saturated";
  o.reference = run_scenario(config, Impl::kReferenceMpDyn, digits);
  o.production_double = run_scenario(config, Impl::kDouble, digits);
  o.production_float = run_scenario(config, Impl::kFloat, digits);
  add_deviations(o, o.production_double.trace, "double", std::ldexp(1.0, -std::numeric_limits<double>::digits),
                 o.divergence_double);
  add_deviations(o, o.production_float.trace, "float", std::ldexp(1.0, -std::numeric_limits<float>::digits),
                 o.divergence_float);
  return o;
}

Json overlay_json(const OverlayResult& o) {
  Json j{{"reference", impl_name(Impl::kReferenceMpDyn)},
         {"digits", o.digits},
         {"samples", o.reference.trace.rows.size()},
         {"budget_ulps_per_sample", kOverlayBudgetUlps},
         {"bound", "samples * budget_ulps_per_sample * u_F * scale (docs/scenarios.md)"},
         {"decision", o.decision},
         {"divergence_t_s", {{"double", optional_time(o.divergence_double)}, {"float", optional_time(o.divergence_float)}}},
         {"deviations", Json::array()}};
  for (const SignalDeviation& d : o.deviations) {
    j["deviations"].push_back({{"signal", d.column},
                               {"impl", d.impl},
                               {"max_abs", d.max_abs},
                               {"t_at_max_s", d.t_at_max},
                               {"max_abs_before_divergence", d.max_abs_agreed},
                               {"scale", d.scale},
                               {"bound", d.bound},
                               {"ratio_to_bound", d.bound > 0 ? Json(d.max_abs_agreed / d.bound) : Json(nullptr)}});
  }
  return j;
}

std::string overlay_summary(const Json& deviations, const std::string& impl) {
  std::string text = "largest deviation of " + impl + " from reference_mpdyn: ";  // no "|": a Markdown cell
  bool first = true;
  for (const Json& d : deviations["deviations"]) {
    if (d["impl"] != impl) continue;
    const std::string signal = d["signal"];
    text += (first ? "" : "; ") + stem_of(signal) + " " + three_digits(d["max_abs"].get<double>()) + " " +
            unit_of(signal) + " (bound " + three_digits(d["bound"].get<double>()) + ")";
    first = false;
  }
  const Json& div = deviations["divergence_t_s"][impl];
  text += div.is_null() ? "; decisions (" + deviations["decision"].get<std::string>() + ") all equal"
                        : "; first " + deviations["decision"].get<std::string>() + " difference at t = " +
                              three_digits(div.get<double>()) + " s (the bound applies before it)";
  return text;
}

OverlayOutputs write_overlay_outputs(const std::filesystem::path& dir, const ScenarioConfig& config,
                                     const OverlayResult& result) {
  OverlayOutputs out;
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "overlay.csv", overlay_csv(result));
  std::vector<std::string> pngs;
  write_file_atomic(dir / "overlay.gp", overlay_script(config, result, pngs));
  out.plots = run_gnuplot(dir, "overlay.gp", pngs);
  out.deviations = overlay_json(result);
  out.deviations["plots"] = {{"written", out.plots.written}, {"files", out.plots.files}, {"script", "overlay.gp"}};
  if (!out.plots.written) out.deviations["plots"]["skipped"] = out.plots.reason;
  write_file_atomic(dir / "deviation.json", out.deviations.dump(2) + "\n");
  out.files = {"overlay.csv", "overlay.gp"};
  if (std::filesystem::exists(dir / "overlay.log")) out.files.push_back("overlay.log");  // gnuplot failed
  out.files.insert(out.files.end(), out.plots.files.begin(), out.plots.files.end());
  out.files.push_back("deviation.json");
  return out;
}

}  // namespace imsmc::oracle
