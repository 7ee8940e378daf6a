// Differential bindings of the paper-2 cores: production BlockControl (full-state and observer
// modes alternately), FluxLoadObserver and MotorDiscrete at float and double against the
// reference (reference/block_control, observers, motor_paper2) at Float128, at the production's
// exact inputs, with the production's deployment gains rounded from the 50-digit design records.
//
// Tolerances. Every output y is judged by |y^ - y_ref| <= E + ref, where
//   E   = the running error bound of the production's own operation sequence
//         (oracle/paper2_budget.hpp, evaluated at Float128 along that sequence with the exact
//         coefficients; each coefficient's one rounding to F counted), and
//   ref = 2^-50 E + 2^-100 (1 + |y_ref|): the Float128 error of the evaluator and of the
//         reference (113-bit arithmetic over the same conditioned terms: (u_128/u_F) E <= 2^-60 E
//         for both F, plus an absolute floor for outputs that cancel to 0).
// Decision (block control): saturation ||u_eq|| > u0. Margin ||u_eq||_ref - u0, sensitivity
// E(||u_eq||) (the evaluator's bound on the production's sqrt(n2)) + gamma_2 u0 (u0_sq rounded
// once and the comparison n2 > u0_sq read as a norm comparison: half of u + u relative).
// Within it the sample is `boundary` and u is checked against the branch the production took.
// The observer and the motor have no decisions: match or mismatch.
#include "imsmc/oracle/diff/diff_paper2.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/observers.hpp"

namespace imsmc::oracle {
namespace {

using budget::Er;
using budget::Paper2Coefficients;

constexpr const char* kBudgetBasis = "paper2_budget running error of the production sequence + 2^-50 E + 2^-100(1+|y|)";

const Deployment& paper2_deployment() { return paper_deployment(kPaper2BlockControlSpec); }

Ref exact_of(const GainsRecord& r, const char* name) { return reference::from_rational<Ref>(r.field(name).exact.at(0)); }

Paper2Coefficients coefficients_of(const Deployment& d) {
  const GainsRecord &b = d.record(Core::kBlockControl), &o = d.record(Core::kFluxLoadObserver),
                    &m = d.record(Core::kMotorDiscrete);
  Paper2Coefficients k;
  k.T_s = exact_of(b, "T_s"), k.a = exact_of(b, "a"), k.a2 = exact_of(b, "a2"), k.c1 = exact_of(b, "c1");
  k.inv_c1 = exact_of(b, "inv_c1"), k.inv_c2 = exact_of(b, "inv_c2"), k.T_over_J = exact_of(b, "T_over_J");
  k.c_theta = exact_of(b, "c_theta"), k.c_load_theta = exact_of(b, "c_load_theta"), k.np = exact_of(b, "np");
  k.npT = exact_of(b, "npT"), k.m_i = exact_of(b, "m_i"), k.m2 = exact_of(b, "m2"), k.phi_ii = exact_of(b, "phi_ii");
  k.phi_ipsi = exact_of(b, "phi_ipsi"), k.phi_wpsi = exact_of(b, "phi_wpsi");
  k.sigma_over_T = exact_of(b, "sigma_over_T"), k.T_over_sigma = exact_of(m, "T_over_sigma");
  k.k1 = exact_of(b, "k1"), k.k2 = exact_of(b, "k2"), k.u0 = exact_of(b, "u0"), k.u0_sq = exact_of(b, "u0_sq");
  k.g = exact_of(b, "g"), k.l1 = exact_of(o, "l1"), k.l2 = exact_of(o, "l2");
  return k;
}

template <typename F>
const char* scalar_name() {
  return std::is_same_v<F, float> ? "float" : "double";
}

template <typename F>
OutputCheck budget_check(const char* name, F y_hat, const Ref& y_ref, const Er<F>& ev) {
  const Ref tol = ev.e + ldexp(ev.e, -50) + ldexp(Ref(1) + abs(y_ref), -100);
  return check_output<F>(name, y_hat, y_ref, tol, kBudgetBasis);
}

template <typename F>
Json hex_list(std::initializer_list<F> values) {
  Json a = Json::array();
  for (F v : values) a.push_back(reference::to_hex(v));
  return a;
}

// A current of magnitude up to 8 A with |a Psi + m_i i| >= 0.02 Wb (the predicted flux stays
// far from the kFluxTooSmall threshold 1e-10 Wb^2 and from the reference's singular_flux).
struct FluxAndCurrent {
  double pa, pb, ia, ib;  // Psi_alpha, Psi_beta [Wb], i_alpha, i_beta [A]
};

FluxAndCurrent generate_flux_and_current(CaseRng& rng, const Paper2Coefficients& k) {
  FluxAndCurrent fc{};
  const double rho = rng.uniform(0.05, 0.7), th = rng.uniform(0, 2 * std::numbers::pi);
  fc.pa = rho * std::cos(th), fc.pb = rho * std::sin(th);
  const double a = static_cast<double>(k.a), mi = static_cast<double>(k.m_i);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const double im = rng.uniform(0, 8), ph = rng.uniform(0, 2 * std::numbers::pi);
    fc.ia = im * std::cos(ph), fc.ib = im * std::sin(ph);
    if (std::hypot(a * fc.pa + mi * fc.ia, a * fc.pb + mi * fc.ib) >= 0.02) return fc;
  }
  fc.ia = fc.ib = 0;
  return fc;
}

template <typename Member>
struct GainsOfMember;
template <typename G, typename D>
struct GainsOfMember<std::optional<G> D::*> {
  using type = G;
};

// ---------------------------------------------------------------------------------------------
// What the three one-step paper-2 bindings do alike, in one place: built from the built-in
// design, they hold the exact coefficients (for the running-error budgets), the production's
// rounded Gains of their core `kCoreGains` (with the tests' perturbation of one coefficient), the
// reference spec and its constants (reference::paper2_constants); every case starts from its own
// stream and a flux and current drawn from it (generate_flux_and_current), and `sample` draws
// the rest and judges.
template <typename F, auto kCoreGains, Core kCore>
class Paper2OneStepBinding : public CoreBinding {
 public:
  using Gains = typename GainsOfMember<decltype(kCoreGains)>::type;

