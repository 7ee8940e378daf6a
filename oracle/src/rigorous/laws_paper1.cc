// Enclosures of paper 1's PR-sector laws at the deployed coefficients ([P1 (47)], [P1 (38)],
// [P1 (39)]), as PrSectorDiscrete / PrSectorContinuous evaluate them in exact arithmetic.
//
// Inputs and coefficients are dyadic, so s = S x, F x, G x and delta^2 = x^T Delta x (the
// upper triangle, as the cores read it: Delta_ii x_i^2 + 2 Delta_ij x_i x_j) are computed
// exactly (ARF_PREC_EXACT). Every decision is then one of an exact dyadic number:
//   |s| <= delta          <=>  s^2 - max(delta^2, 0) <= 0
//   |s| <= alpha delta    <=>  s^2 - alpha^2 max(delta^2, 0) <= 0      (alpha >= 0)
// so these laws are never undecided and a tie is decided as the law states. Only delta =
// sqrt(max(delta^2, 0)) and, in the discrete law, u = -(F x + sign(s) kd delta) are balls.
#include <string>

#include "attempt.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle::rigorous {
namespace {

struct SectorQuantities {
  Ball s, lin, d2, d2_pos;   // S x, (F or G) x, x^T Delta x, max(x^T Delta x, 0): exact
  Sign outside, inner;       // signs of s^2 - d2_pos and s^2 - alpha^2 d2_pos: exact
};

SectorQuantities sector_quantities(const DeployedCoefficients& g, const SectorInput& in, const char* S,
                                   const char* lin, const char* Delta) {
  const std::size_t n = g.n;
  if (in.x.size() != n) {
    throw InputError("wrong_dimension", "x", "expected " + std::to_string(n) + " entries, got " + std::to_string(in.x.size()));
  }
  const double alpha = g.at("alpha");
  if (!(alpha >= 0)) throw InputError("invalid_value", g.name() + ".alpha", "the deployed alpha must be >= 0");
  const PrecisionScope exact(ARF_PREC_EXACT);
  SectorQuantities q;
  for (std::size_t i = 0; i < n; ++i) {
    const Ball xi(in.x[i]);
    q.s = q.s + coefficient(g, S, i) * xi;
    q.lin = q.lin + coefficient(g, lin, i) * xi;
    q.d2 = q.d2 + coefficient(g, Delta, i * n + i) * xi * xi;
    for (std::size_t j = i + 1; j < n; ++j) {
      q.d2 = q.d2 + Ball(2.0) * coefficient(g, Delta, i * n + j) * xi * Ball(in.x[j]);
    }
  }
  q.d2_pos = sign_of(q.d2) == Sign::kPositive ? q.d2 : Ball();
  const Ball s2 = q.s * q.s;
  q.outside = sign_of(s2 - q.d2_pos);
  q.inner = sign_of(s2 - Ball(alpha) * Ball(alpha) * q.d2_pos);
  return q;
}

bool positive_exact(Sign s) { return s == Sign::kPositive; }

}  // namespace

EnclosedStep enclose_pr_sector_discrete(const DeployedCoefficients& g, const SectorInput& in,
                                        const EncloseOptions& opt) {
  const SectorQuantities q = sector_quantities(g, in, "S_d", "F", "Delta_d");
  // in_sector: |s| <= delta. With hysteresis ([P1 (38)]): off inside |s| <= alpha delta,
  // kept in alpha delta < |s| <= delta, on outside.
  const bool in_sector = !positive_exact(q.outside);
  bool active = !in_sector;
  if (g.hysteresis && in_sector) active = positive_exact(q.inner) ? in.sigma_prev != 0 : false;
  const bool s_positive = positive_exact(sign_of(q.s));
  return enclose_adaptively(opt, [&] {
    Attempt a;
    const Ball delta = sqrt_pos(q.d2_pos);
    Ball u;
    if (active) {
      const Ball switching = coefficient(g, "kd_over_abs_sg") * delta;
      u = -(q.lin + (s_positive ? switching : -switching));
    }
    a.scalar("u", u);
    a.scalar("s", q.s);
    a.scalar("delta", delta);
    a.decision("in_sector", in_sector ? Decision::kTrue : Decision::kFalse);
    if (g.hysteresis) a.decision("sigma", active ? Decision::kTrue : Decision::kFalse);
    return a;
  });
}

EnclosedStep enclose_pr_sector_continuous(const DeployedCoefficients& g, const SectorInput& in,
                                          const EncloseOptions& opt) {
  const SectorQuantities q = sector_quantities(g, in, "S", "G", "Delta");
  // [P1 (38)]: outside |s| > delta -> sigma 1; inner |s| <= alpha delta -> sigma 0; else kept.
  std::string region = "outer";
  bool sigma = in.sigma_prev != 0;
  if (positive_exact(q.outside)) {
    region = "outside";
    sigma = true;
  } else if (!positive_exact(q.inner)) {
    region = "inner";
    sigma = false;
  }
  return enclose_adaptively(opt, [&] {
    Attempt a;
    a.scalar("u", sigma ? -q.lin : Ball());
    a.decision("sigma", sigma ? Decision::kTrue : Decision::kFalse);
    a.scalar("s", q.s);
    a.scalar("delta", sqrt_pos(q.d2_pos));
    a.region = region;
    return a;
  });
}

}  // namespace imsmc::oracle::rigorous
