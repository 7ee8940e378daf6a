// Stateful RapidCheck test of the production hysteresis, with the reference law
// as the model: sequences of sampled states x are fed to
//   (a) production::PrSectorContinuous (sampled continuous law (39) with its sigma state, [P1 (38)])
//   (b) production::PrSectorDiscrete with the inner-sector hysteresis ([P1 (47)], alpha = 0.28)
// at float and double, each running on its deployment gains (oracle::deploy of the
// paper-1 spec at 50 digits, rounded once to F: what `imsmc design --emit-gains` writes). At every
// step the reference (reference::pr_sector_*_step at Mp50, with the reference's own design of the
// same spec) is evaluated at the production's exact input (x converted exactly) and with the
// model's sigma_prev.
//
// Decisions and the rounding band. The production decides "outside S" by |s^| > delta^ and
// "inside S_i" by |s^| <= fl(alpha^ delta^), on its rounded quantities. From the cores' error
// budgets (pr_sector_*.hpp, "Error budget"; u = unit roundoff of F, gamma_n = n u/(1 - n u),
// N = 2, each gain rounded once to F, which raises every n there by one):
//   e_s = gamma_{N+1} sum_i |S_i x_i|                       |s^ - s|
//   e2  = gamma_{N+2} sum_ij |x_i Delta_ij x_j|             |delta2^ - delta2| (packed form, 2 Delta_ij exact)
//   e_d = r + u (delta + r),  r = min(e2/delta, sqrt(e2))   |delta^ - delta| (sqrt: |sqrt a' - sqrt a| <=
//                                                           |a' - a|/sqrt a and <= sqrt|a' - a|; then one rounding)
//   band_outer = e_s + e_d                                  ||s^| - delta^ - (|s| - delta)|
//   band_inner = e_s + alpha e_d + gamma_2 alpha (delta + e_d)
//                (fl(alpha^ delta^) = alpha delta^ (1 + theta_2): alpha's rounding and the product's)
// plus the reference's own error `ref` (below). A decision whose reference margin (|s| - delta,
// |s| - alpha delta) exceeds its band in magnitude must be taken exactly as the reference takes
// it; one within its band may go either way. The set of sigma values reachable through the
// ambiguous decisions is computed (outside -> 1, inner -> 0, band -> sigma_prev); if it has one
// element the production's sigma must equal it (even when some margin is small, e.g. near the
// outer edge with sigma_prev = 1 both sides give sigma = 1); if it has two the step is a
// boundary step: the production's sigma is accepted, and the model follows the production's
// choice (RC_TAG "boundary" marks the cases with at least one).
//
// u. When sigma = 0 the production's u must be exactly 0 (both laws return a literal 0). When
// sigma = 1 it must be within the forward error bound of the core's budget (an absolute bound:
// an ulp count of u itself is unbounded under cancellation in the dot product):
//   continuous: u = -G x,  |u^ - u| <= gamma_{N+1} sum_i |G_i x_i|        (G rounded once, N-term dot)
//   discrete:   u = -(F x + kappa sign(s) delta),
//               |u^ - u| <= gamma_{N+2} sum_i |F_i x_i| + kappa e_d + gamma_3 kappa (delta + e_d)
//               (F x: dot + F's rounding + the final sum; kappa^ delta^: kappa's rounding, the
//               product and the final sum, on delta^ = delta +- e_d)
// s and delta are checked against e_s and e_d as well.
//
// The reference's error `ref`: its design is computed at Mp50 and checked here against the
// independent 45-digit mpmath values of reference-vectors.jsonl to 1e-40 relative (S and
// SB / S_d Gamma); Delta = r Q is formed from exact decimals at 50 digits; G, F, kappa are formed
// from these at 50 digits, so each carries a relative error below 4e-40. ref = 1e-38 x (the sum
// of the absolute terms of the quantity), 22 orders below the float/double bands, so it cannot
// hide a production error.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <rapidcheck/state.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/production/pr_sector_continuous.hpp"
#include "imsmc/production/pr_sector_discrete.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "production/production_test_util.hpp"

