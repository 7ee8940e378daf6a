// The closed loops of paper 2's scenarios (docs/scenarios.md): the discrete block control
// [P2 step 1]-[P2 step 17] on the continuous voltage-fed alpha-beta model (exact Taylor flow),
// fed the measured state or the flux/load observer's estimates [P2 (15)]; and the open-loop
// comparison of the continuous model with the discrete model (4).
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <random>

#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/observers.hpp"
#include "imsmc/reference/scalar.hpp"
#include "scenario_loops.hpp"

namespace imsmc::oracle::scenario_loops {
namespace {

using State2 = reference::MotorState2<double>;
using Estimate = reference::FluxLoadEstimate<double>;

struct Paper2Refs {
  const ScenarioConfig& c;
  double omega_r(double t) const { return c.omega_r_amplitude * std::sin(c.omega_r_frequency * t); }
  double psi_r(double t) const { return c.psi_r_final * (1.0 - std::exp(-t / c.psi_r_tau)); }
  double load(double t) const {
    const double phase = std::fmod(t, c.load_period);
    return phase < 0.5 * c.load_period ? -c.load_amplitude : c.load_amplitude;
  }
};

/// N(0, 1) draws, reproducible across platforms up to libm's log/sqrt/cos/sin: std::mt19937_64
/// (its sequence is fixed by the C++ standard; std::normal_distribution is not), 53-bit uniforms
/// u = (floor(w / 2^11) + 1/2) 2^-53 in (0, 1), and the Box-Muller pair
/// sqrt(-2 ln u1) (cos 2 pi u2, sin 2 pi u2), used in that order.
class StandardNormalSource {
 public:
  explicit StandardNormalSource(unsigned long long seed) : gen_(seed) {}
  double next() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    have_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  double uniform() { return (static_cast<double>(gen_() >> 11) + 0.5) * 0x1p-53; }
  std::mt19937_64 gen_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

struct Paper2ControlOut {
  double u_alpha, u_beta, S_alpha, S_beta, Im_hat_next;
  bool saturated = false;
};

/// The block control and the observer of one impl. `est` (double) mirrors the observer's
/// estimate for the trace and, in observer mode, for the block control's inputs.
struct Paper2Laws {
  std::function<Paper2ControlOut(const State2&, double t, double TL)> control;
  std::function<void(const State2&)> observe;
};

/// Reference laws at scalar R (double for kReference): the controller and observer keep their
/// own estimates at R; `est` mirrors them.
template <typename R>
Paper2Laws reference_paper2_laws(const ScenarioConfig& c, const Paper2Refs& refs, bool observer, double T,
                                 Estimate& est) {
  struct State {
    reference::BlockControlSpec<R> spec;
    reference::Paper2Constants<R> constants;
    reference::FluxLoadEstimate<R> est;
    R im_hat;
  };
  auto st = std::make_shared<State>();
  st->spec = read_block_control_spec<R>(c.spec, "scenario.spec");
  st->constants = reference::paper2_constants(st->spec.motor, st->spec.T_s);
  st->est = {R(0), R(0), reference::AlphaBetaVec<R>(R(c.psi0[0]), R(c.psi0[1]))};
  st->im_hat = R(0);
  Paper2Laws laws;
  laws.control = [&refs, observer, T, st](const State2& x, double t, double TL) {
    const reference::AlphaBetaVec<R> psi =
        observer ? st->est.psi_hat : reference::AlphaBetaVec<R>(R(x.psi_alpha), R(x.psi_beta));
    reference::BlockControlInput<R> in{R(x.omega), psi, reference::AlphaBetaVec<R>(R(x.i_alpha), R(x.i_beta)),
                                       observer ? st->est.TL_hat : R(TL), st->im_hat};
    reference::BlockControlRefs<R> r{{R(refs.omega_r(t)), R(refs.omega_r(t + T)), R(refs.omega_r(t + 2 * T))},
                                     {R(refs.psi_r(t)), R(refs.psi_r(t + T)), R(refs.psi_r(t + 2 * T))}};
    const auto o = reference::block_control_step(st->spec, st->constants, in, r);
    st->im_hat = o.Im_hat_next;
    return Paper2ControlOut{static_cast<double>(o.u(0)), static_cast<double>(o.u(1)), static_cast<double>(o.S(0)),
                            static_cast<double>(o.S(1)), static_cast<double>(o.Im_hat_next), o.saturated};
  };
  laws.observe = [&est, st](const State2& x) {
    st->est = reference::flux_load_observer_step(st->spec, st->constants, R(x.omega),
                                                 reference::AlphaBetaVec<R>(R(x.i_alpha), R(x.i_beta)), st->est);
    est.omega_hat = static_cast<double>(st->est.omega_hat);
    est.TL_hat = static_cast<double>(st->est.TL_hat);
    est.psi_hat = {static_cast<double>(st->est.psi_hat(0)), static_cast<double>(st->est.psi_hat(1))};
  };
  return laws;
}

/// The production cores at F on the deployed gains; the observer's estimate lives in `est`.
template <typename F>
Paper2Laws production_paper2_laws(const ScenarioConfig& c, const Paper2Refs& refs, bool observer, double T,
                                  const Deployment& deployment, Estimate& est) {
  const DeployedGains<F>& gains = deployment.gains<F>();
  auto bc = std::make_shared<production::BlockControl<F>>(required(gains.block_control, Core::kBlockControl));
  auto ob = std::make_shared<production::FluxLoadObserver<F>>(
      required(gains.flux_load_observer, Core::kFluxLoadObserver),
      production::FluxLoadEstimate<F>{F(0), F(0), static_cast<F>(c.psi0[0]), static_cast<F>(c.psi0[1])});
  Paper2Laws laws;
  laws.control = [&refs, &est, observer, T, bc](const State2& x, double t, double TL) {
    const auto psi = observer ? est.psi_hat : reference::AlphaBetaVec<double>(x.psi_alpha, x.psi_beta);
    production::BlockControlInput<F> in{
        F(x.omega),
        F(x.i_alpha),
        F(x.i_beta),
        F(psi(0)),
        F(psi(1)),
        F(observer ? est.TL_hat : TL),
        {F(refs.omega_r(t)), F(refs.omega_r(t + T)), F(refs.omega_r(t + 2 * T))},
        {F(refs.psi_r(t)), F(refs.psi_r(t + T)), F(refs.psi_r(t + 2 * T))}};
    const auto o = bc->step(in);
    check_status(o.status, t);
    return Paper2ControlOut{double(o.u[0]), double(o.u[1]), double(o.S[0]), double(o.S[1]), double(o.Im_hat_next),
                            o.saturated};
  };
  laws.observe = [&est, ob](const State2& x) {
    const auto o = ob->step(F(x.omega), F(x.i_alpha), F(x.i_beta));
    check_status(o.status, 0.0);
    est.omega_hat = o.next.omega_hat;
    est.TL_hat = o.next.TL_hat;
    est.psi_hat = {o.next.psi_hat_alpha, o.next.psi_hat_beta};
  };
  return laws;
}

Paper2Laws make_paper2_laws(const ScenarioConfig& c, Impl impl, unsigned digits, const Paper2Refs& refs,
                            bool observer, double T, Estimate& est) {
  if (impl == Impl::kReference) return reference_paper2_laws<double>(c, refs, observer, T, est);
  if (impl == Impl::kReferenceFloat128) return reference_paper2_laws<reference::Float128>(c, refs, observer, T, est);
  if (impl == Impl::kReferenceMpDyn) return reference_paper2_laws<reference::MpDyn>(c, refs, observer, T, est);
  const Deployment deployment = [&] {
    reference::ScopedDigits scoped(digits);
    return deploy(c.spec, "");
  }();
  return impl == Impl::kDouble ? production_paper2_laws<double>(c, refs, observer, T, deployment, est)
                               : production_paper2_laws<float>(c, refs, observer, T, deployment, est);
}

/// The plotted columns, then the columns `imsmc check` reads, as the controller (and the
/// observer) saw them: in observer mode psi_alpha, psi_beta and TL are the estimates the block
/// control was fed.
void add_paper2_columns(ScenarioTrace& trace, bool observer) {
  trace.columns = {"t [s]",
                       "omega [rad/s]",
                       "omega_r [rad/s]",
                       "e_omega [rad/s]",
                       "psi2 [Wb^2]",
                       "psi2_r [Wb^2]",
                       "e_psi2 [Wb^2]",
                       "psi_alpha [Wb]",
                       "psi_beta [Wb]",
                       "i_alpha [A]",
                       "i_beta [A]",
                       "Im [A]",
                       "Im_hat [A]",
                       "u_alpha [V]",
                       "u_beta [V]",
                       "u_norm [V]",
                       "saturated",
                       "S_alpha [A]",
                       "S_beta [A]",
                       "TL [N m]",
                       "TL_hat [N m]",
                       "omega_hat [rad/s]",
                       "psi_hat_alpha [Wb]",
                       "psi_hat_beta [Wb]"};
  // The columns `imsmc check` reads, as the controller (and the observer) saw them: in observer
  // mode psi_alpha, psi_beta and TL are the estimates the block control was fed.
  for (const char* col : {"k", "omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta", "TL", "Im_hat",
                          "omega_r0", "omega_r1", "omega_r2", "psi_r0", "psi_r1", "psi_r2", "u_alpha", "u_beta"}) {
    trace.columns.push_back(col);
  }
  if (observer) {
    for (const char* col : {"omega_hat", "TL_hat", "psi_hat_alpha", "psi_hat_beta", "omega_hat_next", "TL_hat_next",
                            "psi_hat_alpha_next", "psi_hat_beta_next"}) {
      trace.columns.push_back(col);
    }
  }
}

/// Extremes over the run, and over the window [2, 4] s where the paper's figures are read.
struct Paper2Extremes {
  double max_ew = 0.0, max_ep = 0.0, max_u = 0.0, max_eTL = 0.0, max_epsi_est = 0.0, max_ew_all = 0.0;
  std::size_t saturated = 0;
};

Json paper2_summary(const ScenarioConfig& c, Impl impl, double u0, bool observer, std::size_t n,
                    const Paper2Extremes& e) {
  const bool noisy = c.load_noise_std > 0.0;
  Json s;
  s["scenario"] = c.name;
  s["kind"] = scenario_kind_name(c.kind);
  s["impl"] = impl_name(impl);
  s["mode"] = observer ? "observer" : "full_state";
  s["load"] = {{"square_wave_amplitude_Nm", c.load_amplitude},
               {"period_s", c.load_period},
               {"noise_std_Nm", c.load_noise_std},
               {"noise", noisy ? "additive N(0, std^2), one draw per sample held over T; std::mt19937_64 + Box-Muller"
                               : "off"},
               {"seed", c.seed}};
  s["plant"] = "continuous voltage-fed alpha-beta model, exact Taylor flow in double over each T with u, T_L held";
  s["duration_s"] = c.duration;
  Json m;
  const bool window = c.duration > 2.0;
  m["window_s"] = {2.0, std::min(4.0, c.duration)};
  m["max_abs_e_omega_window_rad_s"] = window ? Json(e.max_ew) : Json(nullptr);
  m["max_abs_e_psi2_window_Wb2"] = window ? Json(e.max_ep) : Json(nullptr);
  m["max_abs_e_omega_rad_s"] = e.max_ew_all;
  m["max_u_norm_V"] = e.max_u;
  m["u0_V"] = u0;
  m["saturated_samples"] = e.saturated;
  m["samples"] = n;
  if (observer) {
    m["max_abs_TL_estimate_error_window_Nm"] = window ? Json(e.max_eTL) : Json(nullptr);
    m["max_flux_estimate_error_window_Wb"] = window ? Json(e.max_epsi_est) : Json(nullptr);
  }
  s["metrics"] = m;
  return s;
}

}  // namespace

ScenarioResult run_paper2_open_loop(const ScenarioConfig& c) {
  const auto spec = read_block_control_spec<double>(c.spec, "scenario.spec");
  const double T = spec.T_s;
  const std::size_t n = sample_count(c.duration, T, "scenario.duration");
  reference::MotorState2<double> xc{0.0, c.psi0[0], c.psi0[1], 0.0, 0.0, 0.0};
  auto xd = xc;
  ScenarioResult res;
  res.trace.columns = {"t [s]",
                       "u_alpha [V]",
                       "u_beta [V]",
                       "omega_continuous [rad/s]",
                       "omega_discrete [rad/s]",
                       "omega_difference [rad/s]",
                       "psi2_continuous [Wb^2]",
                       "psi2_discrete [Wb^2]",
                       "i_alpha_continuous [A]",
                       "i_alpha_discrete [A]"};
  double max_diff = 0.0, max_omega = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double ph = 2.0 * std::numbers::pi * c.open_loop_frequency * t;
    const reference::Voltage2<double> u{c.open_loop_voltage * std::cos(ph), c.open_loop_voltage * std::sin(ph)};
    const double dw = xc.omega - xd.omega;
    max_diff = std::max(max_diff, std::abs(dw));
    max_omega = std::max(max_omega, std::abs(xc.omega));
    res.trace.rows.push_back({t, u.u_alpha, u.u_beta, xc.omega, xd.omega, dw,
                              xc.psi_alpha * xc.psi_alpha + xc.psi_beta * xc.psi_beta,
                              xd.psi_alpha * xd.psi_alpha + xd.psi_beta * xd.psi_beta, xc.i_alpha, xd.i_alpha});
    xc = reference::paper2_continuous_flow(spec.motor, T, xc, u, 0.0);
    xd = reference::paper2_discrete_step(spec.motor, T, xd, u, 0.0);
  }
  Json s;
  s["scenario"] = c.name;
  s["kind"] = scenario_kind_name(c.kind);
  s["impl"] = "reference";
  s["plant"] = "continuous alpha-beta model (exact Taylor flow, double) vs discrete model (4) with c1 = (mu/alpha)(1-a)";
  s["inputs"] = {{"voltage_amplitude_V", c.open_loop_voltage}, {"frequency_Hz", c.open_loop_frequency},
                 {"load_Nm", 0.0}};
  s["duration_s"] = c.duration;
  s["metrics"] = {{"max_abs_omega_difference_rad_s", max_diff},
                  {"max_abs_omega_continuous_rad_s", max_omega},
                  {"final_omega_continuous_rad_s", xc.omega},
                  {"final_omega_discrete_rad_s", xd.omega}};
  res.summary = s;
  return res;
}

ScenarioResult run_paper2(const ScenarioConfig& c, Impl impl, unsigned digits) {
  const bool observer = c.kind == ScenarioKind::kPaper2Observer;
  const auto spec = read_block_control_spec<double>(c.spec, "scenario.spec");
  const double T = spec.T_s;
  const std::size_t n = sample_count(c.duration, T, "scenario.duration");
  const Paper2Refs refs{c};
  Estimate est{0.0, 0.0, reference::AlphaBetaVec<double>(c.psi0[0], c.psi0[1])};
  double im_hat = 0.0;
  const Paper2Laws laws = make_paper2_laws(c, impl, digits, refs, observer, T, est);

  ScenarioResult res;
  add_paper2_columns(res.trace, observer);
  auto seen = [impl](double v) { return as_seen(impl, v); };
  State2 x{0.0, c.psi0[0], c.psi0[1], 0.0, 0.0, 0.0};
  const bool noisy = c.load_noise_std > 0.0;
  StandardNormalSource noise(c.seed);
  Paper2Extremes e;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double TL = refs.load(t) + (noisy ? c.load_noise_std * noise.next() : 0.0);
    const double Im = std::hypot(x.i_alpha, x.i_beta);
    const auto est_k = est;  // estimates at k, before the observer's update with sample k
    const Paper2ControlOut o = laws.control(x, t, TL);
    const double un = std::hypot(o.u_alpha, o.u_beta);
    const double psi2 = x.psi_alpha * x.psi_alpha + x.psi_beta * x.psi_beta;
    const double ew = x.omega - refs.omega_r(t), ep = psi2 - refs.psi_r(t);
    res.trace.rows.push_back({t,
                              x.omega,
                              refs.omega_r(t),
                              ew,
                              psi2,
                              refs.psi_r(t),
                              ep,
                              x.psi_alpha,
                              x.psi_beta,
                              x.i_alpha,
                              x.i_beta,
                              Im,
                              im_hat,
                              o.u_alpha,
                              o.u_beta,
                              un,
                              o.saturated ? 1.0 : 0.0,
                              o.S_alpha,
                              o.S_beta,
                              TL,
                              est_k.TL_hat,
                              est_k.omega_hat,
                              est_k.psi_hat(0),
                              est_k.psi_hat(1)});
    std::vector<double>& row = res.trace.rows.back();
    const auto psi_in = observer ? est_k.psi_hat : reference::AlphaBetaVec<double>(x.psi_alpha, x.psi_beta);
    for (double v : {static_cast<double>(k), seen(x.omega), seen(psi_in(0)), seen(psi_in(1)), seen(x.i_alpha),
                     seen(x.i_beta), seen(x.theta), seen(observer ? est_k.TL_hat : TL), seen(im_hat),
                     seen(refs.omega_r(t)), seen(refs.omega_r(t + T)), seen(refs.omega_r(t + 2 * T)), seen(refs.psi_r(t)),
                     seen(refs.psi_r(t + T)), seen(refs.psi_r(t + 2 * T)), o.u_alpha, o.u_beta}) {
      row.push_back(v);
    }
    if (observer) {
      for (double v : {seen(est_k.omega_hat), seen(est_k.TL_hat), seen(est_k.psi_hat(0)), seen(est_k.psi_hat(1))}) {
        row.push_back(v);
      }
    }
    e.max_u = std::max(e.max_u, un);
    if (o.saturated) ++e.saturated;
    e.max_ew_all = std::max(e.max_ew_all, std::abs(ew));
    if (t >= 2.0 && t <= 4.0) {
      e.max_ew = std::max(e.max_ew, std::abs(ew));
      e.max_ep = std::max(e.max_ep, std::abs(ep));
      e.max_eTL = std::max(e.max_eTL, std::abs(TL - est_k.TL_hat));
      e.max_epsi_est = std::max(e.max_epsi_est, std::hypot(x.psi_alpha - est_k.psi_hat(0), x.psi_beta - est_k.psi_hat(1)));
    }
    laws.observe(x);
    if (observer) {
      for (double v : {seen(est.omega_hat), seen(est.TL_hat), seen(est.psi_hat(0)), seen(est.psi_hat(1))}) {
        res.trace.rows.back().push_back(v);
      }
    }
    im_hat = o.Im_hat_next;
    x = reference::paper2_continuous_flow(spec.motor, T, x, {o.u_alpha, o.u_beta}, TL);
    if (!std::isfinite(x.omega) || !std::isfinite(x.i_alpha)) throw NumericalError("paper 2 plant state not finite");
  }
  res.summary = paper2_summary(c, impl, spec.u0, observer, n, e);
  return res;
}

}  // namespace imsmc::oracle::scenario_loops
