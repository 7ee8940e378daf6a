// The deployed-coefficient obligations (deployed_gains.hpp): exact enclosures of the paper-2
// coefficients and the one-ulp consistency claim. Every verdict is a comparison of exact
// rationals; see proofs/docs/deployed_gains.md.
#include <algorithm>
#include <map>

#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/proofs/deployed_gains.hpp"
#include "imsmc/production/gains.hpp"
#include "imsmc/reference/errors.hpp"
#include "obligation_parts.hpp"

namespace imsmc::proofs {

using namespace detail;

namespace {

// Exact rational interval arithmetic: every operation encloses the exact result.
struct Iv {
  Rational lo, hi;
  friend Iv operator+(const Iv& a, const Iv& b) { return {a.lo + b.lo, a.hi + b.hi}; }
  friend Iv operator-(const Iv& a, const Iv& b) { return {a.lo - b.hi, a.hi - b.lo}; }
  friend Iv operator*(const Iv& a, const Iv& b) {
    const Rational p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
  }
  friend Iv operator/(const Iv& a, const Iv& b) {
    if (b.lo <= 0 && b.hi >= 0) throw InputError("out_of_range", "spec", "a coefficient divides by a quantity that may be 0");
    return a * Iv{1 / b.hi, 1 / b.lo};
  }
};

Iv pt(const Rational& v) { return {v, v}; }

// floor(log2 |x|) for x != 0.
int floor_log2(const Rational& x) {
  const Rational m = abs(x);
  const int e = static_cast<int>(boost::multiprecision::msb(boost::multiprecision::numerator(m))) -
                static_cast<int>(boost::multiprecision::msb(boost::multiprecision::denominator(m)));
  return m >= pow2(e) ? e : e - 1;
}

// Outward rounding to 128 bits below the magnitude: keeps the witnesses short whatever the
// spec's literals, at a cost far below one ulp of any scalar.
Interval outward(const Iv& v) {
  const Rational lo_magnitude = abs(v.lo), hi_magnitude = abs(v.hi);
  const Rational magnitude = std::max(lo_magnitude, hi_magnitude);
  if (magnitude == 0) return {0, 0};
  const int bits = 128 - floor_log2(magnitude);
  return {round_to_grid(v.lo, bits, false), round_to_grid(v.hi, bits, true)};
}

}  // namespace

std::vector<std::string> deployed_coefficient_names(const std::string& law) {
  if (law == "block_control")
    return {"block_control.T_s",          "block_control.a",          "block_control.a2",
            "block_control.c1",           "block_control.inv_c1",     "block_control.inv_c2",
            "block_control.T_over_J",     "block_control.c_theta",    "block_control.c_load_theta",
            "block_control.np",           "block_control.npT",        "block_control.m_i",
            "block_control.m2",           "block_control.phi_ii",     "block_control.phi_ipsi",
            "block_control.phi_wpsi",     "block_control.sigma_over_T", "block_control.k1",
            "block_control.k2",           "block_control.u0",         "block_control.u0_sq",
            "block_control.g",            "block_control.psi2_min",   "flux_load_observer.c1",
            "flux_load_observer.T_over_J", "flux_load_observer.l1",   "flux_load_observer.l2",
            "flux_load_observer.a",       "flux_load_observer.m_i",   "flux_load_observer.npT",
            "motor_discrete.T_s",         "motor_discrete.c1",        "motor_discrete.T_over_J",
            "motor_discrete.c_theta",     "motor_discrete.c_load_theta", "motor_discrete.np",
            "motor_discrete.a",           "motor_discrete.m_i",       "motor_discrete.phi_ii",
            "motor_discrete.phi_ipsi",    "motor_discrete.phi_wpsi",  "motor_discrete.T_over_sigma"};
  if (law == "pr_sector_continuous")
    return {"pr_sector_continuous.S", "pr_sector_continuous.G", "pr_sector_continuous.SB",
            "pr_sector_continuous.Delta", "pr_sector_continuous.alpha"};
  if (law == "pr_sector_discrete")
    return {"pr_sector_discrete.S_d",     "pr_sector_discrete.F",       "pr_sector_discrete.S_d_Gamma",
            "pr_sector_discrete.kd_over_abs_sg", "pr_sector_discrete.Delta_d", "pr_sector_discrete.alpha"};
  return {};
}

std::vector<DeployedCoefficient> block_control_exact_coefficients(const BlockControlSpecValues& s) {
  const Rational alpha_T = s.Rr / s.Lr * s.T;
  if (!(alpha_T > 0) || alpha_T > kMaxAlphaT)
    throw InputError("out_of_range", "alpha_T", "alpha T = (Rr/Lr) T must lie in (0, " + std::to_string(kMaxAlphaT) + "]");
  const Enclosure e = exp_neg_enclosure(alpha_T);  // rigorous: Taylor bound with Lagrange remainder
  const Iv a{e.lower, e.upper}, one = pt(1), T = pt(s.T), M = pt(s.M), J = pt(s.J), np = pt(s.np);
  // Paper 2 constants, [P2 (1)], [P2 (3)], [P2 (5)-(8)] (sigma an inductance, [P2 errata 13]).
  const Iv alpha = pt(s.Rr) / pt(s.Lr);
  const Iv sigma = pt(s.Ls) - M * M / pt(s.Lr);
  const Iv beta = M / (sigma * pt(s.Lr));
  const Iv gamma = M * M * pt(s.Rr) / (sigma * pt(s.Lr) * pt(s.Lr)) + pt(s.Rs) / sigma;
  const Iv mu = pt(Rational(3, 2)) * np * M / (J * pt(s.Lr));
  const Iv c1 = mu / alpha * (one - a);        // no printed M, [P2 errata 1]
  const Iv c2 = pt(2) * a * (one - a) * M;
  const Iv m_i = (one - a) * M;
  const std::map<std::string, Iv> value{
      {"T_s", T},
      {"a", a},
      {"a2", a * a},
      {"c1", c1},
      {"inv_c1", one / c1},
      {"inv_c2", one / c2},
      {"T_over_J", T / J},
      {"c_theta", mu / alpha * (T - (one - a) / alpha)},
      {"c_load_theta", T * T / (pt(2) * J)},
      {"np", np},
      {"npT", np * T},
      {"m_i", m_i},
      {"m2", m_i * m_i},
      {"phi_ii", one - T * gamma},
      {"phi_ipsi", T * alpha * beta},
      {"phi_wpsi", T * np * beta},
      {"sigma_over_T", sigma / T},
      {"T_over_sigma", T / sigma},
      {"k1", pt(s.k1)},
      {"k2", pt(s.k2)},
      {"u0", pt(s.u0)},
      {"u0_sq", pt(s.u0 * s.u0)},
      {"g", pt(s.g)},
      {"l1", pt(s.l1)},
      {"l2", pt(s.l2)},
      // A production constant, not a design quantity: exactly the double it is.
      {"psi2_min", pt(exact(production::kDefaultPsi2Min))}};
  std::vector<DeployedCoefficient> out;
  for (const std::string& name : deployed_coefficient_names("block_control")) {
    const std::size_t dot = name.find('.');
    DeployedCoefficient c{name.substr(0, dot), name.substr(dot + 1), {}, {}};
    c.exact.push_back(outward(value.at(c.field)));
    out.push_back(std::move(c));
  }
  return out;
}

Rational ulp_of(const Rational& x, const std::string& scalar) {
  (void)margin_for_scalar(scalar);  // "float" or "double"
  const bool single = scalar == "float";
  const int precision = single ? 24 : 53, min_exponent = single ? -126 : -1022;
  const int e = x == 0 ? min_exponent : std::max(floor_log2(x), min_exponent);
  return pow2(e - precision + 1);
}

ObligationResult prove_deployed_coefficient(const DeployedCoefficient& c, const std::string& scalar) {
  const std::string where = c.core + "." + c.field;
  if (c.given.size() != c.exact.size() || c.given.empty())
    throw InputError("dimension_mismatch", "gains." + where, "the deployed and the exact values differ in length");
  ObligationResult r = make("deployed." + where,
                            "each deployed " + where + " lies within one ulp of " + scalar +
                                " of the exact value the spec implies (|given - x| <= ulp(x))",
                            c.core.rfind("pr_sector", 0) == 0
                                ? "the deployment of paper 1 secs. 4-5; [P1 (30)], [P1 (47)]"
                                : "the deployment of paper 2; [P2 (1)], [P2 (3)], [P2 (5)-(8)]");
  nlohmann::json entries = nlohmann::json::array(), violated = nlohmann::json::array();
  bool all_proved = true;
  for (std::size_t i = 0; i < c.given.size(); ++i) {
    const Rational& v = c.given[i];
    const Interval& x = c.exact[i];
    // ulp is monotone in |x|: its extremes over the enclosure are at the ends (or at 0).
    const Rational u_lo = ulp_of(x.lower, scalar), u_hi = ulp_of(x.upper, scalar);
    const bool straddles = x.lower < 0 && x.upper > 0;
    const Rational ulp_min = straddles ? ulp_of(0, scalar) : std::min(u_lo, u_hi);
    const Rational ulp_max = std::max(u_lo, u_hi);
    const Rational to_lower = abs(v - x.lower), to_upper = abs(v - x.upper);
    const Rational far = std::max(to_lower, to_upper);
    const Rational near = v < x.lower ? Rational(x.lower - v) : v > x.upper ? Rational(v - x.upper) : Rational(0);
    const bool proved = far <= ulp_min, refuted = near > ulp_max;
    all_proved = all_proved && proved;
    nlohmann::json entry{{"given", hex_of(v, scalar)},
                         {"exact_lower", json_exact(x.lower)},
                         {"exact_upper", json_exact(x.upper)},
                         {"exact_approx", approx(x.lower)},
                         {"ulp", json_exact(ulp_min)},
                         {"distance_ulps_approx", to_decimal(far / ulp_min, 6)},
                         {"status", proved ? "proved" : refuted ? "refuted" : "unknown"}};
    if (refuted) violated.push_back(c.given.size() == 1 ? where : where + "[" + std::to_string(i) + "]");
    entries.push_back(std::move(entry));
  }
  r.status = !violated.empty() ? Status::kRefuted : all_proved ? Status::kProved : Status::kUnknown;
  if (c.given.size() == 1) {
    r.witness = entries[0];
    r.witness.erase("status");
  } else {
    r.witness["entries"] = entries;
  }
  if (!violated.empty()) r.witness["violated"] = violated;
  return r;
}

std::vector<ObligationResult> prove_deployed(const std::vector<DeployedCoefficient>& coefficients,
                                             const std::string& scalar) {
  std::vector<ObligationResult> out;
  for (const DeployedCoefficient& c : coefficients) out.push_back(prove_deployed_coefficient(c, scalar));
  return out;
}

}  // namespace imsmc::proofs
