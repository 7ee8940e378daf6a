// Differential bindings of the PR-sector laws (paper 1): production PrSectorDiscrete /
// PrSectorContinuous at float and double against the reference at Float128, with the
// production's own (rounded) deployment gains and the reference's high-precision design.
//
// Tolerances (u = unit roundoff of F, gamma_n = n u/(1 - n u); N = 2; the reference's own error,
// below 2^-100 of the term sizes at Float128, is added explicitly as `ref`):
//   s      : gamma_{N+1} sum_i |S_i x_i|              (N-term dot product; +1 for the rounded S)
//   delta  : e_d = min(e2/delta, sqrt(e2)) + u (delta + that), e2 = gamma_{N+2} |x|^T |Delta| |x|
//            (packed quadratic form with rounded Delta; |sqrt a' - sqrt a| <= |a'-a|/sqrt a, <= sqrt|a'-a|)
//   u (discrete, active)  : gamma_{N+2} sum|F_i x_i| + kappa e_d + gamma_3 kappa delta
//            (F = (S_d Gamma)^-1 S_d Phi and kappa = Kd/|S_d Gamma| rounded once each)
//   u (continuous, sigma=1): gamma_{N+1} sum|G_i x_i|, G = (S A + K S)/SB rounded once
//   u (inactive branch)   : exactly 0
// Decision margins: |s| - delta with sensitivity e_s + e_d; |s| - alpha delta (continuous) with
// e_s + alpha e_d + gamma_2 alpha delta. A margin within its sensitivity makes the sample a
// `boundary` sample: the production may take either branch; its output is then checked against
// the reference output of the branch it took.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "diff/fault_injection.hpp"
#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/diff/diff.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

constexpr std::size_t kN = 2;

// Angles theta in [0, pi) where |S v| = sqrt(v^T Delta v), v = (cos, sin): the sector's edges.
std::vector<double> sector_edges(const double S[2], const double D[2][2], double alpha) {
  auto f = [&](double t) {
    const double c = std::cos(t), s = std::sin(t);
    const double q = D[0][0] * c * c + 2 * D[0][1] * c * s + D[1][1] * s * s;
    return std::fabs(S[0] * c + S[1] * s) - alpha * std::sqrt(q);
  };
  std::vector<double> edges;
  const int steps = 4096;
  for (int k = 0; k < steps; ++k) {
    double a = std::numbers::pi * k / steps, b = std::numbers::pi * (k + 1) / steps;
    if ((f(a) < 0) == (f(b) < 0)) continue;
    for (int it = 0; it < 80; ++it) {
      const double m = 0.5 * (a + b);
      ((f(m) < 0) == (f(a) < 0) ? a : b) = m;
    }
    edges.push_back(0.5 * (a + b));
  }
  return edges;
}

// The sector of a design in double, for drawing states: S, Delta and the edges |S v| = a sqrt(v^T
// Delta v) for each scale a the law decides on (1, and alpha for the continuous law's inner sector).
struct SectorGeometry {
  double S[2], D[2][2];
  std::vector<double> edges;
};

SectorGeometry sector_geometry(const reference::RowVec<Ref>& S, const reference::Mat<Ref>& Delta,
                               std::initializer_list<double> scales) {
  SectorGeometry g;
  for (int i = 0; i < 2; ++i) {
    g.S[i] = static_cast<double>(S(i));
    for (int j = 0; j < 2; ++j) g.D[i][j] = static_cast<double>(Delta(i, j));
  }
  for (double a : scales) {
    for (double e : sector_edges(g.S, g.D, a)) g.edges.push_back(e);
  }
  return g;
}