namespace imsmc::production::test {
namespace {

namespace ref = imsmc::reference;
using Mp = ref::Mp50;
constexpr std::size_t kN = 2;

/// Paper-1 discrete spec ([P1 (47)]) with the optional inner-sector hysteresis,
/// alpha = 0.28 (the continuous law's alpha; paper 1 gives none for the discrete law).
constexpr const char* kDiscreteHysteresisSpec =
    R"({"law": "pr_sector_discrete", "A": [["0", "1"], ["0", "-0.1"]], "B": [["0"], ["182.655"]],
        "Ts": "0.01", "Q": [["100", "0"], ["0", "100"]], "r": "0.91", "Kd": "0.012", "alpha": "0.28"})";

enum class Law { kContinuous, kDiscrete };

template <typename F>
Mp gamma_mp(int n) {
  const Mp u = Mp(std::numeric_limits<F>::epsilon()) / 2;
  return Mp(n) * u / (Mp(1) - Mp(n) * u);
}

/// Relative agreement of a Mp50 design value with a 45-digit reference-vectors value.
void expect_design_value(const Mp& value, const nlohmann::json& expected, const char* what) {
  const Mp e = ref::parse_scalar<Mp>(expected.get<std::string>());
  using std::abs;
  // 45 significant digits: the vector itself is within 5e-45 relative; 1e-40 leaves the design
  // solver 4 orders (the premise of the `ref` term in the file comment).
  ASSERT_LE(abs(value - e), Mp("1e-40") * abs(e)) << what;
}

nlohmann::json design_vector(const char* law, const char* q11) {
  for (const auto& v : reference_vectors("design")) {
    const auto& spec = v["request"]["spec"];
    if (spec["law"] == law && spec["Q"][1][1] == q11) return v["expected"];
  }
  ADD_FAILURE() << "no design vector for " << law;
  return {};
}

/// Everything one (scalar, law) configuration needs: the deployment gains, the reference design
/// and its derived rows, and double copies of S, Delta, alpha for the state generators.
template <typename F, Law L>
struct Config {
  using Core = std::conditional_t<L == Law::kContinuous, PrSectorContinuous<F, kN>, PrSectorDiscrete<F, kN>>;
  typename Core::Gains gains{};
  ref::ContinuousSectorDesign<Mp> cdesign;
  ref::DiscreteSectorDesign<Mp> ddesign;
  std::array<Mp, kN> S, row;  ///< S (resp. S_d); row = G = (S A + K S)/SB (resp. F = S_d Phi / S_d Gamma)
  std::array<std::array<Mp, kN>, kN> Delta;
  Mp alpha, kappa = Mp(0);  ///< kappa = K_d/|S_d Gamma| (discrete)
  double S_d[kN], Delta_d[kN][kN], alpha_d;
  std::vector<double> outer_edges, inner_edges;  ///< angles in [0, pi) of |S v| = c delta(v)