  Paper2OneStepBinding(int perturb, Paper2Perturbation which)
      : coef_(coefficients_of(paper2_deployment())),
        gains_(required(paper2_deployment().gains<F>().*kCoreGains, kCore)),
        spec_(read_block_control_spec<Ref>(parse_json_exact(kPaper2BlockControlSpec))),
        constants_(reference::paper2_constants(spec_.motor, spec_.T_s)) {
    if (which == Paper2Perturbation::kC1) gains_.c1 = nudge_ulps(gains_.c1, perturb);
    if constexpr (requires { gains_.inv_c1; }) {  // block control only
      if (which == Paper2Perturbation::kInvC1) gains_.inv_c1 = nudge_ulps(gains_.inv_c1, perturb);
    }
    if (which == Paper2Perturbation::kA) gains_.a = nudge_ulps(gains_.a, perturb);
  }
  std::string core() const override { return core_name(kCore); }
  std::string scalar() const override { return scalar_name<F>(); }
  bool enclosed() const override { return true; }
  const Gains& gains() const { return gains_; }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const final {
    CaseRng rng(seed, core(), index);
    const FluxAndCurrent fc = generate_flux_and_current(rng, coef_);
    return sample(rng, index, fc);
  }

 protected:
  /// Case `index` after its flux and current `fc`: the rest of its inputs drawn from `rng`, the
  /// production stepped and judged.
  virtual SampleVerdict sample(CaseRng& rng, std::uint64_t index, const FluxAndCurrent& fc) const = 0;