// A state of case `index`: a third inside the sector, a third outside, a third within a tiny
// angle of an edge (exactly on it, or 2^-20 .. 2^-60 rad away), radius log-uniform in [1e-3, 1e3].
template <typename F>
std::array<F, kN> generate_state(CaseRng& rng, std::uint64_t index, const SectorGeometry& g, double edge_scale) {
  const std::vector<double>& edges = g.edges;
  const auto& S = g.S;
  const auto& D = g.D;
  double theta = 0;
  const int region = static_cast<int>(index % 3);
  if (region == 2 && !edges.empty()) {
    theta = edges[rng.below(edges.size())] + (rng.below(2) ? std::numbers::pi : 0.0);
    const std::uint64_t k = rng.below(5);
    if (k > 0) theta += (rng.below(2) ? 1 : -1) * std::ldexp(rng.uniform(0.5, 1.0), -20 - 10 * static_cast<int>(k - 1));
  } else {
    for (int attempt = 0; attempt < 64; ++attempt) {
      theta = rng.uniform(0, 2 * std::numbers::pi);
      const double c = std::cos(theta), s = std::sin(theta);
      const double q = D[0][0] * c * c + 2 * D[0][1] * c * s + D[1][1] * s * s;
      const double m = std::fabs(S[0] * c + S[1] * s) - edge_scale * std::sqrt(q);
      if ((region == 0 && m < -1e-3 * std::sqrt(q)) || (region == 1 && m > 1e-3 * std::sqrt(q))) break;
    }
  }
  const double r = std::pow(10.0, rng.uniform(-3, 3));
  return {static_cast<F>(r * std::cos(theta)), static_cast<F>(r * std::sin(theta))};
}

template <typename F>
Json hex_state(const std::array<F, kN>& x) {
  return Json::array({reference::to_hex(x[0]), reference::to_hex(x[1])});
}

// Bounds shared by both laws; see the file comment.
template <typename F>
struct SectorBounds {
  Ref e_s, e_d, ref;
};

template <typename F>
SectorBounds<F> sector_bounds(const reference::RowVec<Ref>& S, const reference::Mat<Ref>& Delta,
                              const reference::Vec<Ref>& x, const Ref& delta) {
  const Ref u = Ref(unit_roundoff_of<F>());
  Ref s_terms = 0, quad = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    s_terms += abs(S(i) * x(i));
    for (Eigen::Index j = 0; j < x.size(); ++j) quad += abs(x(i) * Delta(i, j) * x(j));
  }
  const Ref e2 = Ref(gamma_n<F>(kN + 2)) * quad;
  const Ref lin = delta > 0 ? Ref(e2 / delta) : Ref(sqrt(e2));
  const Ref sq = sqrt(e2);
  const Ref e_root = lin < sq ? lin : sq;
  SectorBounds<F> b;
  b.e_s = Ref(gamma_n<F>(kN + 1)) * s_terms;
  b.e_d = e_root + u * (delta + e_root);
  b.ref = ldexp(Ref(1), -100) * (s_terms + sqrt(quad));
  return b;
}