  Config() {
    ref::ScopedDigits digits(50);
    if constexpr (L == Law::kContinuous) {
      const char* spec = oracle::kPaper1ContinuousCertifiedSpec;
      gains = oracle::continuous_sector_gains<F, kN>(oracle::deploy(oracle::parse_json_exact(spec), "").records[0]);
      cdesign = ref::design_continuous_sector(oracle::read_continuous_sector_spec<Mp>(oracle::parse_json_exact(spec)));
      const auto e = design_vector("pr_sector_continuous", "0.1");
      expect_design_value(cdesign.S(0), e["S"][0], "S[0]");
      expect_design_value(cdesign.S(1), e["S"][1], "S[1]");
      expect_design_value(cdesign.SB, e["SB"], "SB");
      alpha = cdesign.spec.alpha;
      for (std::size_t j = 0; j < kN; ++j) {
        Mp sa = 0;
        for (std::size_t i = 0; i < kN; ++i) sa += cdesign.S(i) * cdesign.spec.A(i, j);
        row[j] = (sa + cdesign.spec.K * cdesign.S(j)) / cdesign.SB;
        S[j] = cdesign.S(j);
        for (std::size_t k = 0; k < kN; ++k) Delta[j][k] = cdesign.Delta(j, k);
      }
    } else {
      const auto records = oracle::deploy(oracle::parse_json_exact(kDiscreteHysteresisSpec), "").records;
      gains = oracle::discrete_sector_gains<F, kN>(records[0]);
      EXPECT_TRUE(gains.hysteresis);
      ddesign = ref::design_discrete_sector(oracle::read_discrete_sector_spec<Mp>(oracle::parse_json_exact(kDiscreteHysteresisSpec)));
      const auto e = design_vector("pr_sector_discrete", "100");
      expect_design_value(ddesign.S(0), e["S"][0], "S_d[0]");
      expect_design_value(ddesign.S(1), e["S"][1], "S_d[1]");
      expect_design_value(ddesign.SGamma, e["SGamma"], "S_d Gamma");
      alpha = *ddesign.spec.alpha;
      using std::abs;
      kappa = ddesign.spec.Kd / abs(ddesign.SGamma);
      for (std::size_t j = 0; j < kN; ++j) {
        Mp sphi = 0;
        for (std::size_t i = 0; i < kN; ++i) sphi += ddesign.S(i) * ddesign.Phi(i, j);
        row[j] = sphi / ddesign.SGamma;
        S[j] = ddesign.S(j);
        for (std::size_t k = 0; k < kN; ++k) Delta[j][k] = ddesign.Delta(j, k);
      }
    }
    EXPECT_EQ(gains.validate(), Status::kOk);
    for (std::size_t i = 0; i < kN; ++i) {
      S_d[i] = static_cast<double>(S[i]);
      for (std::size_t k = 0; k < kN; ++k) Delta_d[i][k] = static_cast<double>(Delta[i][k]);
    }
    alpha_d = static_cast<double>(alpha);
    outer_edges = edges(1.0);
    inner_edges = edges(alpha_d);
    EXPECT_FALSE(outer_edges.empty());
    EXPECT_FALSE(inner_edges.empty());
  }

  static const Config& get() {
    static const Config config;
    return config;
  }

  /// |S v| - c delta(v) for v = (cos t, sin t), in double (generators only).
  double edge_function(double t, double c) const {
    const double co = std::cos(t), si = std::sin(t);
    const double q = Delta_d[0][0] * co * co + 2 * Delta_d[0][1] * co * si + Delta_d[1][1] * si * si;
    return std::fabs(S_d[0] * co + S_d[1] * si) - c * std::sqrt(q);
  }
  std::vector<double> edges(double c) const {
    std::vector<double> out;
    constexpr int kSteps = 2048;
    for (int k = 0; k < kSteps; ++k) {
      double a = std::numbers::pi * k / kSteps, b = std::numbers::pi * (k + 1) / kSteps;
      if ((edge_function(a, c) < 0) == (edge_function(b, c) < 0)) continue;
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (a + b);
        ((edge_function(m, c) < 0) == (edge_function(a, c) < 0) ? a : b) = m;
      }
      out.push_back(0.5 * (a + b));
    }
    return out;
  }
};

template <typename F>
using State = std::array<F, kN>;

template <typename F>
std::string show_state(const State<F>& x) {
  std::ostringstream os;
  os << "x = (" << ref::to_hex(x[0]) << ", " << ref::to_hex(x[1]) << ")";
  return os.str();
}

/// What the reference says about one step, and which production outcomes are acceptable.
struct Expectation {
  int ref_sigma = 0;                    ///< reference sigma with the model's sigma_prev
  bool sigma_ok[2] = {false, false};    ///< sigma values reachable through ambiguous decisions
  bool in_sector_ok[2] = {false, false};
  bool region_ok[3] = {false, false, false};  ///< indexed by reference::SectorRegion
  int ref_region = 0;
  Mp s, delta, u_ref;                   ///< reference values
  Mp tol_s, tol_delta;                  ///< e_s + ref, e_d + ref
  Mp u_active_lin, tol_u_active;        ///< -row x (the sign-free part of u on the active branch), tolerance
  Mp kappa_delta;                       ///< kappa delta (discrete switching term magnitude)
  bool boundary() const { return sigma_ok[0] && sigma_ok[1]; }
};