  Paper2Coefficients coef_;
  Gains gains_{};
  reference::BlockControlSpec<Ref> spec_;
  reference::Paper2Constants<Ref> constants_;
};

// ---------------------------------------------------------------------------------------------
template <typename F>
class BlockControlBinding final
    : public Paper2OneStepBinding<F, &DeployedGains<F>::block_control, Core::kBlockControl> {
 public:
  using Paper2OneStepBinding<F, &DeployedGains<F>::block_control, Core::kBlockControl>::Paper2OneStepBinding;

  const reference::BlockControlSpec<Ref>& spec() const { return this->spec_; }
  const reference::Paper2Constants<Ref>& constants() const { return this->constants_; }

  /// The one-step verdict of the production's output `out` at its exact inputs `in` with the
  /// current-magnitude observer state `im_hat` it held before the step, in the given mode.
  SampleVerdict judge(const production::BlockControlInput<F>& in, F im_hat, bool observer,
                      const production::BlockControlOutput<F>& out) const {
    const budget::BlockControlPoint point = to_point(in, im_hat);
    const auto ref = reference_step(point, observer);
    const auto ev = budget::block_control_budget<F>(this->coef_, observer, point);
    const Ref u0 = this->spec_.u0;
    const DecisionMargin decision{"saturated: ||u_eq|| - u0", ref.margin_saturation,
                                  ev.ueq_norm.e + Ref(gamma_n<F>(2)) * u0};
    const bool prod_sat = out.saturated;
    const bool ref_sat = ref.saturated;
    // The reference output of the branch the production took.
    const std::array<Ref, 2> u_branch =
        prod_sat ? std::array<Ref, 2>{u0 * ref.u_eq(0) / ref.u_eq_norm, u0 * ref.u_eq(1) / ref.u_eq_norm}
                 : std::array<Ref, 2>{ref.u_eq(0), ref.u_eq(1)};
    const std::array<Er<F>, 2>& u_ev = prod_sat ? ev.u_sat : ev.u_eq;
    std::vector<OutputCheck> checks = {
        budget_check<F>("u_alpha", out.u[0], u_branch[0], u_ev[0]),
        budget_check<F>("u_beta", out.u[1], u_branch[1], u_ev[1]),
        budget_check<F>("u_eq_alpha", out.u_eq[0], ref.u_eq(0), ev.u_eq[0]),
        budget_check<F>("u_eq_beta", out.u_eq[1], ref.u_eq(1), ev.u_eq[1]),
        budget_check<F>("S_alpha", out.S[0], ref.S(0), ev.S[0]),
        budget_check<F>("S_beta", out.S[1], ref.S(1), ev.S[1]),
        budget_check<F>("Im_hat_next", out.Im_hat_next, ref.Im_hat_next, ev.im_hat_next)};
    const bool status_ok = out.status == production::Status::kOk || out.status == production::Status::kSaturated;
    SampleVerdict v = verdict_of(checks, status_ok, decision.near_boundary(), prod_sat == ref_sat);
    v.claims = [in, im_hat, observer, checks, prod_sat, sens = decision.sensitivity, status = out.status] {
      return SampleClaims{kPaper2BlockControlSpec, {double(in.omega), double(in.psi_alpha), double(in.psi_beta),
          double(in.i_alpha), double(in.i_beta), double(in.TL), double(im_hat), double(in.omega_r[0]), double(in.omega_r[1]),
          double(in.omega_r[2]), double(in.psi_r[0]), double(in.psi_r[1]), double(in.psi_r[2]), observer ? 1.0 : 0.0},
          checks, {prod_sat, status == production::Status::kFluxTooSmall}, {sens, Ref(0)}};
    };
    v.detail = [in, im_hat, observer, checks, decision, prod_sat, ref_sat, status = out.status] {
      Json d = branch_detail(checks, "saturated", prod_sat, ref_sat, production::to_string(status));
      d.update(Json{{"mode", observer ? "observer" : "full_state"},
                    {"omega", reference::to_hex(in.omega)},
                    {"psi", hex_list<F>({in.psi_alpha, in.psi_beta})},
                    {"i", hex_list<F>({in.i_alpha, in.i_beta})},
                    {"TL", reference::to_hex(in.TL)},
                    {"Im_hat", reference::to_hex(im_hat)},
                    {"omega_r", hex_list<F>({in.omega_r[0], in.omega_r[1], in.omega_r[2]})},
                    {"psi_r", hex_list<F>({in.psi_r[0], in.psi_r[1], in.psi_r[2]})},
                    {"decision", decision.to_json()}});
      return d;
    };
    return v;
  }

 private:
  SampleVerdict sample(CaseRng& rng, std::uint64_t index, const FluxAndCurrent& fc) const override {
    const bool observer = index % 2 == 1;
    const bool target_boundary = (index / 2) % 4 == 3;  // a quarter of the cases: ||u_eq|| ~ u0
    const auto [pa, pb, ia, ib] = fc;
    production::BlockControlInput<F> in{};
    in.omega = static_cast<F>(rng.uniform(-170, 170));
    in.psi_alpha = static_cast<F>(pa), in.psi_beta = static_cast<F>(pb);
    in.i_alpha = static_cast<F>(ia), in.i_beta = static_cast<F>(ib);
    in.TL = static_cast<F>(rng.uniform(-1.5, 1.5));
    const double im = std::hypot(ia, ib), psi = pa * pa + pb * pb;
    const F im_hat = static_cast<F>(im * rng.uniform(0.9, 1.1));
    for (int j = 0; j < 3; ++j) {
      in.omega_r[j] = static_cast<F>(static_cast<double>(in.omega) + rng.uniform(-5, 5));
      in.psi_r[j] = static_cast<F>(psi * rng.uniform(0.9, 1.1));
    }
    if (target_boundary) aim_at_saturation_boundary(in, im_hat, observer, rng);

    production::BlockControlGains<F> g = this->gains_;
    g.mode = observer ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState;
    production::BlockControl<F> law(g, im_hat);
    return judge(in, im_hat, observer, law.step(in));
  }

  static budget::BlockControlPoint to_point(const production::BlockControlInput<F>& in, F im_hat) {
    budget::BlockControlPoint p;
    p.omega = Ref(in.omega), p.i_alpha = Ref(in.i_alpha), p.i_beta = Ref(in.i_beta);
    p.psi_alpha = Ref(in.psi_alpha), p.psi_beta = Ref(in.psi_beta), p.TL = Ref(in.TL), p.im_hat = Ref(im_hat);
    for (int j = 0; j < 3; ++j) p.omega_r[j] = Ref(in.omega_r[j]), p.psi_r[j] = Ref(in.psi_r[j]);
    return p;
  }

  reference::BlockControlStep<Ref> reference_step(const budget::BlockControlPoint& p, bool observer) const {
    reference::BlockControlSpec<Ref> spec = this->spec_;
    spec.mode = observer ? reference::BlockControlMode::kObserver : reference::BlockControlMode::kFullState;
    return reference_block_control_step(spec, this->constants_, p);
  }

  // u_eq is affine in omega_r[2] (it enters x2d_{k+1} linearly through vb0): u_eq(t) = A + t B
  // with t the shift of omega_r[2]. Solve |A + t B| = u0 for the root nearest 0 and move
  // omega_r[2] there (rounded to F, then 0..3 ulps off either way).
  void aim_at_saturation_boundary(production::BlockControlInput<F>& in, F im_hat, bool observer, CaseRng& rng) const {
    budget::BlockControlPoint p = to_point(in, im_hat);
    const auto s0 = reference_step(p, observer);
    p.omega_r[2] += 1;
    const auto s1 = reference_step(p, observer);
    const Ref ax = s0.u_eq(0), ay = s0.u_eq(1), bx = s1.u_eq(0) - ax, by = s1.u_eq(1) - ay;
    const Ref bb = bx * bx + by * by, ab = ax * bx + ay * by, aa = ax * ax + ay * ay;
    const Ref u0 = this->spec_.u0;
    const Ref disc = ab * ab - bb * (aa - u0 * u0);
    if (!(bb > 0) || disc < 0) return;
    const Ref root_a = (-ab + sqrt(disc)) / bb, root_b = (-ab - sqrt(disc)) / bb;
    const Ref t = abs(root_a) < abs(root_b) ? root_a : root_b;
    F wr2 = static_cast<F>(static_cast<double>(Ref(in.omega_r[2]) + t));
    const int off = static_cast<int>(rng.below(7)) - 3;
    in.omega_r[2] = nudge_ulps(wr2, off);
  }
};

// ---------------------------------------------------------------------------------------------
template <typename F>
class FluxLoadObserverBinding final
    : public Paper2OneStepBinding<F, &DeployedGains<F>::flux_load_observer, Core::kFluxLoadObserver> {
 public:
  using Paper2OneStepBinding<F, &DeployedGains<F>::flux_load_observer, Core::kFluxLoadObserver>::Paper2OneStepBinding;

  /// The one-step verdict of the production's next estimates `next` at its exact inputs
  /// (measurements omega, i and the estimates `est` before the step).
  SampleVerdict judge(F omega, F i_a, F i_b, const production::FluxLoadEstimate<F>& est,
                      const production::FluxLoadEstimate<F>& next) const {
    reference::AlphaBetaVec<Ref> i;
    i << Ref(i_a), Ref(i_b);
    reference::FluxLoadEstimate<Ref> e{Ref(est.omega_hat), Ref(est.TL_hat), {}};
    e.psi_hat << Ref(est.psi_hat_alpha), Ref(est.psi_hat_beta);
    const auto ref = reference::flux_load_observer_step(this->spec_, this->constants_, Ref(omega), i, e);
    const auto ev = budget::observer_budget<F>(this->coef_, Ref(omega), Ref(i_a), Ref(i_b), Ref(est.omega_hat),
                                               Ref(est.TL_hat), Ref(est.psi_hat_alpha), Ref(est.psi_hat_beta));
    std::vector<OutputCheck> checks = {
        budget_check<F>("omega_hat_next", next.omega_hat, ref.omega_hat, ev[0]),
        budget_check<F>("TL_hat_next", next.TL_hat, ref.TL_hat, ev[1]),
        budget_check<F>("psi_hat_alpha_next", next.psi_hat_alpha, ref.psi_hat(0), ev[2]),
        budget_check<F>("psi_hat_beta_next", next.psi_hat_beta, ref.psi_hat(1), ev[3])};
    SampleVerdict v = verdict_of(checks, /*status_ok=*/true, /*decision_near_boundary=*/false,
                                 /*same_branch=*/true);  // no discrete decision
    v.claims = [omega, i_a, i_b, est, checks] {
      return SampleClaims{kPaper2BlockControlSpec, {double(omega), double(i_a), double(i_b), double(est.omega_hat),
          double(est.TL_hat), double(est.psi_hat_alpha), double(est.psi_hat_beta)}, checks, {}, {}};
    };
    v.detail = [omega, i_a, i_b, est, checks] {
      return Json{{"omega", reference::to_hex(omega)},
                  {"i", hex_list<F>({i_a, i_b})},
                  {"omega_hat", reference::to_hex(est.omega_hat)},
                  {"TL_hat", reference::to_hex(est.TL_hat)},
                  {"psi_hat", hex_list<F>({est.psi_hat_alpha, est.psi_hat_beta})},
                  {"outputs", checks_json(checks)}};
    };
    return v;
  }

 private:
  SampleVerdict sample(CaseRng& rng, std::uint64_t /*index*/, const FluxAndCurrent& fc) const override {
    const auto [pa, pb, ia, ib] = fc;
    const F omega = static_cast<F>(rng.uniform(-170, 170));
    const F i_a = static_cast<F>(ia), i_b = static_cast<F>(ib);
    // Estimates near the state: speed within 10 rad/s, load in [-1.5, 1.5], flux as generated.
    const production::FluxLoadEstimate<F> est{static_cast<F>(static_cast<double>(omega) + rng.uniform(-10, 10)),
                                              static_cast<F>(rng.uniform(-1.5, 1.5)), static_cast<F>(pa),
                                              static_cast<F>(pb)};
    return judge(omega, i_a, i_b, est,
                 production::FluxLoadObserver<F>::advance(this->gains_, est, omega, i_a, i_b));
  }
};

// ---------------------------------------------------------------------------------------------
template <typename F>
class MotorDiscreteBinding final
    : public Paper2OneStepBinding<F, &DeployedGains<F>::motor_discrete, Core::kMotorDiscrete> {
 public:
  using Paper2OneStepBinding<F, &DeployedGains<F>::motor_discrete, Core::kMotorDiscrete>::Paper2OneStepBinding;

 private:
  SampleVerdict sample(CaseRng& rng, std::uint64_t /*index*/, const FluxAndCurrent& fc) const override {
    const auto [pa, pb, ia, ib] = fc;
    const production::MotorState<F> x{static_cast<F>(rng.uniform(-170, 170)), static_cast<F>(pa),
                                      static_cast<F>(pb),                      static_cast<F>(ia),
                                      static_cast<F>(ib),                      static_cast<F>(rng.uniform(-100, 100))};
    // Voltages inside the u0 = 330 V disc, load in [-1.5, 1.5] N m.
    const double ur = rng.uniform(0, 330), uph = rng.uniform(0, 2 * std::numbers::pi);
    const F ua = static_cast<F>(ur * std::cos(uph)), ub = static_cast<F>(ur * std::sin(uph));
    const F load = static_cast<F>(rng.uniform(-1.5, 1.5));
    const auto next = production::MotorDiscrete<F>::advance(this->gains_, x, ua, ub, load);
    const reference::MotorState2<Ref> xr{Ref(x.omega), Ref(x.psi_alpha), Ref(x.psi_beta),
                                         Ref(x.i_alpha), Ref(x.i_beta),   Ref(x.theta)};
    const auto ref = reference::paper2_discrete_step(this->spec_.motor, this->spec_.T_s, xr,
                                                     reference::Voltage2<Ref>{Ref(ua), Ref(ub)}, Ref(load));
    const auto ev = budget::motor_budget<F>(
        this->coef_, {xr.omega, xr.psi_alpha, xr.psi_beta, xr.i_alpha, xr.i_beta, xr.theta}, Ref(ua), Ref(ub), Ref(load));
    std::vector<OutputCheck> checks = {budget_check<F>("omega", next.omega, ref.omega, ev[0]),
                                       budget_check<F>("psi_alpha", next.psi_alpha, ref.psi_alpha, ev[1]),
                                       budget_check<F>("psi_beta", next.psi_beta, ref.psi_beta, ev[2]),
                                       budget_check<F>("i_alpha", next.i_alpha, ref.i_alpha, ev[3]),
                                       budget_check<F>("i_beta", next.i_beta, ref.i_beta, ev[4]),
                                       budget_check<F>("theta", next.theta, ref.theta, ev[5])};
    SampleVerdict v = verdict_of(checks, /*status_ok=*/true, /*decision_near_boundary=*/false,
                                 /*same_branch=*/true);  // no discrete decision
    v.claims = [x, ua, ub, load, checks] {
      return SampleClaims{kPaper2BlockControlSpec, {double(x.omega), double(x.psi_alpha), double(x.psi_beta),
          double(x.i_alpha), double(x.i_beta), double(x.theta), double(ua), double(ub), double(load)}, checks, {}, {}};
    };
    v.detail = [x, ua, ub, load, checks] {
      return Json{{"x", hex_list<F>({x.omega, x.psi_alpha, x.psi_beta, x.i_alpha, x.i_beta, x.theta})},
                  {"u", hex_list<F>({ua, ub})},
                  {"TL", reference::to_hex(load)},
                  {"outputs", checks_json(checks)}};
    };
    return v;
  }
};

// ---------------------------------------------------------------------------------------------
// Closed-loop trajectory comparison of the block control: core
// "closed_loop/block_control" (full-state mode: the controller reads the plant's Psi and T_L) and
// "closed_loop/block_control_observer" (observer mode: production BlockControl on the production
// FluxLoadObserver's estimates psi_hat_k, TL_hat_k, taken before the observer's own update).
//   plant: the paper-2 discrete model (reference::paper2_discrete_step, [P2 (4)]) at
//     Float128, driven by the production's u (exact F values) and the load of [P2 scenario]; its
//     rounding (~2^-113 relative per step) is far below anything judged here;
//   production loop: the controller (and observer) read the plant state rounded to F, and the
//     references omega_r = 70 sin(3t) rad/s, psi_r = 0.2 (1 - e^{-t/0.01}) Wb^2 at t_k, t_{k+1},
//     t_{k+2} rounded to F; at every step the one-step judgements above judge the production's
//     outputs at the production's exact inputs (the block control, and in observer mode also the
//     observer: the sample is the worse of the two);
//   reference loop: reference::block_control_step (and reference::flux_load_observer_step) at
//     Float128 on its own plant from the same initial state, with the exact references.
// Decisions that can differ: saturation ||u_eq|| > u0. Separation: max over omega, Psi, i of
// |x_production - x_reference| / scale with scales 100 rad/s, 0.5 Wb, 5 A (the scenario's orders
// of magnitude: |omega_r| <= 70, |Psi| -> 0.45, |i| a few A), so one number compares all
// components; theta is not fed back and is left out.
// Initial states: around the start of [P2 scenario] (omega = 0, Psi = (0.001, 0.001) Wb, i = 0, theta = 0,
// Im_hat = 0, observer omega_hat = TL_hat = 0, psi_hat = (0.001, 0.001) Wb): omega in [-5, 5]
// rad/s, |Psi| log-uniform in [0.001 sqrt 2, 0.1 sqrt 2] Wb at any angle, |i| <= 1 A. The horizon
// [0, 0.5 s] lies in the square wave's first half-period, T_L = -1.1 N m: the
// "Sensitivity" paragraph of [P2 scenario] finds the full-state loop free of the permanent-saturation trap there
// with tau_psi = 0.01 s from Psi(0) = (0.001, 0.001) Wb and from (0.1, 0.1) Wb (the trap needs
// T_L = +1.1 N m from t = 0, or a slower flux reference); `trajectories_saturated_at_end` counts
// any trajectory still saturated at the last step, so a trap would show, not hide.
constexpr std::uint64_t kPaper2ClosedLoopSteps = 500;  // 0.5 s at T = 1 ms

Ref speed_reference(const Ref& t) { return 70 * sin(3 * t); }
Ref flux_reference(const Ref& t) { return Ref("0.2") * (1 - exp(-t / Ref("0.01"))); }
Ref load_torque(const Ref& t) { return t - 2 * floor(t / 2) < 1 ? Ref("-1.1") : Ref("1.1"); }

// The observer-mode sample: the worse of the block control's and the observer's verdicts.
SampleVerdict worse_of(const SampleVerdict& control, const SampleVerdict& observer) {
  auto rank = [](Verdict x) { return x == Verdict::kMismatch ? 2 : (x == Verdict::kBoundary ? 1 : 0); };
  SampleVerdict v;
  v.verdict = rank(control.verdict) >= rank(observer.verdict) ? control.verdict : observer.verdict;
  v.max_error_ulps = std::max(control.max_error_ulps, observer.max_error_ulps);
  v.max_error_ratio = std::max(control.max_error_ratio, observer.max_error_ratio);
  v.detail = [c = control.detail, o = observer.detail] {
    return Json{{"block_control", c()}, {"flux_load_observer", o()}};
  };
  return v;
}

template <typename F>
class ClosedLoopBlockControlBinding final : public CoreBinding {
 public:
  ClosedLoopBlockControlBinding(bool observer_mode, int perturb, Paper2Perturbation which)
      : observer_(observer_mode), control_(perturb, which), estimator_(0, Paper2Perturbation::kNone) {
    spec_ = control_.spec();
    spec_.mode = observer_ ? reference::BlockControlMode::kObserver : reference::BlockControlMode::kFullState;
    gains_ = control_.gains();
    gains_.mode = observer_ ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState;
  }
  std::string core() const override {
    return observer_ ? "closed_loop/block_control_observer" : "closed_loop/block_control";
  }
  std::string scalar() const override { return scalar_name<F>(); }
  std::uint64_t samples_per_case() const override { return kPaper2ClosedLoopSteps; }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    const double rho = 0.001 * std::sqrt(2.0) * std::pow(100.0, rng.uniform(0, 1));
    const double th = rng.uniform(0, 2 * std::numbers::pi);
    const double im = rng.uniform(0, 1), ph = rng.uniform(0, 2 * std::numbers::pi);
    const std::array<F, 5> x0{static_cast<F>(rng.uniform(-5, 5)), static_cast<F>(rho * std::cos(th)),
                              static_cast<F>(rho * std::sin(th)), static_cast<F>(im * std::cos(ph)),
                              static_cast<F>(im * std::sin(ph))};
    reference::MotorState2<Ref> x_prod{Ref(x0[0]), Ref(x0[1]), Ref(x0[2]), Ref(x0[3]), Ref(x0[4]), Ref(0)};
    reference::MotorState2<Ref> x_ref = x_prod;
    TrajectoryJudge judge(hex_list<F>({x0[0], x0[1], x0[2], x0[3], x0[4]}));