template <typename F>
class DiscreteSectorBinding final : public CoreBinding {
 public:
  explicit DiscreteSectorBinding(int perturb = 0) {
    gains_ = required(paper_deployment(kPaper1DiscreteSpec).gains<F>().pr_sector_discrete, Core::kPrSectorDiscrete);
    for (std::size_t i = 0; i < kN; ++i) {
      gains_.S_d[i] = nudge_ulps(gains_.S_d[i], perturb);
      gains_.F[i] = nudge_ulps(gains_.F[i], perturb);
    }
    gains_.kd_over_abs_sg = nudge_ulps(gains_.kd_over_abs_sg, perturb);
    design_ = reference::design_discrete_sector(
        read_discrete_sector_spec<Ref>(parse_json_exact(kPaper1DiscreteSpec)));
    F_exact_ = design_.S * design_.Phi / design_.SGamma;
    kappa_ = design_.spec.Kd / abs(design_.SGamma);
    geometry_ = sector_geometry(design_.S, design_.Delta, {1.0});
  }
  std::string core() const override { return "pr_sector_discrete"; }
  std::string scalar() const override { return std::is_same_v<F, float> ? "float" : "double"; }
  bool enclosed() const override { return true; }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    const std::array<F, kN> x = generate_state<F>(rng, index, geometry_, 1.0);
    production::PrSectorDiscrete<F, kN> law(gains_);
    return judge(x, law.step(x));
  }

  using Law = production::PrSectorDiscrete<F, kN>;
  const production::PrSectorDiscreteGains<F, kN>& gains() const { return gains_; }
  const reference::Mat<Ref>& Phi() const { return design_.Phi; }
  const reference::Mat<Ref>& Gamma() const { return design_.Gamma; }
  const reference::DiscreteSectorDesign<Ref>& design() const { return design_; }

  /// The one-step verdict of the production's output `out` at its exact input x.
  SampleVerdict judge(const std::array<F, kN>& x, const typename Law::Output& out) const {
    reference::Vec<Ref> xr(2);
    xr << Ref(x[0]), Ref(x[1]);
    const auto ref = reference::pr_sector_discrete_step(design_, xr);
    const SectorBounds<F> b = sector_bounds<F>(design_.S, design_.Delta, xr, ref.delta);
    const DecisionMargin decision{"in_sector: |s| - delta", ref.margin_sector, b.e_s + b.e_d};

    // The reference output of the branch the production took (both are reported at a boundary).
    const bool prod_active = out.active;
    const bool ref_active = ref.sigma == 1;
    Ref u_branch = 0, u_tol = b.ref;
    const char* u_basis = "inactive branch: exactly 0";
    if (prod_active) {
      const Ref sgn = ref.s > 0 ? Ref(1) : Ref(-1);
      u_branch = -((F_exact_ * xr).value() + kappa_ * sgn * ref.delta);
      Ref f_terms = 0;
      for (int i = 0; i < 2; ++i) f_terms += abs(F_exact_(i) * xr(i));
      u_tol += Ref(gamma_n<F>(kN + 2)) * f_terms + kappa_ * b.e_d + Ref(gamma_n<F>(3)) * kappa_ * ref.delta;
      u_basis = "gamma_4 sum|F_i x_i| + kappa e_d + gamma_3 kappa delta";
    }
    std::vector<OutputCheck> checks = {
        check_output<F>("s", out.s, ref.s, b.e_s + b.ref, "gamma_3 sum|S_i x_i|"),
        check_output<F>("delta", out.delta, ref.delta, b.e_d + b.ref, "sqrt bound of gamma_4 |x|^T|Delta||x|"),
        check_output<F>("u", out.u, u_branch, u_tol, u_basis)};
    SampleVerdict v = verdict_of(checks, out.status == production::Status::kOk, decision.near_boundary(),
                                 prod_active == ref_active);
    v.claims = [x, checks, in_sector = out.in_sector, sens = decision.sensitivity] {
      return SampleClaims{kPaper1DiscreteSpec, {double(x[0]), double(x[1])}, checks, {in_sector}, {sens}};
    };
    v.detail = [x, checks, decision, prod_active, ref_active, status = out.status] {
      Json d = branch_detail(checks, "active", prod_active, ref_active, production::to_string(status));
      d["x"] = hex_state(x), d["decision"] = decision.to_json();
      return d;
    };
    return v;
  }

 private:
  production::PrSectorDiscreteGains<F, kN> gains_{};
  reference::DiscreteSectorDesign<Ref> design_;
  SectorGeometry geometry_;
  reference::RowVec<Ref> F_exact_;
  Ref kappa_;
};