template <typename F, Law L>
Expectation expect_step(const Config<F, L>& c, const State<F>& x, bool sigma_prev) {
  using std::abs;
  using std::sqrt;
  ref::Vec<Mp> xr(2);
  xr << Mp(x[0]), Mp(x[1]);  // exact: every float/double is a Mp50 value
  Expectation e;
  Mp margin_sector, margin_inner;
  const auto step = [&] {
    if constexpr (L == Law::kContinuous) {
      return ref::pr_sector_continuous_step(c.cdesign, xr, sigma_prev ? 1 : 0);
    } else {
      return ref::pr_sector_discrete_step(c.ddesign, xr, sigma_prev ? 1 : 0);
    }
  }();
  e.ref_sigma = step.sigma;
  e.s = step.s;
  e.delta = step.delta;
  e.u_ref = step.u;
  margin_sector = step.margin_sector;
  if constexpr (L == Law::kContinuous) {
    margin_inner = step.margin_inner;
  } else {
    margin_inner = *step.margin_inner;  // optional in the discrete result
  }
  Mp s_terms = 0, quad = 0, row_terms = 0, row_x = 0;
  for (std::size_t i = 0; i < kN; ++i) {
    s_terms += abs(c.S[i] * xr(i));
    row_terms += abs(c.row[i] * xr(i));
    row_x += c.row[i] * xr(i);
    for (std::size_t j = 0; j < kN; ++j) quad += abs(xr(i) * c.Delta[i][j] * xr(j));
  }
  const Mp u = Mp(std::numeric_limits<F>::epsilon()) / 2;
  const Mp ref_rel("1e-38");  // the reference's error, see the file comment
  const Mp e_s = gamma_mp<F>(kN + 1) * s_terms;
  const Mp e2 = gamma_mp<F>(kN + 2) * quad;
  const Mp lin = e.delta > 0 ? Mp(e2 / e.delta) : Mp(sqrt(e2));
  const Mp root = sqrt(e2);
  const Mp r = lin < root ? lin : root;
  const Mp e_d = r + u * (e.delta + r);
  const Mp ref_err = ref_rel * (s_terms + sqrt(quad));
  e.tol_s = e_s + ref_err;
  e.tol_delta = e_d + ref_err;
  const Mp band_outer = e_s + e_d + ref_err;
  const Mp band_inner = e_s + c.alpha * e_d + gamma_mp<F>(2) * c.alpha * (e.delta + e_d) + ref_err;

  // Decisions as the production takes them: outside first, then inner, else the band.
  const bool outside_ref = margin_sector > 0, inner_ref = margin_inner <= 0;
  const bool outside_ambiguous = abs(margin_sector) <= band_outer;
  const bool inner_ambiguous = abs(margin_inner) <= band_inner;
  e.ref_region = outside_ref ? 2 : (inner_ref ? 0 : 1);
  for (int o = 0; o < 2; ++o) {
    if (!outside_ambiguous && (o == 1) != outside_ref) continue;
    for (int i = 0; i < 2; ++i) {
      if (!inner_ambiguous && (i == 1) != inner_ref) continue;
      const int region = o == 1 ? 2 : (i == 1 ? 0 : 1);
      e.region_ok[region] = true;
      e.in_sector_ok[o == 1 ? 0 : 1] = true;
      e.sigma_ok[region == 2 ? 1 : (region == 0 ? 0 : (sigma_prev ? 1 : 0))] = true;
    }
  }
  // u on the active branch (used where the production's branch differs from the reference's).
  e.u_active_lin = -row_x;
  e.kappa_delta = c.kappa * e.delta;
  if constexpr (L == Law::kContinuous) {
    e.tol_u_active = gamma_mp<F>(kN + 1) * row_terms + ref_rel * row_terms;
  } else {
    e.tol_u_active = gamma_mp<F>(kN + 2) * row_terms + c.kappa * e_d + gamma_mp<F>(3) * c.kappa * (e.delta + e_d) +
                     ref_rel * (row_terms + e.kappa_delta);
  }
  return e;
}

