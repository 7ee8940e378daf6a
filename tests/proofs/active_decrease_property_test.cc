// Lyapunov decrease where the paper-1 laws act, on GENERATED designs (random controllable (A, B),
// Q > 0, r, Ts, K_d run through the reference design core at Mp50):
//  - discrete law [P1 (47)] (the design rounded once to double, as deployed): Delta L = L(x_{k+1}) - L(x_k) under the reference law at active
//    states (|s_k| > delta_k) against (a) Young's bound, transcribed here independently of the
//    prover, and (b) the verdict of pr_discrete.active_decrease: proved => Delta L <= -eps x^T R x
//    at every drawn active state; refuted => the witness state increases L under the reference law;
//  - the sampled continuous law [P1 (39)] (u = -G x held over Ts, exact ZOH): Delta L against the
//    Taylor bound derived below.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "imsmc/proofs/matrix_exp.hpp"
#include "imsmc/proofs/obligations.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/generators.hpp"
#include "support/sector_generators.hpp"

namespace imsmc::test::proofs_props {
namespace {

using proofs::Rational;
using reference::Mat;
using reference::Mp50;
using reference::Vec;

const Mp50 kRound("1e-44");  // ~2e6 unit roundoffs of Mp50


proofs::Matrix exact(const Mat<Mp50>& M) {
  proofs::Matrix out(static_cast<std::size_t>(M.rows()), static_cast<std::size_t>(M.cols()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) = reference::to_rational(M(i, j));
  return out;
}

/// Uniform states and states on the design's sector and band edges (sector_generators.hpp).
template <typename Design>
Vec<Mp50> gen_state(const Design& d) {
  return gen_sector_state(d);
}

// ---------------------------------------------------------------------------------------------
// Discrete law

// The design as a firmware would hold it: every matrix rounded once to double (the laws and
// the obligation then work on the same numbers, and the exact arithmetic stays short).
reference::DiscreteSectorDesign<Mp50> deployed_in_double(reference::DiscreteSectorDesign<Mp50> d) {
  auto round = [](Mat<Mp50>& M) { M = M.cast<double>().cast<Mp50>(); };
  round(d.Phi);
  round(d.Gamma);
  round(d.P);
  round(d.Delta);
  round(d.R);
  Mat<Mp50> S = d.S;
  round(S);
  d.S = S;
  d.SGamma = (d.S * d.Gamma).value();  // exact at Mp50 for these doubles (n <= 3 products)
  return d;
}

reference::DiscreteSectorDesign<Mp50> gen_discrete_design() {
  return design_or_discard(
      [] { return deployed_in_double(reference::design_discrete_sector(gen_discrete_sector_spec())); });
}

// The obligation's inputs, exactly the design's Mp50 values; the law's F and kappa are formed
// exactly from them as production's PrSectorDiscreteGains defines them.
proofs::DiscreteSectorCertificateInput discrete_input(const reference::DiscreteSectorDesign<Mp50>& d,
                                                      const Rational& eps) {
  proofs::DiscreteSectorCertificateInput in;
  in.Phi = exact(d.Phi);
  in.Gamma = exact(d.Gamma);
  in.P = exact(d.P);
  in.S = exact(Mat<Mp50>(d.S));
  in.Delta = exact(d.Delta);
  in.R = exact(d.R);
  in.eps = eps;
  in.plant = proofs::DiscreteSectorCertificateInput::Plant{exact(d.spec.A), exact(d.spec.B),
                                                           reference::to_rational(d.spec.Ts),
                                                           exact(d.spec.Q), reference::to_rational(d.spec.r)};
  in.Phi_gap_bound = proofs::phi_gap_bound(in.plant->A, in.plant->Ts, in.Phi);
  const Rational SG = (in.S * in.Gamma)(0, 0);
  in.F = (1 / SG) * (in.S * in.Phi);
  in.kd_over_abs_sg = reference::to_rational(d.spec.Kd) / (SG > 0 ? SG : -SG);
  return in;
}

struct DiscreteStep {
  Mp50 dL, s, delta;
  bool active;
};

DiscreteStep discrete_step(const reference::DiscreteSectorDesign<Mp50>& d, const Vec<Mp50>& x) {
  const auto step = reference::pr_sector_discrete_step(d, x);
  const Vec<Mp50> x_next = d.Phi * x + d.Gamma * step.u;
  return {quad(d.P, x_next) - quad(d.P, x), step.s, step.delta, step.sigma == 1};
}

Mp50 discrete_tol(const reference::DiscreteSectorDesign<Mp50>& d, const Vec<Mp50>& x) {
  const Vec<Mp50> x_next = d.Phi * x;
  const Mp50 n = Mp50(d.P.rows());
  return kRound * n * n * max_abs(d.P) * (Mp50(1) + max_abs(d.Phi) + max_abs(d.Gamma)) *
         (Mp50(1) + max_abs(d.Phi) + max_abs(d.Gamma) + d.spec.Kd) * (x.squaredNorm() + x_next.squaredNorm());
}

// Young's bound, from the law's algebra (independent of the prover's code): with
// A_c = Phi - Gamma F, m = A_c^T P Gamma, g = Gamma^T P Gamma, kappa = K_d/|S Gamma|, sigma = sign(s):
//   Delta L = x^T (A_c^T P A_c - P) x - 2 kappa sigma delta m^T x + kappa^2 g delta^2
//          <= x^T (A_c^T P A_c - P) x + kappa (theta (m^T x)^2 + delta^2/theta) + kappa^2 g delta^2.
Mp50 young_bound(const reference::DiscreteSectorDesign<Mp50>& d, const Vec<Mp50>& x, const Mp50& theta) {
  using std::abs;
  const Mat<Mp50> F = (d.S * d.Phi) / d.SGamma;
  const Mat<Mp50> Ac = d.Phi - d.Gamma * F;
  const Vec<Mp50> m = Ac.transpose() * d.P * d.Gamma;
  const Mp50 g = (d.Gamma.transpose() * d.P * d.Gamma).value();
  const Mp50 kappa = d.spec.Kd / abs(d.SGamma);
  const Mp50 mx = m.dot(x), delta2 = quad(d.Delta, x);
  return quad(Ac.transpose() * d.P * Ac - d.P, x) + kappa * (theta * mx * mx + delta2 / theta) +
         kappa * kappa * g * delta2;
}

RC_GTEST_PROP(ActiveDecrease, DiscreteLawAgreesWithItsObligation, ()) {
  const auto d = gen_discrete_design();
  const Rational eps = proofs::exact_text("1e-6");
  const proofs::ObligationResult r = proofs::prove_discrete_active_decrease(discrete_input(d, eps));
  RC_TAG(proofs::to_string(r.status));
  const Mp50 eps_mp("1e-6");
  for (int k = 0; k < 8; ++k) {
    const Vec<Mp50> x = gen_state(d);
    const DiscreteStep step = discrete_step(d, x);
    if (!step.active) continue;
    const Mp50 tol = discrete_tol(d, x);
    for (const Mp50& theta : {Mp50("0.25"), Mp50(1), Mp50(8)}) RC_ASSERT(step.dL <= young_bound(d, x, theta) + tol);
    if (r.status == proofs::Status::kProved) RC_ASSERT(step.dL <= -eps_mp * quad(d.R, x) + tol);
  }
  if (r.status == proofs::Status::kRefuted && r.witness.contains("x")) {
    Vec<Mp50> x(d.spec.A.rows());
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x(i) = reference::from_rational<Mp50>(proofs::exact_text(r.witness["x"][static_cast<std::size_t>(i)].get<std::string>()));
    const DiscreteStep step = discrete_step(d, x);
    RC_ASSERT(step.active);
    RC_ASSERT(step.dL + eps_mp * quad(d.R, x) > -discrete_tol(d, x));
  }
}

// A sector spec with paper 1's design model ([P1 defaults]): A = [[0, 1], [0, -0.1]],
// B = [0, 182.655]^T; the rest is the caller's.
template <typename Spec>
Spec paper1_plant() {
  Spec spec;
  spec.A = Mat<Mp50>(2, 2);
  spec.A << Mp50(0), Mp50(1), Mp50(0), Mp50("-0.1");
  spec.B = Mat<Mp50>(2, 1);
  spec.B << Mp50(0), Mp50("182.655");
  return spec;
}

// Paper 1's discrete design (Q = 100 I, r = 0.91, K_d = 0.012, Ts = 0.01): L decreases at every
// active state of a direction grid, and the obligation proves it.
TEST(ActiveDecrease, PaperOneDiscreteDesignDecreasesOnEveryActiveDirection) {
  auto spec = paper1_plant<reference::DiscreteSectorSpec<Mp50>>();
  spec.Q = Mat<Mp50>::Identity(2, 2) * Mp50(100);
  spec.Ts = Mp50("0.01");
  spec.r = Mp50("0.91");
  spec.Kd = Mp50("0.012");
  const auto d = deployed_in_double(reference::design_discrete_sector(spec));
  EXPECT_EQ(proofs::prove_discrete_active_decrease(discrete_input(d, proofs::exact_text("1e-6"))).status,
            proofs::Status::kProved);
  int active = 0;
  for (int j = 0; j < 360; ++j) {
    const double angle = 3.14159265358979 * j / 360.0;
    const Vec<Mp50> x = Vec<Mp50>(Eigen::Vector2d(std::cos(angle), std::sin(angle)).cast<Mp50>());
    const DiscreteStep step = discrete_step(d, x);
    if (!step.active) continue;
    ++active;
    EXPECT_LT(step.dL, -Mp50("1e-6") * quad(d.R, x)) << "angle " << angle;
  }
  EXPECT_GT(active, 100);  // most directions lie outside the thin sector around s = 0
}


// ---------------------------------------------------------------------------------------------
// Sampled continuous law: u_k = -G x_k held over [kTs, (k+1)Ts) on the exact plant (6).
//
// Bound (derived here). With u_k = -G x_k constant, x(Ts) = Phi x_k + Gamma u_k and
// Phi - Gamma G = I + Psi N exactly, where N = A - B G and Psi = int_0^Ts e^{A t} dt
// (Phi = I + Psi A, Gamma = Psi B). So with v0 = N x_k (= x'(0)) and P symmetric:
//   Delta L = 2 x_k^T P Psi v0 + v0^T Psi^T P Psi v0.
// Write Psi = Ts I + D and measure in the P-norm |y|_P = sqrt(y^T P y): ||D||_P <= psi2 :=
// (e^{a Ts} - 1 - a Ts)/a for any a >= ||A||_P (the series sum_{k>=2} A^{k-1} Ts^k/k!), so
//   Delta L <= Ts L'(0) + Ts^2 |v0|_P^2 + 2 psi2 |x_k|_P |v0|_P + (2 Ts psi2 + psi2^2) |v0|_P^2,
// with L'(0) = 2 x_k^T P v0 = x_k^T (A^T P + P A - P B G - G^T B^T P) x_k the continuous rate.
// The first two terms are exact; the rest is O(a Ts^2). L decreases between samples whenever
// the right-hand side is < 0, roughly Ts < |L'(0)| / |v0|_P^2. With P = L L^T,
// ||A||_P = ||L^T A L^{-T}||_2 <= ||L^T A L^{-T}||_F =: a.
struct SampledStep {
  Mp50 dL, bound, tol;
};

SampledStep sampled_step(const reference::ContinuousSectorDesign<Mp50>& d, const Vec<Mp50>& x, const Mp50& Ts,
                         const Mp50& u) {
  using std::exp;
  using std::sqrt;
  const Mat<Mp50>& A = d.spec.A;
  const auto zoh = reference::zoh(A, d.spec.B, Ts);
  const Vec<Mp50> x1 = zoh.Phi * x + zoh.Gamma * u;
  const Vec<Mp50> v0 = A * x + d.spec.B * u;
  const Mat<Mp50> L = d.P.llt().matrixL();
  const Mat<Mp50> LtA = L.transpose() * A;
  const Mat<Mp50> M = L.transpose().triangularView<Eigen::Upper>().solve<Eigen::OnTheRight>(LtA);  // L^T A L^{-T}
  const Mp50 a = M.norm() + Mp50("1e-30");  // > 0, >= ||A||_P
  const Mp50 psi2 = (exp(a * Ts) - Mp50(1) - a * Ts) / a;
  const Mp50 x_P = sqrt(quad(d.P, x)), v_P2 = quad(d.P, v0);
  const Mp50 bound = Ts * Mp50(2) * x.dot(d.P * v0) + Ts * Ts * v_P2 + Mp50(2) * psi2 * x_P * sqrt(v_P2) +
                     (Mp50(2) * Ts * psi2 + psi2 * psi2) * v_P2;
  const Mp50 n = Mp50(A.rows());
  const Mp50 tol = kRound * n * n * max_abs(d.P) * (Mp50(1) + max_abs(zoh.Phi) + max_abs(zoh.Gamma)) *
                   (x.squaredNorm() + x1.squaredNorm() + u * u + v0.squaredNorm());
  return {quad(d.P, x1) - quad(d.P, x), bound, tol};
}

reference::ContinuousSectorDesign<Mp50> gen_continuous_design() {
  auto d = design_or_discard([] { return reference::design_continuous_sector(gen_continuous_sector_spec()); });
  d.spec.K = d.K_min * Mp50(*full_range(gen_real(1.01, 4.0)));  // the certified range K > K_min
  d.K_ok = true;
  return d;
}

RC_GTEST_PROP(ActiveDecrease, SampledContinuousLawStaysWithinItsTaylorBound, ()) {
  const auto d = gen_continuous_design();
  const Mp50 Ts = Mp50(std::pow(10.0, *full_range(gen_real(-4.0, -1.0))));  // 1e-4 .. 0.1 s
  const Vec<Mp50> x = gen_state(d);
  const auto step = reference::pr_sector_continuous_step(d, x, 1);
  RC_PRE(step.sigma == 1);
  const SampledStep r = sampled_step(d, x, Ts, step.u);
  RC_TAG(r.bound < 0 ? "bound certifies the decrease" : "bound too weak at this Ts");
  RC_ASSERT(r.dL <= r.bound + r.tol);
  if (r.bound < -r.tol) RC_ASSERT(r.dL < Mp50(0));
}

// Paper 1's certified continuous configuration (Q = diag(1, 0.1), K = 45, alpha = 0.28,
// r = 0.91) sampled at its Ts = 0.01 s: between samples L decreases at every active direction
// of a grid, and stays within the bound.
TEST(ActiveDecrease, PaperOneSampledContinuousLawDecreasesBetweenSamples) {
  auto spec = paper1_plant<reference::ContinuousSectorSpec<Mp50>>();
  spec.Q = Mat<Mp50>(2, 2);
  spec.Q << Mp50(1), Mp50(0), Mp50(0), Mp50("0.1");
  spec.r = Mp50("0.91");
  spec.alpha = Mp50("0.28");
  spec.K = Mp50(45);
  const auto d = reference::design_continuous_sector(spec);
  int active = 0, certified = 0;
  for (int j = 0; j < 360; ++j) {
    const double angle = 3.14159265358979 * j / 360.0;
    const Vec<Mp50> x = Vec<Mp50>(Eigen::Vector2d(std::cos(angle), std::sin(angle)).cast<Mp50>());
    const auto step = reference::pr_sector_continuous_step(d, x, 1);
    if (step.sigma != 1) continue;
    ++active;
    const SampledStep r = sampled_step(d, x, Mp50("0.01"), step.u);
    EXPECT_LE(r.dL, r.bound + r.tol) << "angle " << angle;
    EXPECT_LT(r.dL, Mp50(0)) << "angle " << angle;
    if (r.bound < 0) ++certified;
  }
  EXPECT_GT(active, 100);
  EXPECT_EQ(certified, active);  // the bound itself proves the decrease on every direction
}

}  // namespace
}  // namespace imsmc::test::proofs_props