template <typename F>
class ContinuousSectorBinding final : public CoreBinding {
 public:
  explicit ContinuousSectorBinding(int perturb = 0) {
    gains_ = required(paper_deployment(kPaper1ContinuousCertifiedSpec).gains<F>().pr_sector_continuous,
                      Core::kPrSectorContinuous);
    for (std::size_t i = 0; i < kN; ++i) {
      gains_.S[i] = nudge_ulps(gains_.S[i], perturb);
      gains_.G[i] = nudge_ulps(gains_.G[i], perturb);
    }
    design_ = reference::design_continuous_sector(
        read_continuous_sector_spec<Ref>(parse_json_exact(kPaper1ContinuousCertifiedSpec)));
    G_exact_ = (design_.S * design_.spec.A + design_.spec.K * design_.S) / design_.SB;
    geometry_ = sector_geometry(design_.S, design_.Delta, {1.0, static_cast<double>(design_.spec.alpha)});
  }
  std::string core() const override { return "pr_sector_continuous"; }
  std::string scalar() const override { return std::is_same_v<F, float> ? "float" : "double"; }
  bool enclosed() const override { return true; }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    const int sigma_prev = static_cast<int>(rng.below(2));
    // Inside/outside relative to the outer edge or the inner edge, alternately.
    const double edge_scale = (index / 3) % 2 == 0 ? 1.0 : static_cast<double>(design_.spec.alpha);
    const std::array<F, kN> x = generate_state<F>(rng, index, geometry_, edge_scale);
    production::PrSectorContinuous<F, kN> law(gains_);
    law.set_sigma(sigma_prev == 1);
    return judge(x, sigma_prev, law.step(x));
  }

  using Law = production::PrSectorContinuous<F, kN>;
  const production::PrSectorContinuousGains<F, kN>& gains() const { return gains_; }
  const reference::ContinuousSectorDesign<Ref>& design() const { return design_; }

  /// The one-step verdict of the production's output `out` at its exact input x, with the sigma
  /// the production held before the step.
  SampleVerdict judge(const std::array<F, kN>& x, int sigma_prev, const typename Law::Output& out) const {
    reference::Vec<Ref> xr(2);
    xr << Ref(x[0]), Ref(x[1]);
    const auto ref = reference::pr_sector_continuous_step(design_, xr, sigma_prev);
    const SectorBounds<F> b = sector_bounds<F>(design_.S, design_.Delta, xr, ref.delta);
    const Ref alpha = design_.spec.alpha;
    const DecisionMargin outer{"outside S: |s| - delta", ref.margin_sector, b.e_s + b.e_d};
    const DecisionMargin inner{"outside S_i: |s| - alpha delta", ref.margin_inner,
                               b.e_s + alpha * b.e_d + Ref(gamma_n<F>(2)) * alpha * ref.delta};
    const bool prod_sigma = out.sigma;
    Ref u_branch = 0, u_tol = b.ref;
    const char* u_basis = "sigma = 0: exactly 0";
    if (prod_sigma) {
      u_branch = -(G_exact_ * xr).value();
      Ref g_terms = 0;
      for (int i = 0; i < 2; ++i) g_terms += abs(G_exact_(i) * xr(i));
      u_tol += Ref(gamma_n<F>(kN + 1)) * g_terms;
      u_basis = "gamma_3 sum|G_i x_i|";
    }
    std::vector<OutputCheck> checks = {
        check_output<F>("s", out.s, ref.s, b.e_s + b.ref, "gamma_3 sum|S_i x_i|"),
        check_output<F>("delta", out.delta, ref.delta, b.e_d + b.ref, "sqrt bound of gamma_4 |x|^T|Delta||x|"),
        check_output<F>("u", out.u, u_branch, u_tol, u_basis)};
    const bool same = prod_sigma == (ref.sigma == 1) &&
                      static_cast<int>(out.region) == static_cast<int>(ref.region);
    const bool near = outer.near_boundary() || inner.near_boundary();
    SampleVerdict v = verdict_of(checks, out.status == production::Status::kOk, near, same);
    v.claims = [x, sigma_prev, checks, out, outer = outer.sensitivity, inner = inner.sensitivity] {
      using production::SectorRegion;
      return SampleClaims{kPaper1ContinuousCertifiedSpec, {double(x[0]), double(x[1]), double(sigma_prev)}, checks,
                          {out.region == SectorRegion::kOutside, out.region == SectorRegion::kInner, out.sigma},
                          {outer, inner}};
    };
    v.detail = [x, checks, outer, inner, sigma_prev, prod_sigma, ref_sigma = ref.sigma,
                ref_region = reference::sector_region_name(ref.region), status = out.status] {
      Json d = branch_detail(checks, "sigma", prod_sigma, ref_sigma, production::to_string(status));
      d["x"] = hex_state(x), d["sigma_prev"] = sigma_prev, d["reference_region"] = ref_region;
      d["decisions"] = Json::array({outer.to_json(), inner.to_json()});
      return d;
    };
    return v;
  }

 private:
  production::PrSectorContinuousGains<F, kN> gains_{};
  reference::ContinuousSectorDesign<Ref> design_;
  reference::RowVec<Ref> G_exact_;
  SectorGeometry geometry_;
};