template <typename F, Law L>
struct Model {
  bool sigma = false;              ///< sigma (continuous) / active flag (discrete) after the last step
  State<F> x{F(1), F(0)};          ///< last state fed (the drift commands start from it)
};

template <typename F, Law L>
struct Sut {
  typename Config<F, L>::Core core{Config<F, L>::get().gains};
  int steps = 0, boundary_steps = 0;
  int regions[3] = {0, 0, 0};  ///< steps per reference region (inner, band, outside)
};

template <typename F, Law L>
bool core_sigma(const typename Config<F, L>::Core& core) {
  if constexpr (L == Law::kContinuous) {
    return core.sigma();
  } else {
    return core.active();
  }
}

template <typename F, Law L>
bool output_sigma(const typename Config<F, L>::Core::Output& out) {
  if constexpr (L == Law::kContinuous) {
    return out.sigma;
  } else {
    return out.active;
  }
}

/// The model's transition: the reference's sigma where the decision is determined; at a boundary
/// step the production's choice, taken from a fresh core started at the model's sigma (the cores
/// are deterministic, so this is the SUT's choice whenever the SUT's state equals the model's,
/// which run() asserts before every step).
template <typename F, Law L>
bool next_sigma(const Model<F, L>& m, const State<F>& x) {
  const auto& c = Config<F, L>::get();
  const Expectation e = expect_step(c, x, m.sigma);
  if (!e.boundary()) return e.sigma_ok[1];
  typename Config<F, L>::Core fresh(c.gains);
  if constexpr (L == Law::kContinuous) {
    fresh.set_sigma(m.sigma);
  } else {
    fresh.set_active(m.sigma);
  }
  return output_sigma<F, L>(fresh.step(x));
}

template <typename F>
std::string mp_string(const Mp& v) {
  return ref::to_decimal(v, 20);
}

/// One production step at x checked against the reference (see the file comment).
template <typename F, Law L>
void run_step(const Model<F, L>& m, Sut<F, L>& sut, const State<F>& x) {
  using std::abs;
  const auto& c = Config<F, L>::get();
  RC_ASSERT((core_sigma<F, L>(sut.core) == m.sigma));  // the SUT's memory is the model's
  const Expectation e = expect_step(c, x, m.sigma);
  const auto out = sut.core.step(x);
  const bool sigma = output_sigma<F, L>(out);
  ++sut.steps;
  ++sut.regions[e.ref_region];
  if (e.boundary()) ++sut.boundary_steps;
  const std::string where = show_state(x) + ", sigma_prev = " + std::to_string(m.sigma) +
                            ", reference sigma = " + std::to_string(e.ref_sigma) +
                            ", production sigma = " + std::to_string(sigma) +
                            ", reference region = " + std::to_string(e.ref_region);
  if (out.status != Status::kOk) RC_FAIL("status not kOk at " + where);
  if (!e.sigma_ok[sigma ? 1 : 0]) RC_FAIL("sigma outside the rounding band's outcomes at " + where);
  if constexpr (L == Law::kContinuous) {
    if (!e.region_ok[static_cast<int>(out.region)]) {
      RC_FAIL("region " + std::to_string(static_cast<int>(out.region)) + " not reachable at " + where);
    }
  } else {
    if (!e.in_sector_ok[out.in_sector ? 1 : 0]) RC_FAIL("in_sector not reachable at " + where);
  }
  const Mp ds = abs(Mp(out.s) - e.s), dd = abs(Mp(out.delta) - e.delta);
  if (ds > e.tol_s) RC_FAIL("|s^ - s| = " + mp_string<F>(ds) + " > " + mp_string<F>(e.tol_s) + " at " + where);
  if (dd > e.tol_delta) {
    RC_FAIL("|delta^ - delta| = " + mp_string<F>(dd) + " > " + mp_string<F>(e.tol_delta) + " at " + where);
  }
  if (!sigma) {
    if (out.u != F(0)) RC_FAIL("u = " + ref::to_hex(out.u) + " != 0 with sigma = 0 at " + where);
    return;
  }
  // Active branch: the reference's own u when it is active too, else the same formula at 50 digits.
  Mp target = e.u_ref;
  if (e.ref_sigma == 0) {
    target = e.u_active_lin;
    if constexpr (L == Law::kDiscrete) {
      // sign(s): the reference's unless |s| is within e_s of 0, where s^'s sign is as good.
      const bool positive = abs(e.s) > e.tol_s ? e.s > 0 : out.s > F(0);
      target -= positive ? e.kappa_delta : Mp(-e.kappa_delta);
    }
  }
  const Mp du = abs(Mp(out.u) - target);
  if (du > e.tol_u_active) {
    RC_FAIL("|u^ - u| = " + mp_string<F>(du) + " > " + mp_string<F>(e.tol_u_active) + " (u^ = " +
            ref::to_hex(out.u) + ") at " + where);
  }
}

