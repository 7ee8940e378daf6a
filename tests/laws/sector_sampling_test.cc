// Paper 1 sec. 5.1's claims on the discrete sector S_d = {|S_d x| <= delta(x)} of the DARE
// design ([P1 (47)]) against the continuous sector S = {|S x| <= delta(x)} of the CARE design
// ([P1 (30)]), both with the same Q, r and so the same delta^2 = x^T r Q x.
//
// Each sector is fixed by one vector: with r Q = L L^T and y = L^T x, x is in the sector of the
// row S iff (w . y)^2 <= |y|^2, w = L^{-1} S^T. So
//   - the distance of the sectors is gap = |w_d - w_c| / |w_c|;
//   - S_d is inside S iff max {(w_c . y)^2 : |y| = 1, (w_d . y)^2 <= 1} <= 1. The maximum lies in
//     span{w_c, w_d}: with y = cos t e1 + sin t e2, e1 = w_d/|w_d|, w_c = a1 e1 + a2 e2, the
//     constraint is |cos t| <= c0 = 1/|w_d|, and the maximum is |w_c|^2 when w_c's direction is
//     feasible (or |w_d| <= 1), else (|a1| c0 + |a2| sqrt(1 - c0^2))^2 on the boundary.
//   excess = that maximum - 1 (<= 0: contained).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/generators.hpp"