// Closed-loop trajectory comparison (core "closed_loop/<law>"): the design model (6) sampled
// with ZOH, x_{k+1} = Phi x_k + Gamma u_k, propagated at Float128 (the plant is the truth, and
// its rounding, ~2^-113 relative per step, is far below anything judged here).
//   production loop: the controller reads the plant state rounded to F, its u (an exact F
//     value) drives the plant; at every step the one-step binding judges the production's
//     output at the production's exact input and held sigma (the reference evaluated at each
//     production state, with the one-step tolerances and boundary classification);
//   reference loop: the reference law at the exact plant state, from the same initial state.
// Both start from sigma(0^-) = 0. The case verdict folds the per-sample verdicts; the
// separation of the two free-running loops is reported with the step where their discrete
// decisions first differed (TrajectoryJudge).
constexpr std::uint64_t kClosedLoopSteps = 300;  // 3 s at Ts = 0.01 s, paper 1's horizon

template <typename F, typename OneStep>
class ClosedLoopSectorBinding final : public CoreBinding {
 public:
  static constexpr bool kContinuous = std::is_same_v<OneStep, ContinuousSectorBinding<F>>;

  explicit ClosedLoopSectorBinding(int perturb = 0) : one_step_(perturb) {
    if constexpr (kContinuous) {
      // The continuous law is sampled at the scenario's Ts = 0.01 s with ZOH (docs/scenarios.md).
      const auto& d = one_step_.design();
      const auto z = reference::zoh<Ref>(d.spec.A, d.spec.B, Ref("0.01"));
      Phi_ = z.Phi;
      Gamma_ = z.Gamma;
    } else {
      Phi_ = one_step_.Phi();
      Gamma_ = one_step_.Gamma();
    }
  }
  std::string core() const override { return "closed_loop/" + one_step_.core(); }
  std::string scalar() const override { return one_step_.scalar(); }
  std::uint64_t samples_per_case() const override { return kClosedLoopSteps; }

  SampleVerdict run_case(std::uint64_t seed, std::uint64_t index) const override {
    CaseRng rng(seed, core(), index);
    // Initial position error in [-pi, pi] rad (paper 1's step is 3.14 rad), speed in [-1, 1] rad/s.
    reference::Vec<Ref> x_prod(2), x_ref(2);
    x_prod << Ref(rng.uniform(-std::numbers::pi, std::numbers::pi)), Ref(rng.uniform(-1.0, 1.0));
    x_ref = x_prod;
    // Separation relative to the initial |x|_inf, floored at 1e-3 (rad, rad/s) so that a start
    // next to the origin does not turn a rounding-level distance into a large ratio.
    const double scale = std::max({std::fabs(static_cast<double>(x_prod(0))), std::fabs(static_cast<double>(x_prod(1))), 1e-3});
    TrajectoryJudge judge(hex_state(std::array<double, kN>{static_cast<double>(x_prod(0)), static_cast<double>(x_prod(1))}));
    typename OneStep::Law law(one_step_.gains());
    int sigma_ref = 0;
    for (std::uint64_t k = 0; k < kClosedLoopSteps; ++k) {
      const std::array<F, kN> x{static_cast<F>(x_prod(0)), static_cast<F>(x_prod(1))};
      bool prod_on = false, ref_on = false;
      F u_prod = 0;
      Ref u_ref = 0;
      if constexpr (kContinuous) {
        const int sigma_prev = law.sigma() ? 1 : 0;
        const auto out = law.step(x);
        judge.sample(k, one_step_.judge(x, sigma_prev, out));
        const auto r = reference::pr_sector_continuous_step(one_step_.design(), x_ref, sigma_ref);
        sigma_ref = r.sigma;
        prod_on = out.sigma, ref_on = r.sigma == 1, u_prod = out.u, u_ref = r.u;
      } else {
        const auto out = law.step(x);
        judge.sample(k, one_step_.judge(x, out));
        const auto r = reference::pr_sector_discrete_step(one_step_.design(), x_ref);
        prod_on = out.active, ref_on = r.sigma == 1, u_prod = out.u, u_ref = r.u;
      }
      const Ref gap = std::max(abs(x_prod(0) - x_ref(0)), abs(x_prod(1) - x_ref(1)));
      judge.separation(k, static_cast<double>(gap) / scale, prod_on != ref_on);
      x_prod = Phi_ * x_prod + Gamma_ * Ref(u_prod);
      x_ref = Phi_ * x_ref + Gamma_ * u_ref;
    }
    return judge.verdict();
  }