// ---- commands ---------------------------------------------------------------------------------
template <typename F, Law L>
using Cmd = rc::state::Command<Model<F, L>, Sut<F, L>>;

/// One step at the state x each command below chooses: the model moves by next_sigma, run()
/// checks the production step against the reference (run_step).
template <typename F, Law L>
struct StepCmd : Cmd<F, L> {
  State<F> x;
  void apply(Model<F, L>& m) const override {
    m.sigma = next_sigma(m, x);
    m.x = x;
  }
  void run(const Model<F, L>& m, Sut<F, L>& sut) const override { run_step(m, sut, x); }
};

/// Uniform in [lo, hi) on a 2^30 grid (shrinks towards lo).
inline double uniform(double lo, double hi) {
  const int k = *rc::gen::inRange(0, 1 << 30);
  return lo + (hi - lo) * std::ldexp(static_cast<double>(k), -30);
}

/// A fresh state in a chosen region: inside S_i, the band S_o, outside S, or within a tiny angle
/// (0, or 2^-20 .. 2^-50 rad) of the outer or the inner edge; radius log-uniform in [1e-3, 1e3].
template <typename F, Law L>
struct JumpTo : StepCmd<F, L> {
  using StepCmd<F, L>::x;
  int target;
  explicit JumpTo(const Model<F, L>&) : target(*rc::gen::inRange(0, 5)) {
    const auto& c = Config<F, L>::get();
    double theta = 0;
    if (target >= 3) {
      const auto& edges = target == 3 ? c.outer_edges : c.inner_edges;
      theta = edges[static_cast<std::size_t>(*rc::gen::inRange<int>(0, static_cast<int>(edges.size())))];
      if (*rc::gen::arbitrary<bool>()) theta += std::numbers::pi;
      const int k = *rc::gen::inRange(0, 5);
      if (k > 0) theta += (*rc::gen::arbitrary<bool>() ? 1 : -1) * std::ldexp(uniform(0.5, 1.0), -10 - 10 * k);
    } else {
      for (int attempt = 0; attempt < 64; ++attempt) {
        theta = uniform(0, 2 * std::numbers::pi);
        const double q = std::sqrt(c.Delta_d[0][0] * std::cos(theta) * std::cos(theta) +
                                   c.Delta_d[1][1] * std::sin(theta) * std::sin(theta) +
                                   2 * c.Delta_d[0][1] * std::cos(theta) * std::sin(theta));
        const double outer = c.edge_function(theta, 1.0), inner = c.edge_function(theta, c.alpha_d);
        const double margin = 1e-3 * q;
        if ((target == 0 && inner < -margin) || (target == 1 && inner > margin && outer < -margin) ||
            (target == 2 && outer > margin)) {
          break;
        }
      }
    }
    const double radius = std::pow(10.0, uniform(-3, 3));
    x = {static_cast<F>(radius * std::cos(theta)), static_cast<F>(radius * std::sin(theta))};
  }
  void show(std::ostream& os) const override {
    static const char* const kNames[] = {"S_i", "band", "outside", "outer edge", "inner edge"};
    os << "JumpTo(" << kNames[target] << ", " << show_state(x) << ")";
  }
};

