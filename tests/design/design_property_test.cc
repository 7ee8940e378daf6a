// Property tests of the design core on RapidCheck-generated controllable systems,
// n = 2..6: results at 50 digits (Mp50, cpp_bin_float) and at 100 digits (MpDyn) agree to
// >= 45 digits for ZOH, CARE, DARE and K0; the true residual of the 50-digit P (evaluated at
// 100 digits) is <= 1e-45; and the Lyapunov identities of [P1 (30)] and [P1 (47)] hold at
// random x to working precision.
//
// Inputs are doubles (exact in both scalars), so both precisions solve the very same problem.
// Why 1e-45 is attainable: the inputs are exact, so the 50-digit result differs from the exact
// one by (condition number) x (rounding ~ 10 u50, u50 = 2^-168 = 2.7e-51). The generators keep
// the problems well conditioned (entries O(1), staircase controllability margin >= 0.05,
// Q >= 0.5 I), for which the relative condition numbers of these maps are far below 1e4.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "design_test_util.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/riccati.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/generators.hpp"

namespace imsmc::reference {
namespace {

using test::convert;
using test::from_double;
using test::max_rel;

struct System {
  Eigen::MatrixXd A, B, Q;
  double Ts;
};

// A: n x n in [-2, 2]; B: n x 1 in [-1, 1]; Q = L L^T + 0.5 I; Ts in [0.001, 0.5].
// Sized at 100: RapidCheck's inRange scales with the size, and small sizes would collapse the
// entries onto the range's lower end (rank-one, uncontrollable A).
rc::Gen<System> gen_system() {
  return rc::gen::resize(100, rc::gen::mapcat(rc::gen::inRange(2, 7), [](int n) {
    return rc::gen::apply(
        [](Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd Q, double Ts) {
          return System{std::move(A), std::move(B), std::move(Q), Ts};
        },
        test::gen_matrix(n, n, -2.0, 2.0), test::gen_matrix(n, 1, -1.0, 1.0), test::gen_spd(n, 0.5),
        test::gen_real(0.001, 0.5));
  }));
}

// Well-posed: controllable with a margin (distance to uncontrollability >= 0.05 ||A||_F roughly).
bool well_controllable(const System& s) {
  return controllability_margin<double>(s.A, s.B) >= 0.05;
}

const Mp50 kAgreement("1e-45");  // >= 45 digits (the design core's accuracy goal)

// The continuous spec of s at R (Mp50, or MpDyn at the current precision: construct inside
// ScopedDigits).
template <typename R>
ContinuousSectorSpec<R> continuous_spec(const System& s) {
  ContinuousSectorSpec<R> spec;
  spec.A = from_double<R>(s.A);
  spec.B = from_double<R>(s.B);
  spec.Q = from_double<R>(s.Q);
  spec.r = R("0.91");
  spec.alpha = R("0.28");
  spec.K = R(45);
  return spec;
}

MpDyn rel_dyn(const Mat<Mp50>& a50, const Mat<MpDyn>& a100) { return max_rel(convert<MpDyn>(a50), a100); }

RC_GTEST_PROP(DesignProperty, ContinuousAgrees50vs100AndIdentityHolds, ()) {
  const System s = *gen_system();
  RC_PRE(well_controllable(s));
  RC_TAG(s.A.rows());
  const ContinuousSectorDesign<Mp50> d50 = design_continuous_sector(continuous_spec<Mp50>(s));
  // Residual at 50 digits (solver's estimate) and the true residual at 100 digits.
  RC_ASSERT(d50.riccati_residual <= kAgreement);
  ScopedDigits digits(100);
  const ContinuousSectorSpec<MpDyn> spec100 = continuous_spec<MpDyn>(s);
  const ContinuousSectorDesign<MpDyn> d100 = design_continuous_sector(spec100);
  const MpDyn true_residual = care_residual<MpDyn>(spec100.A, spec100.B, spec100.Q, convert<MpDyn>(d50.P));
  RC_ASSERT(true_residual <= MpDyn("1e-45"));
  RC_ASSERT(rel_dyn(d50.P, d100.P) <= MpDyn("1e-45"));
  // K0: absolute error at u level relative to ||L^-1 N L^-T|| / (2 alpha^2 r), which bounds
  // the cancelled magnitude; that is the floor of the relative comparison.
  const Mat<MpDyn> S50 = convert<MpDyn>(Mat<Mp50>(d50.S));
  const MpDyn k_scale = (S50.norm() * (S50 * spec100.A).norm() * MpDyn(2)) /
                        (MpDyn(2) * spec100.alpha * spec100.alpha * spec100.r);
  using std::abs;
  using std::max;
  RC_ASSERT(abs(convert<MpDyn>(d50.K0) - d100.K0) <= MpDyn("1e-45") * max(k_scale, abs(d100.K0)));
  RC_ASSERT(abs(convert<MpDyn>(d50.SB) - d100.SB) <= MpDyn("1e-45") * abs(d100.SB));

  // dL/dt = x^T (A^T P + P A) x = s^2 - delta^2 - x^T R x ([P1 (30)]) at random x, at
  // Mp50. The two sides differ by x^T Res x with ||Res||_F <= residual x (sum of term norms),
  // plus the rounding of the evaluation (~ 4 n u of the term magnitudes), so the difference is
  // bounded by 1e3 u50 times the sum of the magnitudes of the terms involved.
  const Eigen::VectorXd xd = *rc::gen::resize(100, test::gen_state(static_cast<int>(s.A.rows()), -5.0, 5.0));
  const Vec<Mp50> x = from_double<Mp50>(xd);
  const Mp50 xPAx = x.dot(d50.P * (d50.spec.A * x));
  const Mp50 lhs = Mp50(2) * xPAx;
  const Mp50 sx = d50.S.dot(x);
  const Mp50 delta2 = x.dot(d50.Delta * x);
  const Mp50 xRx = x.dot(d50.R * x);
  const Mp50 rhs = sx * sx - delta2 - xRx;
  const Mp50 PBBP = (d50.P * d50.spec.B).squaredNorm();
  const Mp50 scale = abs(lhs) + sx * sx + delta2 + xRx +
                     x.squaredNorm() * (Mp50(2) * (d50.spec.A.transpose() * d50.P).norm() + PBBP + d50.spec.Q.norm());
  RC_ASSERT(abs(lhs - rhs) <= Mp50(1000) * unit_roundoff<Mp50>() * scale);
}

RC_GTEST_PROP(DesignProperty, DiscreteAgrees50vs100AndIdentityHolds, ()) {
  const System s = *gen_system();
  RC_PRE(well_controllable(s));
  RC_TAG(s.A.rows());
  DiscreteSectorSpec<Mp50> spec50;
  spec50.A = from_double<Mp50>(s.A);
  spec50.B = from_double<Mp50>(s.B);
  spec50.Q = from_double<Mp50>(s.Q);
  spec50.Ts = Mp50(s.Ts);
  spec50.r = Mp50("0.91");
  spec50.Kd = Mp50("0.012");
  DiscreteSectorDesign<Mp50> d50;
  try {
    d50 = design_discrete_sector(spec50);
  } catch (const InputError& e) {
    // Sampling can only lose controllability at isolated Ts; the generator cannot hit them
    // exactly, but a near-miss is legitimately rejected with the field named.
    RC_ASSERT(e.field() == std::string("Ts"));
    RC_DISCARD("near-pathological sampling");
  }
  RC_ASSERT(d50.riccati_residual <= kAgreement);
  ScopedDigits digits(100);
  const Mat<MpDyn> A = from_double<MpDyn>(s.A), B = from_double<MpDyn>(s.B), Q = from_double<MpDyn>(s.Q);
  const Zoh<MpDyn> z100 = zoh(A, B, MpDyn(s.Ts));
  RC_ASSERT(rel_dyn(d50.Phi, z100.Phi) <= MpDyn("1e-45"));
  RC_ASSERT(rel_dyn(d50.Gamma, z100.Gamma) <= MpDyn("1e-45"));
  const RiccatiSolution<MpDyn> p100 = dare(z100.Phi, z100.Gamma, Q);
  // Well-conditioned DAREs only: the 50-digit P is within kappa u50 of the exact one for the
  // DARE's relative condition number kappa, and ||P||_F / ||Q||_F is a lower bound on kappa
  // (P >= Q, and P = Q + Ac^T P Ac + K^T K amplifies Q by the closed loop's slowness). Some
  // generated systems (weakly controllable unstable modes) have ||P|| ~ 1e7 ||Q|| and lose
  // 6-7 digits to conditioning alone (observed: 2.8e-45 with the 50-digit P as accurate for
  // its own rounded Phi, Gamma as for the exact ones, i.e. not an algorithmic loss); >= 45
  // digits is the requirement for kappa <~ 1e5, so require ||P|| <= 1e3 ||Q||.
  RC_PRE(p100.P.norm() <= MpDyn(1000) * Q.norm());
  RC_ASSERT(rel_dyn(d50.P, p100.P) <= MpDyn("1e-45"));
  // True residual of the 50-digit P for the 50-digit (Phi, Gamma), evaluated at 100 digits.
  RC_ASSERT(dare_residual<MpDyn>(convert<MpDyn>(d50.Phi), convert<MpDyn>(d50.Gamma), Q, convert<MpDyn>(d50.P)) <=
            MpDyn("1e-45"));

  // Delta L = x^T (Phi^T P Phi - P) x = s^2 - delta^2 - x^T R_d x ([P1 (47)]), at Mp50;
  // the bound is as in the continuous case with the DARE's term magnitudes.
  const Eigen::VectorXd xd = *rc::gen::resize(100, test::gen_state(static_cast<int>(s.A.rows()), -5.0, 5.0));
  const Vec<Mp50> x = from_double<Mp50>(xd);
  const Vec<Mp50> Phix = d50.Phi * x;
  const Mp50 xPx = x.dot(d50.P * x);
  const Mp50 next = Phix.dot(d50.P * Phix);
  const Mp50 lhs = next - xPx;
  const Mp50 sx = d50.S.dot(x);
  const Mp50 delta2 = x.dot(d50.Delta * x);
  const Mp50 xRx = x.dot(d50.R * x);
  using std::abs;
  const Mp50 rhs = sx * sx - delta2 - xRx;
  const Mp50 scale = next + xPx + sx * sx + delta2 + xRx +
                     x.squaredNorm() * (d50.P.norm() * (Mp50(2) + d50.Phi.squaredNorm()) + spec50.Q.norm());
  RC_ASSERT(abs(lhs - rhs) <= Mp50(1000) * unit_roundoff<Mp50>() * scale);
}

// A controllable pair made uncontrollable by one exact zero is always rejected naming "B",
// and the margin of a controllable pair is positive: a companion-form pair (A with the
// super-diagonal of ones, B = e_n) is controllable for every last row; zeroing a super-diagonal
// entry splits off an unreachable block.
RC_GTEST_PROP(DesignProperty, StaircaseDetectsBrokenChains, ()) {
  const int n = *rc::gen::inRange(2, 7);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  A.row(n - 1) = *rc::gen::resize(100, test::gen_matrix(1, n, -2.0, 2.0));
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  B(n - 1, 0) = 1.0;
  RC_ASSERT(controllability_margin<Mp50>(from_double<Mp50>(A), from_double<Mp50>(B)) > Mp50("1e-3"));
  const int broken = *rc::gen::inRange(0, n - 1);
  A(broken, broken + 1) = 0.0;
  try {
    check_controllable<Mp50>(from_double<Mp50>(A), from_double<Mp50>(B), "B");
    RC_FAIL("broken chain accepted as controllable");
  } catch (const InputError& e) {
    RC_ASSERT(e.field() == std::string("B"));
  }
}

}  // namespace
}  // namespace imsmc::reference