 private:
  OneStep one_step_;
  reference::Mat<Ref> Phi_, Gamma_;
};

}  // namespace

std::unique_ptr<CoreBinding> make_pr_sector_discrete_binding(bool single, int perturb) {
  if (single) return std::make_unique<DiscreteSectorBinding<float>>(perturb);
  return std::make_unique<DiscreteSectorBinding<double>>(perturb);
}

std::unique_ptr<CoreBinding> make_pr_sector_continuous_binding(bool single, int perturb) {
  if (single) return std::make_unique<ContinuousSectorBinding<float>>(perturb);
  return std::make_unique<ContinuousSectorBinding<double>>(perturb);
}

std::unique_ptr<CoreBinding> make_pr_sector_discrete_binding(bool single) {
  return make_pr_sector_discrete_binding(single, 0);
}

std::unique_ptr<CoreBinding> make_pr_sector_continuous_binding(bool single) {
  return make_pr_sector_continuous_binding(single, 0);
}

void add_pr_sector_bindings(std::vector<std::unique_ptr<CoreBinding>>& bindings) {
  bindings.push_back(std::make_unique<DiscreteSectorBinding<float>>());
  bindings.push_back(std::make_unique<DiscreteSectorBinding<double>>());
  bindings.push_back(std::make_unique<ContinuousSectorBinding<float>>());
  bindings.push_back(std::make_unique<ContinuousSectorBinding<double>>());
  bindings.push_back(std::make_unique<ClosedLoopSectorBinding<float, DiscreteSectorBinding<float>>>());
  bindings.push_back(std::make_unique<ClosedLoopSectorBinding<double, DiscreteSectorBinding<double>>>());
  bindings.push_back(std::make_unique<ClosedLoopSectorBinding<float, ContinuousSectorBinding<float>>>());
  bindings.push_back(std::make_unique<ClosedLoopSectorBinding<double, ContinuousSectorBinding<double>>>());
}

std::unique_ptr<CoreBinding> make_closed_loop_sector_binding(bool discrete, bool single, int perturb) {
  if (discrete) {
    if (single) return std::make_unique<ClosedLoopSectorBinding<float, DiscreteSectorBinding<float>>>(perturb);
    return std::make_unique<ClosedLoopSectorBinding<double, DiscreteSectorBinding<double>>>(perturb);
  }
  if (single) return std::make_unique<ClosedLoopSectorBinding<float, ContinuousSectorBinding<float>>>(perturb);
  return std::make_unique<ClosedLoopSectorBinding<double, ContinuousSectorBinding<double>>>(perturb);
}

std::unique_ptr<CoreBinding> make_closed_loop_sector_binding(bool discrete, bool single) {
  return make_closed_loop_sector_binding(discrete, single, 0);
}

}  // namespace imsmc::oracle