/// A trajectory-like step from the last state: rotate by 10^U(-7, -1.5) rad either way and scale
/// the radius by e^U(-0.1, 0.1), so sequences move through the band in small steps and linger.
template <typename F, Law L>
struct Drift : StepCmd<F, L> {
  using StepCmd<F, L>::x;
  explicit Drift(const Model<F, L>& m) {
    const double x0 = static_cast<double>(m.x[0]), x1 = static_cast<double>(m.x[1]);
    const double angle = std::atan2(x1, x0) + (*rc::gen::arbitrary<bool>() ? 1 : -1) * std::pow(10.0, uniform(-7, -1.5));
    const double radius = std::hypot(x0, x1) * std::exp(uniform(-0.1, 0.1));
    x = {static_cast<F>(radius * std::cos(angle)), static_cast<F>(radius * std::sin(angle))};
  }
  void show(std::ostream& os) const override { os << "Drift(" << show_state(x) << ")"; }
};

/// Moves each coordinate of the last state by -3..3 ulps (0: the same sample again), to sit on a
/// boundary for several steps.
template <typename F, Law L>
struct UlpNudge : StepCmd<F, L> {
  using StepCmd<F, L>::x;
  explicit UlpNudge(const Model<F, L>& m) {
    x = m.x;
    for (auto& xi : x) {
      const int k = *rc::gen::inRange(-3, 4);
      for (int i = 0; i < k; ++i) xi = std::nextafter(xi, std::numeric_limits<F>::infinity());
      for (int i = 0; i > k; --i) xi = std::nextafter(xi, -std::numeric_limits<F>::infinity());
    }
  }
  void show(std::ostream& os) const override { os << "UlpNudge(" << show_state(x) << ")"; }
};

/// reset(): sigma := 0 ([P1 (38)] initial-value convention).
template <typename F, Law L>
struct Reset : Cmd<F, L> {
  void apply(Model<F, L>& m) const override { m.sigma = false; }
  void run(const Model<F, L>&, Sut<F, L>& sut) const override {
    sut.core.reset();
    RC_ASSERT((!core_sigma<F, L>(sut.core)));
  }
  void show(std::ostream& os) const override { os << "Reset"; }
};

template <typename F, Law L>
void check_hysteresis_against_reference() {
  Config<F, L>::get();  // design and gains outside the sequence (asserts the design's accuracy)
  const Model<F, L> initial;
  Sut<F, L> sut;
  rc::state::check(initial, sut,
                   rc::state::gen::execOneOfWithArgs<JumpTo<F, L>, JumpTo<F, L>, Drift<F, L>, Drift<F, L>,
                                                     UlpNudge<F, L>, Reset<F, L>>());
  RC_TAG(sut.boundary_steps > 0 ? "boundary" : "no boundary step");
  RC_CLASSIFY(sut.regions[0] > 0, "visits S_i");
  RC_CLASSIFY(sut.regions[1] > 0, "visits band S_o");
  RC_CLASSIFY(sut.regions[2] > 0, "visits outside S");
}

RC_GTEST_PROP(HysteresisStatefulProp, ContinuousDouble, ()) {
  check_hysteresis_against_reference<double, Law::kContinuous>();
}
RC_GTEST_PROP(HysteresisStatefulProp, ContinuousFloat, ()) {
  check_hysteresis_against_reference<float, Law::kContinuous>();
}
RC_GTEST_PROP(HysteresisStatefulProp, DiscreteHysteresisDouble, ()) {
  check_hysteresis_against_reference<double, Law::kDiscrete>();
}
RC_GTEST_PROP(HysteresisStatefulProp, DiscreteHysteresisFloat, ()) {
  check_hysteresis_against_reference<float, Law::kDiscrete>();
}

}  // namespace
}  // namespace imsmc::production::test