    production::BlockControl<F> law(gains_);                   // Im_hat(0) = 0 ([P2 scenario])
    production::FluxLoadObserver<F> observer(estimator_.gains());  // initial estimates of [P2 scenario]
    const auto& e0 = production::FluxLoadObserver<F>::kPaperInitial;
    reference::FluxLoadEstimate<Ref> est_ref{Ref(e0.omega_hat), Ref(e0.TL_hat), {}};
    est_ref.psi_hat << Ref(e0.psi_hat_alpha), Ref(e0.psi_hat_beta);
    Ref im_hat_ref = 0;
    const reference::Paper2Constants<Ref>& constants = control_.constants();
    const Ref T = spec_.T_s;
    std::uint64_t sat_prod = 0, sat_ref = 0;
    bool ref_saturated_last = false;
    for (std::uint64_t k = 0; k < kPaper2ClosedLoopSteps; ++k) {
      std::array<Ref, 3> wr, pr;
      for (std::uint64_t j = 0; j < 3; ++j) {
        const Ref t = Ref(k + j) * T;
        wr[j] = speed_reference(t);
        pr[j] = flux_reference(t);
      }
      const Ref TL = load_torque(Ref(k) * T);

      // Production loop.
      const F w = static_cast<F>(x_prod.omega), ia = static_cast<F>(x_prod.i_alpha), ib = static_cast<F>(x_prod.i_beta);
      const production::FluxLoadEstimate<F> est = observer.estimate();
      production::BlockControlInput<F> in{};
      in.omega = w, in.i_alpha = ia, in.i_beta = ib;
      if (observer_) {
        in.psi_alpha = est.psi_hat_alpha, in.psi_beta = est.psi_hat_beta, in.TL = est.TL_hat;
      } else {
        in.psi_alpha = static_cast<F>(x_prod.psi_alpha), in.psi_beta = static_cast<F>(x_prod.psi_beta);
        in.TL = static_cast<F>(TL);
      }
      for (std::size_t j = 0; j < 3; ++j) in.omega_r[j] = static_cast<F>(wr[j]), in.psi_r[j] = static_cast<F>(pr[j]);
      const F im_hat = law.im_hat();
      const auto out = law.step(in);
      SampleVerdict v = control_.judge(in, im_hat, observer_, out);
      if (observer_) v = worse_of(v, estimator_.judge(w, ia, ib, est, observer.step(w, ia, ib).next));
      judge.sample(k, v);

      // Reference loop.
      reference::BlockControlInput<Ref> rin;
      rin.omega = x_ref.omega;
      rin.i << x_ref.i_alpha, x_ref.i_beta;
      if (observer_) {
        rin.psi = est_ref.psi_hat;
        rin.TL = est_ref.TL_hat;
      } else {
        rin.psi << x_ref.psi_alpha, x_ref.psi_beta;
        rin.TL = TL;
      }
      rin.Im_hat = im_hat_ref;
      const auto r = reference::block_control_step(spec_, constants, rin, reference::BlockControlRefs<Ref>{wr, pr});
      im_hat_ref = r.Im_hat_next;
      if (observer_) est_ref = reference::flux_load_observer_step(spec_, constants, x_ref.omega, rin.i, est_ref);

      const Ref gap = std::max({abs(x_prod.omega - x_ref.omega) / 100, abs(x_prod.psi_alpha - x_ref.psi_alpha) / Ref("0.5"),
                                abs(x_prod.psi_beta - x_ref.psi_beta) / Ref("0.5"),
                                abs(x_prod.i_alpha - x_ref.i_alpha) / 5, abs(x_prod.i_beta - x_ref.i_beta) / 5});
      judge.separation(k, static_cast<double>(gap), out.saturated != r.saturated);
      sat_prod += out.saturated ? 1 : 0;
      sat_ref += r.saturated ? 1 : 0;
      ref_saturated_last = r.saturated;

      x_prod = reference::paper2_discrete_step(spec_.motor, T, x_prod, reference::Voltage2<Ref>{Ref(out.u[0]), Ref(out.u[1])}, TL);
      x_ref = reference::paper2_discrete_step(spec_.motor, T, x_ref, reference::Voltage2<Ref>{r.u(0), r.u(1)}, TL);
    }
    SampleVerdict v = judge.verdict();
    v.counts["steps_saturated_production"] = sat_prod;
    v.counts["steps_saturated_reference"] = sat_ref;
    v.counts["trajectories_saturated_at_end"] = ref_saturated_last ? 1 : 0;
    // Tracking at the horizon's end (t = 0.5 s), reference loop: shows the loop has converged.
    const Ref t_end = Ref(kPaper2ClosedLoopSteps) * T;
    v.maxima["final_abs_speed_error_rad_s"] = static_cast<double>(abs(x_ref.omega - speed_reference(t_end)));
    v.maxima["final_abs_flux_error_wb2"] = static_cast<double>(
        abs(x_ref.psi_alpha * x_ref.psi_alpha + x_ref.psi_beta * x_ref.psi_beta - flux_reference(t_end)));
    return v;
  }

