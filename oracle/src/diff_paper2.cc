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
#include "imsmc/oracle/diff_paper2.hpp"

#include <cmath>
#include <numbers>

#include "imsmc/oracle/compare.hpp"
#include "imsmc/oracle/deployment.hpp"
#include "imsmc/oracle/paper_specs.hpp"
#include "imsmc/oracle/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/observers.hpp"

namespace imsmc::oracle {
namespace {

using budget::Er;
using budget::Paper2Coefficients;

constexpr const char* kBudgetBasis = "paper2_budget running error of the production sequence + 2^-50 E + 2^-100(1+|y|)";

std::vector<GainsRecord> paper2_records() {
  reference::ScopedDigits digits(50);
  return deployment_records(parse_json_exact(kPaper2BlockControlSpec), "");
}

Ref exact_of(const GainsRecord& r, const char* name) { return reference::from_rational<Ref>(r.field(name).exact.at(0)); }

Paper2Coefficients coefficients_of(const std::vector<GainsRecord>& rec) {
  const GainsRecord &b = rec.at(0), &o = rec.at(1), &m = rec.at(2);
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
F nudge(F x, int k) {
  for (int i = 0; i < k; ++i) x = std::nextafter(x, std::numeric_limits<F>::infinity());
  for (int i = 0; i > k; --i) x = std::nextafter(x, -std::numeric_limits<F>::infinity());
  return x;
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

Json checks_json(const std::vector<OutputCheck>& checks) {
  Json outputs = Json::object();
  for (const OutputCheck& c : checks) outputs[c.name] = c.to_json();
  return outputs;
}

template <typename F>
Json hex_list(std::initializer_list<F> values) {
  Json a = Json::array();
  for (F v : values) a.push_back(reference::to_hex(v));
  return a;
}

// A current of magnitude up to 8 A with |a Psi + m_i i| >= 0.02 Wb (the predicted flux stays
// far from the kFluxTooSmall threshold 1e-10 Wb^2 and from the reference's singular_flux).
void generate_flux_and_current(CaseRng& rng, const Paper2Coefficients& k, double& pa, double& pb,
                               double& ia, double& ib) {
  const double rho = rng.uniform(0.05, 0.7), th = rng.uniform(0, 2 * std::numbers::pi);
  pa = rho * std::cos(th), pb = rho * std::sin(th);
  const double a = static_cast<double>(k.a), mi = static_cast<double>(k.m_i);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const double im = rng.uniform(0, 8), ph = rng.uniform(0, 2 * std::numbers::pi);
    ia = im * std::cos(ph), ib = im * std::sin(ph);
    if (std::hypot(a * pa + mi * ia, a * pb + mi * ib) >= 0.02) return;
  }
  ia = ib = 0;
}

// ---------------------------------------------------------------------------------------------
template <typename F>
class BlockControlBinding final : public CoreBinding {
 public:
  BlockControlBinding(int perturb, Paper2Perturbation which) {
    const auto records = paper2_records();
    coef_ = coefficients_of(records);
    gains_ = block_control_gains<F>(records[0]);
    if (which == Paper2Perturbation::kC1) gains_.c1 = nudge(gains_.c1, perturb);
    if (which == Paper2Perturbation::kInvC1) gains_.inv_c1 = nudge(gains_.inv_c1, perturb);
    if (which == Paper2Perturbation::kA) gains_.a = nudge(gains_.a, perturb);
    spec_ = read_block_control_spec<Ref>(parse_json_exact(kPaper2BlockControlSpec));
    constants_ = reference::paper2_constants(spec_.motor, spec_.T_s);
  }
  std::string core() const override { return "block_control"; }
  std::string scalar() const override { return scalar_name<F>(); }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    const bool observer = index % 2 == 1;
    const bool target_boundary = (index / 2) % 4 == 3;  // a quarter of the cases: ||u_eq|| ~ u0
    double pa, pb, ia, ib;
    generate_flux_and_current(rng, coef_, pa, pb, ia, ib);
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

    production::BlockControlGains<F> g = gains_;
    g.mode = observer ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState;
    production::BlockControl<F> law(g, im_hat);
    const auto out = law.step(in);

    const budget::BlockControlPoint point = to_point(in, im_hat);
    const auto ref = reference_step(point, observer);
    const auto ev = budget::block_control_budget<F>(coef_, observer, point);
    const Ref u0 = spec_.u0;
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
    SampleVerdict v;
    bool ok = out.status == production::Status::kOk || out.status == production::Status::kSaturated;
    for (const OutputCheck& c : checks) ok = ok && c.ok;
    take_worst(v, checks);
    if (!ok) {
      v.verdict = Verdict::kMismatch;
    } else if (decision.near_boundary()) {
      v.verdict = Verdict::kBoundary;
    } else {
      v.verdict = prod_sat == ref_sat ? Verdict::kMatch : Verdict::kMismatch;
    }
    v.detail = [in, im_hat, observer, checks, decision, prod_sat, ref_sat, status = out.status] {
      return Json{{"mode", observer ? "observer" : "full_state"},
                  {"omega", reference::to_hex(in.omega)},
                  {"psi", hex_list<F>({in.psi_alpha, in.psi_beta})},
                  {"i", hex_list<F>({in.i_alpha, in.i_beta})},
                  {"TL", reference::to_hex(in.TL)},
                  {"Im_hat", reference::to_hex(im_hat)},
                  {"omega_r", hex_list<F>({in.omega_r[0], in.omega_r[1], in.omega_r[2]})},
                  {"psi_r", hex_list<F>({in.psi_r[0], in.psi_r[1], in.psi_r[2]})},
                  {"outputs", checks_json(checks)},
                  {"decision", decision.to_json()},
                  {"production_saturated", prod_sat},
                  {"reference_saturated", ref_sat},
                  {"status", production::to_string(status)}};
    };
    return v;
  }

 private:
  static budget::BlockControlPoint to_point(const production::BlockControlInput<F>& in, F im_hat) {
    budget::BlockControlPoint p;
    p.omega = Ref(in.omega), p.i_alpha = Ref(in.i_alpha), p.i_beta = Ref(in.i_beta);
    p.psi_alpha = Ref(in.psi_alpha), p.psi_beta = Ref(in.psi_beta), p.TL = Ref(in.TL), p.im_hat = Ref(im_hat);
    for (int j = 0; j < 3; ++j) p.omega_r[j] = Ref(in.omega_r[j]), p.psi_r[j] = Ref(in.psi_r[j]);
    return p;
  }

  reference::BlockControlStep<Ref> reference_step(const budget::BlockControlPoint& p, bool observer) const {
    reference::BlockControlSpec<Ref> spec = spec_;
    spec.mode = observer ? reference::BlockControlMode::kObserver : reference::BlockControlMode::kFullState;
    reference::BlockControlInput<Ref> x;
    x.omega = p.omega;
    x.psi << p.psi_alpha, p.psi_beta;
    x.i << p.i_alpha, p.i_beta;
    x.TL = p.TL;
    x.Im_hat = p.im_hat;
    reference::BlockControlRefs<Ref> r{p.omega_r, p.psi_r};
    return reference::block_control_step(spec, constants_, x, r);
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
    const Ref u0 = spec_.u0;
    const Ref disc = ab * ab - bb * (aa - u0 * u0);
    if (!(bb > 0) || disc < 0) return;
    const Ref root_a = (-ab + sqrt(disc)) / bb, root_b = (-ab - sqrt(disc)) / bb;
    const Ref t = abs(root_a) < abs(root_b) ? root_a : root_b;
    F wr2 = static_cast<F>(static_cast<double>(Ref(in.omega_r[2]) + t));
    const int off = static_cast<int>(rng.below(7)) - 3;
    in.omega_r[2] = nudge(wr2, off);
  }

  Paper2Coefficients coef_;
  production::BlockControlGains<F> gains_{};
  reference::BlockControlSpec<Ref> spec_;
  reference::Paper2Constants<Ref> constants_;
};

// ---------------------------------------------------------------------------------------------
template <typename F>
class FluxLoadObserverBinding final : public CoreBinding {
 public:
  FluxLoadObserverBinding(int perturb, Paper2Perturbation which) {
    const auto records = paper2_records();
    coef_ = coefficients_of(records);
    gains_ = flux_load_observer_gains<F>(records[1]);
    if (which == Paper2Perturbation::kC1) gains_.c1 = nudge(gains_.c1, perturb);
    if (which == Paper2Perturbation::kA) gains_.a = nudge(gains_.a, perturb);
    spec_ = read_block_control_spec<Ref>(parse_json_exact(kPaper2BlockControlSpec));
    constants_ = reference::paper2_constants(spec_.motor, spec_.T_s);
  }
  std::string core() const override { return "flux_load_observer"; }
  std::string scalar() const override { return scalar_name<F>(); }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    double pa, pb, ia, ib;
    generate_flux_and_current(rng, coef_, pa, pb, ia, ib);
    const F omega = static_cast<F>(rng.uniform(-170, 170));
    const F i_a = static_cast<F>(ia), i_b = static_cast<F>(ib);
    // Estimates near the state: speed within 10 rad/s, load in [-1.5, 1.5], flux as generated.
    const production::FluxLoadEstimate<F> est{static_cast<F>(static_cast<double>(omega) + rng.uniform(-10, 10)),
                                              static_cast<F>(rng.uniform(-1.5, 1.5)), static_cast<F>(pa),
                                              static_cast<F>(pb)};
    const auto next = production::FluxLoadObserver<F>::advance(gains_, est, omega, i_a, i_b);
    reference::AlphaBetaVec<Ref> i;
    i << Ref(i_a), Ref(i_b);
    reference::FluxLoadEstimate<Ref> e{Ref(est.omega_hat), Ref(est.TL_hat), {}};
    e.psi_hat << Ref(est.psi_hat_alpha), Ref(est.psi_hat_beta);
    const auto ref = reference::flux_load_observer_step(spec_, constants_, Ref(omega), i, e);
    const auto ev = budget::observer_budget<F>(coef_, Ref(omega), Ref(i_a), Ref(i_b), Ref(est.omega_hat),
                                               Ref(est.TL_hat), Ref(est.psi_hat_alpha), Ref(est.psi_hat_beta));
    std::vector<OutputCheck> checks = {
        budget_check<F>("omega_hat_next", next.omega_hat, ref.omega_hat, ev[0]),
        budget_check<F>("TL_hat_next", next.TL_hat, ref.TL_hat, ev[1]),
        budget_check<F>("psi_hat_alpha_next", next.psi_hat_alpha, ref.psi_hat(0), ev[2]),
        budget_check<F>("psi_hat_beta_next", next.psi_hat_beta, ref.psi_hat(1), ev[3])};
    SampleVerdict v;
    bool ok = true;
    for (const OutputCheck& c : checks) ok = ok && c.ok;
    take_worst(v, checks);
    v.verdict = ok ? Verdict::kMatch : Verdict::kMismatch;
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
  Paper2Coefficients coef_;
  production::FluxLoadObserverGains<F> gains_{};
  reference::BlockControlSpec<Ref> spec_;
  reference::Paper2Constants<Ref> constants_;
};

// ---------------------------------------------------------------------------------------------
template <typename F>
class MotorDiscreteBinding final : public CoreBinding {
 public:
  MotorDiscreteBinding(int perturb, Paper2Perturbation which) {
    const auto records = paper2_records();
    coef_ = coefficients_of(records);
    gains_ = motor_discrete_gains<F>(records[2]);
    if (which == Paper2Perturbation::kC1) gains_.c1 = nudge(gains_.c1, perturb);
    if (which == Paper2Perturbation::kA) gains_.a = nudge(gains_.a, perturb);
    spec_ = read_block_control_spec<Ref>(parse_json_exact(kPaper2BlockControlSpec));
  }
  std::string core() const override { return "motor_discrete"; }
  std::string scalar() const override { return scalar_name<F>(); }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    double pa, pb, ia, ib;
    generate_flux_and_current(rng, coef_, pa, pb, ia, ib);
    const production::MotorState<F> x{static_cast<F>(rng.uniform(-170, 170)), static_cast<F>(pa),
                                      static_cast<F>(pb),                      static_cast<F>(ia),
                                      static_cast<F>(ib),                      static_cast<F>(rng.uniform(-100, 100))};
    // Voltages inside the u0 = 330 V disc, load in [-1.5, 1.5] N m.
    const double ur = rng.uniform(0, 330), uph = rng.uniform(0, 2 * std::numbers::pi);
    const F ua = static_cast<F>(ur * std::cos(uph)), ub = static_cast<F>(ur * std::sin(uph));
    const F load = static_cast<F>(rng.uniform(-1.5, 1.5));
    const auto next = production::MotorDiscrete<F>::advance(gains_, x, ua, ub, load);
    const reference::MotorState2<Ref> xr{Ref(x.omega), Ref(x.psi_alpha), Ref(x.psi_beta),
                                         Ref(x.i_alpha), Ref(x.i_beta),   Ref(x.theta)};
    const auto ref = reference::paper2_discrete_step(spec_.motor, spec_.T_s, xr, reference::Voltage2<Ref>{Ref(ua), Ref(ub)},
                                                     Ref(load));
    const auto ev = budget::motor_budget<F>(coef_, {xr.omega, xr.psi_alpha, xr.psi_beta, xr.i_alpha, xr.i_beta, xr.theta},
                                            Ref(ua), Ref(ub), Ref(load));
    std::vector<OutputCheck> checks = {budget_check<F>("omega", next.omega, ref.omega, ev[0]),
                                       budget_check<F>("psi_alpha", next.psi_alpha, ref.psi_alpha, ev[1]),
                                       budget_check<F>("psi_beta", next.psi_beta, ref.psi_beta, ev[2]),
                                       budget_check<F>("i_alpha", next.i_alpha, ref.i_alpha, ev[3]),
                                       budget_check<F>("i_beta", next.i_beta, ref.i_beta, ev[4]),
                                       budget_check<F>("theta", next.theta, ref.theta, ev[5])};
    SampleVerdict v;
    bool ok = true;
    for (const OutputCheck& c : checks) ok = ok && c.ok;
    take_worst(v, checks);
    v.verdict = ok ? Verdict::kMatch : Verdict::kMismatch;
    v.detail = [x, ua, ub, load, checks] {
      return Json{{"x", hex_list<F>({x.omega, x.psi_alpha, x.psi_beta, x.i_alpha, x.i_beta, x.theta})},
                  {"u", hex_list<F>({ua, ub})},
                  {"TL", reference::to_hex(load)},
                  {"outputs", checks_json(checks)}};
    };
    return v;
  }

 private:
  Paper2Coefficients coef_;
  production::MotorDiscreteGains<F> gains_{};
  reference::BlockControlSpec<Ref> spec_;
};

}  // namespace

budget::Paper2Coefficients paper2_coefficients(const Json& spec) {
  reference::ScopedDigits digits(50);
  return coefficients_of(deployment_records(spec, ""));
}

const budget::Paper2Coefficients& paper2_reference_coefficients() {
  static const budget::Paper2Coefficients k = coefficients_of(paper2_records());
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

void add_paper2_bindings(std::vector<std::unique_ptr<CoreBinding>>& bindings) {
  for (bool single : {true, false}) bindings.push_back(make_block_control_binding(single));
  for (bool single : {true, false}) bindings.push_back(make_flux_load_observer_binding(single));
  for (bool single : {true, false}) bindings.push_back(make_motor_discrete_binding(single));
}

}  // namespace imsmc::oracle
