// Properties of the general PR-sliding sector ([P1 (11)-(24)]) at Mp50 over generated A, P > 0
// and C (R = C^T C), n in 1..4, and its special case, the simplified sector of the Riccati
// design ([P1 (30)]).
//
// Tolerances, with u = 2^-p the unit roundoff of Mp50 (about 1e-50): the eigensolver
// (Householder tridiagonalisation + implicit QR) returns U orthonormal to c n u and
// U diag(r) U^T = Omega + E with ||E|| <= c n u ||Omega||, c a small constant; forming
// P_i = sum_k d_k U_ik U_jk adds n u ||Omega||. Hence, with the generous c = 64:
//   ||P1 - P2 - Omega||_F       <= 64 n u ||Omega||_F
//   lambda_min(P_i)             >= -64 n u ||Omega||_F
//   ||P1 P2||_F                 <= 64 n u ||P1||_F ||P2||_F  (P1 P2 = U D1 (U^T U - I) D2 U^T + rounding)
// and a quadratic form of a matrix M at x is off by at most 64 n u ||M||_F |x|^2.
// Generated inputs are exact doubles: P = L L^T + 0.2 I and R = C^T C are formed in double
// without rounding (entries on a 2^-19 grid, at most 4 terms of 40 bits each).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/general_sector.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/generators.hpp"
#include "support/sector_generators.hpp"