 private:
  bool observer_;
  BlockControlBinding<F> control_;
  FluxLoadObserverBinding<F> estimator_;
  reference::BlockControlSpec<Ref> spec_;
  production::BlockControlGains<F> gains_{};
};

}  // namespace

reference::BlockControlStep<Ref> reference_block_control_step(const reference::BlockControlSpec<Ref>& spec,
                                                              const reference::Paper2Constants<Ref>& constants,
                                                              const budget::BlockControlPoint& p) {
  reference::BlockControlInput<Ref> x;
  x.omega = p.omega;
  x.psi << p.psi_alpha, p.psi_beta;
  x.i << p.i_alpha, p.i_beta;
  x.TL = p.TL;
  x.Im_hat = p.im_hat;
  return reference::block_control_step(spec, constants, x, reference::BlockControlRefs<Ref>{p.omega_r, p.psi_r});
}

budget::Paper2Coefficients paper2_coefficients(const Json& spec) {
  reference::ScopedDigits digits(50);
  return coefficients_of(deploy(spec, ""));
}

const budget::Paper2Coefficients& paper2_reference_coefficients() {
  static const budget::Paper2Coefficients k = coefficients_of(paper2_deployment());
  return k;
}

std::unique_ptr<CoreBinding> make_block_control_binding(bool single, int perturb, Paper2Perturbation which) {
  if (single) return std::make_unique<BlockControlBinding<float>>(perturb, which);
  return std::make_unique<BlockControlBinding<double>>(perturb, which);
}