namespace imsmc::test::laws {
namespace {

using reference::Mat;
using reference::Mp50;
using reference::Vec;

struct Spec {
  Mat<Mp50> A, B, Q;
  Mp50 r;
};

/// The two designs of one spec at one Ts, and their sector vectors w = L^{-1} S^T.
struct SectorPair {
  reference::ContinuousSectorDesign<Mp50> continuous;
  reference::DiscreteSectorDesign<Mp50> discrete;
  Vec<Mp50> w_c, w_d;
};

SectorPair sectors(const Spec& s, const Mp50& Ts) {
  const reference::ContinuousSectorSpec<Mp50> c{s.A, s.B, s.Q, s.r, Mp50("0.5"), Mp50(1)};
  const reference::DiscreteSectorSpec<Mp50> d{s.A, s.B, s.Q, Ts, s.r, Mp50(0), std::nullopt};
  SectorPair p{reference::design_continuous_sector(c), reference::design_discrete_sector(d), {}, {}};
  const Eigen::LLT<Mat<Mp50>> llt(p.continuous.Delta);  // r Q = L L^T
  p.w_c = llt.matrixL().solve(Vec<Mp50>(p.continuous.S.transpose()));
  p.w_d = llt.matrixL().solve(Vec<Mp50>(p.discrete.S.transpose()));
  return p;
}

Mp50 gap(const SectorPair& p) { return (p.w_d - p.w_c).norm() / p.w_c.norm(); }

/// The maximiser of (a . y)^2 over |y| = 1 with (b . y)^2 <= (1 - eta)^2 when it lies on that
/// boundary, as coordinates (cos t, sin t) in the basis e1 = b/|b|, e2 (a = a1 e1 + a2 e2, a2 >= 0).
struct Witness {
  Mp50 value;  ///< (a . y)^2 at the maximiser
  Vec<Mp50> y;
};

Witness constrained_max(const Vec<Mp50>& a, const Vec<Mp50>& b, const Mp50& eta) {
  using std::abs;
  using std::sqrt;
  const Mp50 nb = b.norm();
  const Vec<Mp50> e1 = b / nb;
  const Mp50 a1 = a.dot(e1);
  const Vec<Mp50> rest = a - a1 * e1;
  const Mp50 a2 = rest.norm();
  const Mp50 c0 = (1 - eta) / nb;
  if (nb <= 1 - eta || abs(a1) / a.norm() <= c0) return {a.squaredNorm(), a / a.norm()};  // a's direction is feasible
  const Mp50 cos_t = a1 < 0 ? Mp50(-c0) : c0;
  const Mp50 sin_t = sqrt(Mp50(1 - c0 * c0));
  const Vec<Mp50> y = cos_t * e1 + (a2 > 0 ? Vec<Mp50>(sin_t * rest / a2) : Vec<Mp50>(Vec<Mp50>::Zero(a.size())));
  const Mp50 m = abs(a1) * c0 + a2 * sin_t;
  return {m * m, y};
}

/// max {(a . y)^2 : |y| = 1, (b . y)^2 <= 1} - 1: <= 0 iff the sector of b lies in that of a.
Mp50 excess(const Vec<Mp50>& a, const Vec<Mp50>& b) { return constrained_max(a, b, Mp50(0)).value - 1; }

Spec paper_spec() {  // [P1 (6)] with the defaults, Q = 100 I, r = 0.91 ([P1 defaults])
  Spec s;
  s.A = Mat<Mp50>(2, 2);
  s.A << 0, 1, 0, Mp50("-0.1");
  s.B = Mat<Mp50>(2, 1);
  s.B << 0, Mp50("182.655");
  s.Q = Mat<Mp50>::Identity(2, 2) * 100;
  s.r = Mp50("0.91");
  return s;
}

// The test's own containment oracle on pairs whose answer is known: a sector is inside itself
// (excess 0), the sector of 2a (narrower) is inside that of a, the sector of a/2 (wider) is not.
TEST(SectorSampling, ExcessDecidesContainmentOnKnownPairs) {
  Vec<Mp50> a(3);
  a << 3, -1, 2;
  using std::abs;
  EXPECT_LE(abs(excess(a, a)), Mp50("1e-45"));
  EXPECT_LT(excess(a, Vec<Mp50>(2 * a)), 0);
  EXPECT_GT(excess(a, Vec<Mp50>(a / 2)), 0);
  Vec<Mp50> b(3);
  b << 3, -1, 2.2;  // a slight rotation: neither contains the other
  EXPECT_GT(excess(a, b), 0);
  EXPECT_GT(excess(b, a), 0);
}

/// x = L^{-T} y for the maximiser y of (w_out . y)^2 just inside the sector of w_in: a state in
/// the sector of w_in and, when the excess is positive, outside the sector of w_out.
Vec<Mp50> witness_state(const SectorPair& p, const Vec<Mp50>& w_out, const Vec<Mp50>& w_in) {
  const Witness w = constrained_max(w_out, w_in, Mp50("1e-9"));
  const Eigen::LLT<Mat<Mp50>> llt(p.continuous.Delta);
  return llt.matrixU().solve(w.y);
}

// Sec. 5.1 says the discrete sector is a subset of the continuous one. On the paper's own design
// it is not, at any Ts: a state inside S_d but outside S exists (and one inside S outside S_d),
// shown by the laws' own membership tests, with margins far above rounding. What does hold: S_d is
// narrower (|w_d| > |w_c|: a smaller share of directions) and the violation shrinks with Ts.
TEST(SectorSampling, PaperDesignDiscreteSectorIsNotInsideTheContinuousOne) {
  const Spec s = paper_spec();
  for (const char* ts : {"0.01", "0.001", "0.0001"}) {
    const auto p = sectors(s, Mp50(ts));
    EXPECT_GT(excess(p.w_c, p.w_d), Mp50("1e-6")) << "Ts " << ts;  // S_d not inside S
    EXPECT_GT(excess(p.w_d, p.w_c), Mp50("1e-6")) << "Ts " << ts;  // S not inside S_d
    EXPECT_GT(p.w_d.norm(), p.w_c.norm()) << "Ts " << ts;          // S_d narrower
    const Vec<Mp50> x = witness_state(p, p.w_c, p.w_d);
    const auto in_d = reference::pr_sector_discrete_step(p.discrete, x);
    const auto in_c = reference::pr_sector_continuous_step(p.continuous, x, 0);
    EXPECT_TRUE(in_d.in_sector) << "Ts " << ts;
    EXPECT_LT(in_d.margin_sector, 0) << "Ts " << ts;
    EXPECT_EQ(in_c.region, reference::SectorRegion::kOutside) << "Ts " << ts;
    EXPECT_GT(in_c.margin_sector, Mp50("1e-30") * in_c.delta) << "Ts " << ts;
  }
}

// The rate: on the paper's design, for Ts = 1e-4 2^-k (k = 0..8, inside the asymptotic range
// Ts SB << 1, SB = 1827), the gap halves with Ts: the local order log2(gap(Ts)/gap(Ts/2)) is
// 1 within 0.05, and so is the order of the containment excess. Measured: gap/Ts -> 0.318 s^-1.
TEST(SectorSampling, PaperDesignGapShrinksLikeTs) {
  const Spec s = paper_spec();
  Mp50 previous_gap, previous_excess;
  for (int k = 0; k <= 8; ++k) {
    const Mp50 Ts = Mp50("1e-4") / pow(Mp50(2), k);
    const auto p = sectors(s, Ts);
    const Mp50 g = gap(p), e = excess(p.w_c, p.w_d);
    if (k > 0) {
      using std::log2;
      const Mp50 order = log2(previous_gap / g);
      const Mp50 excess_order = log2(previous_excess / e);
      EXPECT_NEAR(static_cast<double>(order), 1.0, 0.05) << "k = " << k;
      EXPECT_NEAR(static_cast<double>(excess_order), 1.0, 0.05) << "k = " << k;
    }
    EXPECT_NEAR(static_cast<double>(g / Ts), 0.318, 0.02) << "k = " << k;
    previous_gap = g;
    previous_excess = e;
  }
}

// Generated designs (n = 2, 3; Ts in [0.001, 0.05]): the sectors approach each other like Ts (a
// tenfold smaller Ts shrinks the gap at least fivefold; first order is tenfold, the slack covers
// the second-order term at the largest Ts), and the containment excess, where positive, is bounded
// by the gap (it is not monotone in Ts before the asymptotic range: it can cross zero).
// Containment itself is only tagged: it fails on about half of the designs.
RC_GTEST_PROP(SectorSamplingProp, DiscreteSectorApproachesTheContinuousOne, ()) {
  const int n = *full_range(rc::gen::inRange(2, 4));
  Spec s;
  s.A = (*full_range(gen_matrix(n, n, -3.0, 3.0))).cast<Mp50>();
  s.B = (*full_range(gen_matrix(n, 1, -2.0, 2.0))).cast<Mp50>();
  s.Q = (*full_range(gen_spd(n, 0.2))).cast<Mp50>();
  s.r = Mp50(*full_range(gen_real(0.1, 0.95)));
  const Mp50 Ts(*full_range(gen_real(0.001, 0.05)));
  std::optional<SectorPair> coarse, fine;
  try {
    coarse = sectors(s, Ts);
    fine = sectors(s, Ts / 10);
  } catch (const InputError& e) {  // uncontrollable pairs
    RC_DISCARD(e.what());
  } catch (const NumericalError& e) {
    RC_DISCARD(e.what());
  }
  RC_ASSERT(gap(*fine) <= gap(*coarse) / 5);
  // The containment excess is bounded by the distance of the sector vectors: for |w_d . y| <= 1,
  // |y| = 1, (w_c . y)^2 <= (1 + |w_c - w_d|)^2; so it vanishes with the gap, like Ts.
  const Mp50 e_coarse = excess(coarse->w_c, coarse->w_d);
  for (const SectorPair* p : {&*coarse, &*fine}) {
    const Mp50 dw = (p->w_c - p->w_d).norm();
    RC_ASSERT(excess(p->w_c, p->w_d) <= 2 * dw + dw * dw + Mp50("1e-40"));
  }
  RC_TAG(e_coarse <= 0 ? "S_d inside S" : "S_d not inside S");
  RC_TAG(coarse->w_d.norm() >= coarse->w_c.norm() ? "S_d narrower" : "S_d wider");
}

}  // namespace
}  // namespace imsmc::test::laws