namespace imsmc::test::laws {
namespace {

using reference::Mat;
using reference::Mp50;
using reference::Vec;

Mp50 rounding(Eigen::Index n) { return Mp50(64) * Mp50(static_cast<int>(n)) * reference::unit_roundoff<Mp50>(); }
Mp50 lambda_min(const Mat<Mp50>& M) {
  return Eigen::SelfAdjointEigenSolver<Mat<Mp50>>(M, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

struct Inputs {
  Mat<Mp50> A, P, R;
};

Inputs gen_inputs() {
  const int n = *full_range(rc::gen::inRange(1, 5));
  const int l = *full_range(rc::gen::inRange(1, n + 1));
  const Eigen::MatrixXd L = *full_range(gen_matrix(n, n, -1.0, 1.0));
  const Eigen::MatrixXd C = *full_range(gen_matrix(l, n, -1.0, 1.0));
  const Eigen::MatrixXd P = L * L.transpose() + 0.2 * Eigen::MatrixXd::Identity(n, n);  // exact
  const Eigen::MatrixXd R = C.transpose() * C;                                            // exact
  return {(*full_range(gen_matrix(n, n, -3.0, 3.0))).cast<Mp50>(), P.cast<Mp50>(), R.cast<Mp50>()};
}

RC_GTEST_PROP(GeneralSectorProp, SplitIsExactUpToRounding, ()) {
  const Inputs in = gen_inputs();
  const auto s = reference::general_sector(in.A, in.P, in.R);
  const Eigen::Index n = in.A.rows();
  const Mp50 tol = rounding(n) * s.Omega.norm();
  // Omega is A^T P + P A + R (16), formed here independently
  RC_ASSERT((s.Omega - (in.A.transpose() * in.P + in.P * in.A + in.R)).norm() <= tol);
  RC_ASSERT((s.P1 - s.P2 - s.Omega).norm() <= tol);                                 // (24)
  RC_ASSERT(lambda_min(s.P1) >= -tol);                                               // (22)
  RC_ASSERT(lambda_min(s.P2) >= -tol);
  RC_ASSERT((s.P1 * s.P2).norm() <= rounding(n) * s.P1.norm() * s.P2.norm());
  RC_ASSERT(s.P1 == s.P1.transpose());  // exactly symmetric by construction
  RC_ASSERT(s.P2 == s.P2.transpose());
  for (Eigen::Index i = 0; i + 1 < n; ++i) RC_ASSERT(s.eigenvalues(i) <= s.eigenvalues(i + 1));
  RC_TAG(s.eigenvalues(n - 1) > 0 ? (s.eigenvalues(0) < 0 ? "indefinite" : "Omega >= 0") : "Omega <= 0");
}

// Membership by (13) equals the defining inequality (11), x^T (A^T P + P A) x <= -x^T R x, computed
// directly from A, P, R: the two differ by rounding only, and decide alike outside that band.
RC_GTEST_PROP(GeneralSectorProp, MembershipEqualsInequality11, ()) {
  const Inputs in = gen_inputs();
  const auto s = reference::general_sector(in.A, in.P, in.R);
  const Eigen::Index n = in.A.rows();
  const Vec<Mp50> x = (*full_range(gen_state(static_cast<int>(n), -2.0, 2.0))).cast<Mp50>();
  const auto point = reference::general_sector_point(s, x);
  const Mp50 lhs = Mp50(2) * x.dot(in.P * (in.A * x)) + quad(in.R, x);  // x^T(A^T P + P A)x + x^T R x
  const Mp50 tol = rounding(n) * (s.Omega.norm() + Mp50(2) * in.P.norm() * in.A.norm() + in.R.norm()) * x.squaredNorm();
  using std::abs;
  RC_ASSERT(abs((point.s2 - point.delta2) - lhs) <= tol);
  RC_ASSERT(point.s2 >= -tol);
  RC_ASSERT(point.delta2 >= -tol);
  if (abs(lhs) > Mp50(2) * tol) RC_ASSERT(point.in_sector == (lhs <= 0));
  RC_TAG(point.in_sector ? "in S" : "outside S");
}

/// A continuous Riccati design with n in {2, 3}; uncontrollable pairs are discarded.
reference::ContinuousSectorDesign<Mp50> gen_riccati_design() {
  const int n = *full_range(rc::gen::inRange(2, 4));
  reference::ContinuousSectorSpec<Mp50> spec;
  spec.A = (*full_range(gen_matrix(n, n, -3.0, 3.0))).cast<Mp50>();
  spec.B = (*full_range(gen_matrix(n, 1, -2.0, 2.0))).cast<Mp50>();
  spec.Q = (*full_range(gen_spd(n, 0.2))).cast<Mp50>();
  spec.r = Mp50(*full_range(gen_real(0.1, 0.95)));
  spec.alpha = Mp50("0.5");
  spec.K = Mp50(1);
  try {
    return reference::design_continuous_sector(spec);
  } catch (const InputError& e) {
    RC_DISCARD(e.what());
  } catch (const NumericalError& e) {
    RC_DISCARD(e.what());
  }
  throw std::logic_error("unreachable");
}

// With P of the CARE (30) and R = (1 - r) Q, Omega = P B B^T P - Q + R = S^T S - Delta (up to the
// CARE residual E = A^T P + P A - P B B^T P + Q, formed here): the general sector is the
// simplified sector {|s| <= delta} (33), Omega has at most one eigenvalue above -lambda_min(Delta)
// (rank-one S^T S minus Delta > 0, by interlacing), and membership agrees with the law's region.
RC_GTEST_PROP(GeneralSectorProp, RiccatiDesignGivesTheSimplifiedSector, ()) {
  const auto d = gen_riccati_design();
  const auto& A = d.spec.A;
  const Eigen::Index n = A.rows();
  const auto s = reference::general_sector(A, d.P, d.R);
  const Mat<Mp50> E = A.transpose() * d.P + d.P * A - d.P * d.spec.B * d.spec.B.transpose() * d.P + d.spec.Q;
  const Mat<Mp50> simplified = d.S.transpose() * d.S - d.Delta;
  const Mp50 tol = E.norm() + rounding(n) * (s.Omega.norm() + Mp50(2) * d.P.norm() * A.norm() + d.spec.Q.norm());
  RC_ASSERT((s.Omega - simplified).norm() <= tol);
  const Mp50 gap = lambda_min(d.Delta);
  for (Eigen::Index i = 0; i + 1 < n; ++i) RC_ASSERT(s.eigenvalues(i) <= -gap + tol);

  const Vec<Mp50> x = (*full_range(gen_state(static_cast<int>(n), -2.0, 2.0))).cast<Mp50>();
  const auto point = reference::general_sector_point(s, x);
  const auto step = reference::pr_sector_continuous_step(d, x, 0);
  const Mp50 margin = step.s * step.s - step.delta * step.delta;  // s^2 - delta^2 of (33)
  using std::abs;
  RC_ASSERT(abs((point.s2 - point.delta2) - margin) <= tol * x.squaredNorm());
  if (abs(margin) > Mp50(2) * tol * x.squaredNorm()) {
    RC_ASSERT(point.in_sector == (step.region != reference::SectorRegion::kOutside));
  }
  RC_TAG(point.in_sector ? "in S" : "outside S");
}

}  // namespace
}  // namespace imsmc::test::laws