std::unique_ptr<CoreBinding> make_flux_load_observer_binding(bool single, int perturb, Paper2Perturbation which) {
  if (single) return std::make_unique<FluxLoadObserverBinding<float>>(perturb, which);
  return std::make_unique<FluxLoadObserverBinding<double>>(perturb, which);
}

std::unique_ptr<CoreBinding> make_motor_discrete_binding(bool single, int perturb, Paper2Perturbation which) {
  if (single) return std::make_unique<MotorDiscreteBinding<float>>(perturb, which);
  return std::make_unique<MotorDiscreteBinding<double>>(perturb, which);
}

std::unique_ptr<CoreBinding> make_closed_loop_block_control_binding(bool observer_mode, bool single, int perturb,
                                                                    Paper2Perturbation which) {
  if (single) return std::make_unique<ClosedLoopBlockControlBinding<float>>(observer_mode, perturb, which);
  return std::make_unique<ClosedLoopBlockControlBinding<double>>(observer_mode, perturb, which);
}

void add_paper2_bindings(std::vector<std::unique_ptr<CoreBinding>>& bindings) {
  for (bool single : {true, false}) bindings.push_back(make_block_control_binding(single));
  for (bool single : {true, false}) bindings.push_back(make_flux_load_observer_binding(single));
  for (bool single : {true, false}) bindings.push_back(make_motor_discrete_binding(single));
  for (bool observer : {false, true}) {
    for (bool single : {true, false}) bindings.push_back(make_closed_loop_block_control_binding(observer, single));
  }
}

}  // namespace imsmc::oracle
