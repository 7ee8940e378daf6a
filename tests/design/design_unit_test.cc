// Unit tests of the design core: ZOH and expm against closed forms ([P1 (41)] in
// docs/equations.md), CARE/DARE against hand-derived closed forms and residual bounds, the continuous and
// discrete sector designs on paper 1's defaults, and the reference-level failure paths.
// Expected values are independent of the code under test: closed forms derived in the
// comments (design_test_util.hpp), the tables of docs/equations.md, or evaluations at 100 digits.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "design_test_util.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/expm.hpp"
#include "imsmc/reference/riccati.hpp"
#include "imsmc/reference/sector_design.hpp"
#include "support/compare.hpp"

namespace imsmc::reference {
namespace {

using test::convert;
using test::mat;
using test::max_rel;
using test::num;

// Entry-wise relative error |a - e| / |e| (e != 0).
template <typename T>
T entry_rel(const T& actual, const T& expected) {
  using std::abs;
  return abs(actual - expected) / abs(expected);
}

// ---------------------------------------------------------------------------------------------
// ZOH of the 2nd-order position model ([P1 (41)]), A = [[0,1],[0,-a]], B = [0; b]:
//   Phi - I = [[0, T phi1(x)], [0, -x phi1(x)]],  Gamma = b [T^2 phi2(x); T phi1(x)],  x = a T,
// with phi1(x) = (1 - e^{-x})/x and phi2(x) = (x - 1 + e^{-x})/x^2 summed as series
// (test::phi_series), so even the 2e-14-sized Gamma(0) at T = 2.5e-5 has an exact reference.
// Tolerance 1e-45 per entry (relative): the Taylor/Paterson-Stockmeyer evaluation of
// e^W - I for this upper-triangular W involves at most ~30 roundings per entry (degree <= 20,
// squarings <= 5 at ||W|| <= 200) with no cancellation (all terms of one sign per entry once
// x <= 3 is scaled below 1/2), so the error stays below ~100 u = 3e-49 at Mp50; 1e-45 leaves
// margin and still fails at float128 accuracy (1e-34) by a factor 1e11.
TEST(Zoh, PositionModelClosedFormEntrywiseMp50) {
  using T = Mp50;
  const T b = num<T>("182.655");
  for (const char* a_text : {"0.1", "3"}) {
    for (const char* ts_text : {"0.000025", "0.01", "1"}) {
      SCOPED_TRACE(std::string("a=") + a_text + " Ts=" + ts_text);
      const T a = num<T>(a_text);
      const T Ts = num<T>(ts_text);
      Mat<T> A(2, 2), B(2, 1);
      A << T(0), T(1), T(0), -a;
      B << T(0), b;
      const Zoh<T> z = zoh(A, B, Ts);
      const T x = a * Ts;
      const T phi1 = test::phi_series(x, 1);
      const T phi2 = test::phi_series(x, 2);
      const T tol("1e-45");
      EXPECT_EQ(z.Phi_minus_I(0, 0), T(0));  // first column of every power of W is zero
      EXPECT_EQ(z.Phi_minus_I(1, 0), T(0));
      EXPECT_EQ(z.Phi(0, 0), T(1));
      EXPECT_LE(entry_rel(z.Phi_minus_I(0, 1), T(Ts * phi1)), tol);
      EXPECT_LE(entry_rel(z.Phi_minus_I(1, 1), T(-x * phi1)), tol);
      EXPECT_LE(entry_rel(z.Gamma(0, 0), T(b * Ts * Ts * phi2)), tol);
      EXPECT_LE(entry_rel(z.Gamma(1, 0), T(b * Ts * phi1)), tol);
      EXPECT_LE(entry_rel(z.Phi(1, 1), T(T(1) - x * phi1)), tol);
    }
  }
}

// Paper value ([P1 (41)]): T = 0.01, a = f/J = 0.1 gives Gamma = [0.009130, 1.825637].
// Tolerance: the table is printed to 4-7 significant digits, so half a unit of its last digit.
TEST(Zoh, PaperGammaTable) {
  using T = Float128;
  const Zoh<T> z = zoh(mat<T>({{"0", "1"}, {"0", "-0.1"}}), mat<T>({{"0"}, {"182.655"}}), num<T>("0.01"));
  EXPECT_NEAR(static_cast<double>(z.Gamma(0, 0)), 0.009130, 0.5e-6);
  EXPECT_NEAR(static_cast<double>(z.Gamma(1, 0)), 1.825637, 0.5e-6);
}

// e^{t [[0, w], [-w, 0]]} = [[cos wt, sin wt], [-sin wt, cos wt]] (Boost.Math cos/sin as the
// independent value). wt = 10 needs squarings (||A||_1 = 10). Tolerance 1e-46 max-norm: e^A is
// orthogonal, so rounding does not grow with ||e^A||; ~(degree + squarings) <= 40 products
// each adding <= n u relative gives <= 100 u = 3e-49.
TEST(Expm, RotationGeneratorMp50) {
  using T = Mp50;
  const T w = num<T>("10");
  Mat<T> A(2, 2);
  A << T(0), w, -w, T(0);
  const Mat<T> E = expm(A);
  Mat<T> expected(2, 2);
  using std::cos;
  using std::sin;
  expected << cos(w), sin(w), -sin(w), cos(w);
  EXPECT_LE(max_rel(E, expected), T("1e-46"));
}

// The truncation plan's stated bound is met and below the unit roundoff, across precisions and
// norms (internal::plan_expm1 contract).
TEST(Expm, PlanMeetsTruncationBound) {
  for (int bits : {53, 113, 168, 336, 3325}) {
    for (double log2_norm : {-40.0, -15.0, -1.0, 0.0, 3.0, 12.0}) {
      const internal::ExpmPlan plan = internal::plan_expm1(log2_norm, bits);
      EXPECT_LE(plan.log2_bound, -(bits + 1)) << "bits=" << bits << " log2_norm=" << log2_norm;
      EXPECT_LE(log2_norm - plan.squarings, -1.0 + 1e-12);
      EXPECT_GE(plan.degree, 2);
    }
  }
}

// Float128 and double ZOH against Mp50 (itself checked above and by the reference vectors):
// relative max-norm 1e-31 (float128, u = 9.6e-35, ~100 roundings) and 1e-13 (double).
TEST(Zoh, LowerPrecisionsAgreeWithMp50) {
  const char* A_text[3][3] = {{"-0.5", "2", "0"}, {"-2", "-0.5", "1"}, {"0", "0", "-3"}};
  auto build = [&](auto tag) {
    using T = decltype(tag);
    Mat<T> A(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) = num<T>(A_text[i][j]);
    return zoh(A, mat<T>({{"0"}, {"0"}, {"4"}}), num<T>("0.1"));
  };
  const Zoh<Mp50> ref = build(Mp50{});
  const Zoh<Float128> q = build(Float128{});
  const Zoh<double> d = build(double{});
  EXPECT_LE(max_rel(convert<Mp50>(q.Phi), ref.Phi), Mp50("1e-31"));
  EXPECT_LE(max_rel(convert<Mp50>(q.Gamma), ref.Gamma), Mp50("1e-31"));
  EXPECT_LE(max_rel(convert<Mp50>(d.Phi), ref.Phi), Mp50("1e-13"));
  EXPECT_LE(max_rel(convert<Mp50>(d.Gamma), ref.Gamma), Mp50("1e-13"));
}

TEST(Zoh, RejectsBadInput) {
  using T = double;
  const Mat<T> A = mat<T>({{"0", "1"}, {"0", "-0.1"}});
  const Mat<T> B = mat<T>({{"0"}, {"1"}});
  try {
    zoh<T>(mat<T>({{"0", "1", "2"}, {"0", "1", "2"}}), B, 0.01);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "A");
  }
  try {
    zoh<T>(A, mat<T>({{"1"}}), 0.01);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "B");
  }
  try {
    zoh<T>(A, B, 0.0);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "Ts");
  }
}

// ---------------------------------------------------------------------------------------------
// CARE against the closed form of design_test_util.hpp (position model). The closed form costs
// ~10 roundings (<= 10 u); the computed P has relative residual <= ~10 u and these CAREs are
// well conditioned (P's relative condition number is below ~1e2 for the parameters below, the
// closed-loop poles being well inside the left half-plane), so 1e4 u bounds the difference
// while still failing for any error larger than a few digits at the scalar's precision.
template <typename T>
void expect_position_model_care(const char* a, const char* b, const char* q1, const char* q2) {
  SCOPED_TRACE(scalar_name<T>() + std::string(" a=") + a + " b=" + b + " q=" + q1 + "," + q2);
  Mat<T> A(2, 2), B(2, 1), Q(2, 2);
  A << T(0), T(1), T(0), -num<T>(a);
  B << T(0), num<T>(b);
  Q << num<T>(q1), T(0), T(0), num<T>(q2);
  const RiccatiSolution<T> s = care(A, B, Q);
  const Mat<T> expected = test::position_model_care(num<T>(a), num<T>(b), num<T>(q1), num<T>(q2));
  EXPECT_TRUE(test::mat_close(s.P, expected, T(10000) * unit_roundoff<T>(), T(0)));
}

TEST(Care, PositionModelClosedForm) {
  for (auto [a, b, q1, q2] : {std::array<const char*, 4>{"0.1", "182.655", "100", "100"},
                              std::array<const char*, 4>{"0.1", "182.655", "1", "0.1"},
                              std::array<const char*, 4>{"0", "1", "1", "1"},
                              std::array<const char*, 4>{"-2", "0.5", "3", "0.01"}}) {
    expect_position_model_care<Mp50>(a, b, q1, q2);
    expect_position_model_care<Float128>(a, b, q1, q2);
    expect_position_model_care<double>(a, b, q1, q2);
    ScopedDigits digits(100);
    expect_position_model_care<MpDyn>(a, b, q1, q2);
  }
}

// Scalar CARE 2 a p - b^2 p^2 + q = 0: p = (a + sqrt(a^2 + b^2 q)) / b^2, and scalar DARE
// gamma^2 p^2 + (1 - phi^2 - q gamma^2) p - q = 0 (from (47) with n = m = 1):
// p = 2 q / (c + sqrt(c^2 + 4 gamma^2 q)), c = 1 - phi^2 - q gamma^2 (the positive root; this
// form has no cancellation for c > 0, the other for c < 0). Tolerance 1e4 u as above.
TEST(Riccati, ScalarClosedFormsMp50) {
  using T = Mp50;
  using std::sqrt;
  for (const char* a_text : {"1.5", "-0.25", "0"}) {
    const T a = num<T>(a_text), b = num<T>("0.75"), q = num<T>("2");
    const RiccatiSolution<T> s = care<T>(Mat<T>::Constant(1, 1, a), Mat<T>::Constant(1, 1, b), Mat<T>::Constant(1, 1, q));
    const T p = (a + sqrt(a * a + b * b * q)) / (b * b);
    EXPECT_TRUE(test::rel_close(s.P(0, 0), p, T(10000) * unit_roundoff<T>(), T(0), a_text));
  }
  for (const char* phi_text : {"1.5", "0.5", "-1"}) {
    const T phi = num<T>(phi_text), gamma = num<T>("0.5"), q = num<T>("2");
    const RiccatiSolution<T> s = dare<T>(Mat<T>::Constant(1, 1, phi), Mat<T>::Constant(1, 1, gamma), Mat<T>::Constant(1, 1, q));
    const T c = T(1) - phi * phi - q * gamma * gamma;
    const T root = sqrt(c * c + T(4) * gamma * gamma * q);
    const T p = c > 0 ? T(T(2) * q / (c + root)) : T((root - c) / (T(2) * gamma * gamma));
    EXPECT_TRUE(test::rel_close(s.P(0, 0), p, T(10000) * unit_roundoff<T>(), T(0), phi_text));
  }
}

// Residual requirements of the design core: at 50 digits <= 1e-45, at float128 <= 1e-30, on paper 1's
// design data (both Q of [P1 defaults], and the discrete Q = 100 I at Ts = 0.01). The
// residual is re-evaluated at 100 digits from the returned P (exactly converted), so it is
// the true residual of the delivered matrix, not the solver's own estimate.
template <typename T>
MpDyn true_care_residual(const Mat<T>& A, const Mat<T>& B, const Mat<T>& Q, const Mat<T>& P) {
  return care_residual<MpDyn>(convert<MpDyn>(A), convert<MpDyn>(B), convert<MpDyn>(Q), convert<MpDyn>(P));
}
template <typename T>
MpDyn true_dare_residual(const Mat<T>& Phi, const Mat<T>& G, const Mat<T>& Q, const Mat<T>& P) {
  return dare_residual<MpDyn>(convert<MpDyn>(Phi), convert<MpDyn>(G), convert<MpDyn>(Q), convert<MpDyn>(P));
}

template <typename T>
void check_paper_residuals(const char* bound) {
  SCOPED_TRACE(scalar_name<T>());
  const Mat<T> A = mat<T>({{"0", "1"}, {"0", "-0.1"}});
  const Mat<T> B = mat<T>({{"0"}, {"182.655"}});
  for (const Mat<T>& Q : {mat<T>({{"100", "0"}, {"0", "100"}}), mat<T>({{"1", "0"}, {"0", "0.1"}})}) {
    const RiccatiSolution<T> s = care(A, B, Q);
    EXPECT_LE(s.residual, T(bound));
    ScopedDigits digits(100);
    EXPECT_LE(true_care_residual(A, B, Q, s.P), MpDyn(bound));
  }
  const Zoh<T> z = zoh(A, B, num<T>("0.01"));
  const Mat<T> Q = mat<T>({{"100", "0"}, {"0", "100"}});
  const RiccatiSolution<T> d = dare(z.Phi, z.Gamma, Q);
  EXPECT_LE(d.residual, T(bound));
  ScopedDigits digits(100);
  EXPECT_LE(true_dare_residual(z.Phi, z.Gamma, Q, d.P), MpDyn(bound));
}

TEST(Riccati, PaperResidualBounds) {
  check_paper_residuals<Mp50>("1e-45");
  check_paper_residuals<Float128>("1e-30");
  ScopedDigits digits(50);
  check_paper_residuals<MpDyn>("1e-45");
}

TEST(Riccati, FailurePathsNameTheField) {
  using T = Float128;
  const Mat<T> Q = mat<T>({{"1", "0"}, {"0", "1"}});
  auto expect_error = [](auto&& f, const std::string& field, const std::string& code) {
    try {
      f();
      ADD_FAILURE() << "no throw, expected " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_EQ(e.code(), code) << e.what();
    }
  };
  // Unstable mode 1 not reachable from B: not stabilisable.
  expect_error([&] { care<T>(mat<T>({{"1", "0"}, {"0", "2"}}), mat<T>({{"0"}, {"1"}}), Q); }, "B",
               "not_stabilisable");
  // Undamped oscillator with B = 0: Hamiltonian eigenvalues +-i on the imaginary axis.
  expect_error([&] { care<T>(mat<T>({{"0", "1"}, {"-1", "0"}}), mat<T>({{"0"}, {"0"}}), Q); }, "A",
               "hamiltonian_imaginary_axis");
  expect_error([&] { care<T>(mat<T>({{"0", "1"}, {"0", "0"}}), mat<T>({{"0"}, {"1"}}), mat<T>({{"1", "2"}, {"2", "1"}})); },
               "Q", "not_positive_definite");
  // Discrete: mode 2 outside the unit circle and unreachable; mode 1 on the unit circle.
  expect_error([&] { dare<T>(mat<T>({{"2", "0"}, {"0", "0.5"}}), mat<T>({{"0"}, {"1"}}), Q); }, "Gamma",
               "not_stabilisable");
  expect_error([&] { dare<T>(mat<T>({{"1", "0"}, {"0", "0.5"}}), mat<T>({{"0"}, {"1"}}), Q); }, "Phi",
               "symplectic_unit_circle");
  expect_error([&] { dare<T>(mat<T>({{"1", "0", "0"}, {"0", "0.5", "0"}}), mat<T>({{"0"}, {"1"}}), Q); }, "Phi",
               "bad_dimension");
}

// ---------------------------------------------------------------------------------------------
// Riccati data beyond the working precision. A = [[0,1],[5,-0.1]] with B = [b; 182.655] is
// controllable for every b != 0 (det [B, A B] = 5 b^2 - 0.1 * 182.655 b - 182.655^2 != 0 for
// b = 1e30), so "not stabilisable" would be a false verdict. At 50 digits the iterations break
// down for b >= 1e28 (DARE) and b >= 1e60 (CARE); the scale check refuses them first, naming
// the digits that suffice, and at those digits the design is stabilising: the closed loop
// Phi - Gamma K of the DARE passes Jury's test for 2 x 2 (|det| < 1, |tr| < 1 + det), K from
// [P1 (47)]'s gain (1 + Gamma^T P Gamma)^-1 Gamma^T P Phi.
TEST(RiccatiScale, DataBeyondTheWorkingPrecisionIsRefusedNotCalledUnstabilisable) {
  using T = Mp50;
  const Mat<T> A = mat<T>({{"0", "1"}, {"5", "-0.1"}});
  const Mat<T> Q = mat<T>({{"100", "0"}, {"0", "109"}});
  const auto expect_refused = [](const auto& call, const char* field) {
    try {
      call();
      ADD_FAILURE() << "accepted data beyond the working precision";
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), "precision_insufficient") << e.what();
      EXPECT_EQ(e.field(), field);
      EXPECT_NE(std::string(e.what()).find("needs at least"), std::string::npos) << e.what();
    }
  };
  expect_refused([&] { care<T>(A, mat<T>({{"1e60"}, {"182.655"}}), Q); }, "B");
  const Mat<T> Phi = mat<T>({{"1.0003", "0.01"}, {"0.05", "0.9993"}});
  expect_refused([&] { dare<T>(Phi, mat<T>({{"1e28"}, {"1.83"}}), Q); }, "Gamma");

  // The digits the message names suffice: kappa = ||Gamma Gamma^T||_1 ||Q||_1 ~ 1.09e58,
  // so ceil(58.04 + 2.5) = 61 digits.
  const ScopedDigits digits(61);
  const Mat<MpDyn> PhiD = mat<MpDyn>({{"1.0003", "0.01"}, {"0.05", "0.9993"}});
  const Mat<MpDyn> GammaD = mat<MpDyn>({{"1e28"}, {"1.83"}});
  const RiccatiSolution<MpDyn> sol = dare<MpDyn>(PhiD, GammaD, mat<MpDyn>({{"100", "0"}, {"0", "109"}}));
  const MpDyn denom = MpDyn(1) + (GammaD.transpose() * sol.P * GammaD)(0, 0);
  const Mat<MpDyn> K = (GammaD.transpose() * sol.P * PhiD) / denom;
  const Mat<MpDyn> closed = PhiD - GammaD * K;
  const MpDyn det = closed(0, 0) * closed(1, 1) - closed(0, 1) * closed(1, 0);
  const MpDyn trace = closed.trace();
  EXPECT_LT(abs(det), MpDyn(1));
  EXPECT_LT(abs(trace), MpDyn(1) + det);
}

// ---------------------------------------------------------------------------------------------
// Continuous design on paper 1's data against closed forms: S = [sqrt(q1), b p3], SB = b^2 p3,
// and K0 from the rank-2 structure of N = u v^T + v u^T (u = S^T, v = (S A)^T): the nonzero
// generalized eigenvalues of (N, Q) are those of [[v'Q^-1 u, v'Q^-1 v], [u'Q^-1 u, u'Q^-1 v]],
// i.e. g +- sqrt(h c) with g = u'Q^-1 v, h = v'Q^-1 v, c = u'Q^-1 u, so
// K0 = (sqrt(h c) - g) / (2 alpha^2 r) (>= 0 by Cauchy-Schwarz). Q is diagonal here, so Q^-1 is
// exact up to one rounding. Expected also from [P1 (40)]: K0 = 2.61 / 8.56,
// SB/2 = 913.7 / 30.4, K_ok false / true for K = 45.
template <typename T>
void check_continuous_paper(const char* q1_text, const char* q2_text, double k0_table, double half_sb_table,
                            bool k_ok_table) {
  SCOPED_TRACE(scalar_name<T>() + " Q=diag(" + q1_text + "," + q2_text + ")");
  ContinuousSectorSpec<T> spec;
  spec.A = mat<T>({{"0", "1"}, {"0", "-0.1"}});
  spec.B = mat<T>({{"0"}, {"182.655"}});
  spec.Q = Mat<T>::Zero(2, 2);
  spec.Q(0, 0) = num<T>(q1_text);
  spec.Q(1, 1) = num<T>(q2_text);
  spec.r = num<T>("0.91");
  spec.alpha = num<T>("0.28");
  spec.K = num<T>("45");
  const ContinuousSectorDesign<T> d = design_continuous_sector(spec);
  const T a = num<T>("0.1"), b = num<T>("182.655");
  const Mat<T> P = test::position_model_care(a, b, spec.Q(0, 0), spec.Q(1, 1));
  const T tol = T(10000) * unit_roundoff<T>();  // as for PositionModelClosedForm
  using std::sqrt;
  EXPECT_TRUE(test::rel_close(d.S(0), T(sqrt(spec.Q(0, 0))), tol, T(0), "S(0)"));
  EXPECT_TRUE(test::rel_close(d.S(1), T(b * P(1, 1)), tol, T(0), "S(1)"));
  EXPECT_TRUE(test::rel_close(d.SB, T(b * b * P(1, 1)), tol, T(0), "SB"));
  const Vec<T> u = d.S.transpose();
  const Vec<T> v = (d.S * spec.A).transpose();
  const Vec<T> qinv = spec.Q.diagonal().cwiseInverse();
  const T g = u.dot(qinv.cwiseProduct(v)), h = v.dot(qinv.cwiseProduct(v)), c = u.dot(qinv.cwiseProduct(u));
  const T k0 = (sqrt(h * c) - g) / (T(2) * spec.alpha * spec.alpha * spec.r);
  // K0's absolute error is u-level relative to the cancelled terms sqrt(hc), g, so the floor
  // of the relative comparison is sqrt(hc) / (2 alpha^2 r).
  EXPECT_TRUE(test::rel_close(d.K0, k0, tol, T(sqrt(h * c) / (T(2) * spec.alpha * spec.alpha * spec.r)), "K0"));
  EXPECT_NEAR(static_cast<double>(d.K0), k0_table, 0.005);  // table printed to 3 digits
  EXPECT_NEAR(static_cast<double>(d.SB / T(2)), half_sb_table, 0.05);
  EXPECT_EQ(d.K_ok, k_ok_table);
  using std::max;
  EXPECT_EQ(d.K_min, max(T(d.SB / T(2)), d.K0));
  EXPECT_EQ(d.Delta, Mat<T>(spec.r * spec.Q));
  EXPECT_EQ(d.R, Mat<T>((T(1) - spec.r) * spec.Q));
  EXPECT_LE(d.riccati_residual, T(100) * unit_roundoff<T>());
}

TEST(SectorDesign, ContinuousPaperDefaults) {
  check_continuous_paper<Mp50>("100", "100", 2.61, 913.7, false);
  check_continuous_paper<Mp50>("1", "0.1", 8.56, 30.4, true);
  check_continuous_paper<Float128>("100", "100", 2.61, 913.7, false);
  check_continuous_paper<double>("1", "0.1", 8.56, 30.4, true);
}

// Discrete design on paper 1's data ([P1 (47)] numbers, printed to 6-8 digits):
// P_d = [[10100.289, 50.2905], [50.2905, 100.5514]], S_d = [10, 10.0902], S_d Gamma = 18.5124.
// Plus the exact structure: S_d = Gamma^T P Phi / sqrt(1 + Gamma^T P Gamma) recomputed here.
TEST(SectorDesign, DiscretePaperDefaults) {
  using T = Mp50;
  DiscreteSectorSpec<T> spec;
  spec.A = mat<T>({{"0", "1"}, {"0", "-0.1"}});
  spec.B = mat<T>({{"0"}, {"182.655"}});
  spec.Q = mat<T>({{"100", "0"}, {"0", "100"}});
  spec.Ts = num<T>("0.01");
  spec.r = num<T>("0.91");
  spec.Kd = num<T>("0.012");
  const DiscreteSectorDesign<T> d = design_discrete_sector(spec);
  EXPECT_NEAR(static_cast<double>(d.P(0, 0)), 10100.289, 0.0005);
  EXPECT_NEAR(static_cast<double>(d.P(0, 1)), 50.2905, 0.00005);
  EXPECT_NEAR(static_cast<double>(d.P(1, 1)), 100.5514, 0.00005);
  EXPECT_NEAR(static_cast<double>(d.S(0)), 10.0, 0.00005);
  EXPECT_NEAR(static_cast<double>(d.S(1)), 10.0902, 0.00005);
  EXPECT_NEAR(static_cast<double>(d.SGamma), 18.5124, 0.00005);
  EXPECT_LE(d.riccati_residual, T("1e-45"));
  using std::sqrt;
  const T g = (d.Gamma.transpose() * d.P * d.Gamma)(0, 0);
  EXPECT_NEAR(static_cast<double>(sqrt(T(1) + g)), 18.4025, 0.00005);
}

// Failure paths of the designs: uncontrollable pair -> "B", indefinite Q -> "Q",
// r = 1 -> "r", a 2 x 3 A -> "A" (the CLI's exit 2 is tested in design_cli_test.cc).
TEST(SectorDesign, FailurePathsNameTheField) {
  using T = double;
  auto base = [] {
    ContinuousSectorSpec<T> s;
    s.A = mat<T>({{"0", "1"}, {"0", "-0.1"}});
    s.B = mat<T>({{"0"}, {"182.655"}});
    s.Q = mat<T>({{"100", "0"}, {"0", "100"}});
    s.r = 0.91;
    s.alpha = 0.28;
    s.K = 45;
    return s;
  };
  auto expect_field = [](const ContinuousSectorSpec<T>& s, const std::string& field) {
    try {
      design_continuous_sector(s);
      ADD_FAILURE() << "no throw, expected " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  auto s = base();
  s.A = mat<T>({{"1", "0"}, {"0", "2"}});
  s.B = mat<T>({{"1"}, {"0"}});
  expect_field(s, "B");  // mode 2 unreachable (stable or not: the sector laws need controllability)
  s = base();
  s.A = mat<T>({{"-1", "0"}, {"0", "-2"}});
  s.B = mat<T>({{"1"}, {"1"}});  // controllable (distinct modes, both reached)
  EXPECT_NO_THROW(design_continuous_sector(s));
  s.A = mat<T>({{"-1", "0"}, {"0", "-1"}});  // repeated mode with one input: uncontrollable
  expect_field(s, "B");
  s = base();
  s.Q = mat<T>({{"1", "2"}, {"2", "1"}});
  expect_field(s, "Q");
  s = base();
  s.r = 1;
  expect_field(s, "r");
  s = base();
  s.A = mat<T>({{"0", "1", "0"}, {"0", "-0.1", "0"}});
  expect_field(s, "A");

  DiscreteSectorSpec<T> ds;
  ds.A = mat<T>({{"0", "1"}, {"-1", "0"}});  // oscillator at 1 rad/s
  ds.B = mat<T>({{"0"}, {"1"}});
  ds.Q = mat<T>({{"1", "0"}, {"0", "1"}});
  ds.r = 0.5;
  ds.Kd = 0.5;
  ds.Ts = 2 * 3.14159265358979323846;  // sampling at the oscillation period: pathological
  try {
    design_discrete_sector(ds);
    ADD_FAILURE() << "no throw for pathological sampling";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "Ts") << e.what();
  }
}

}  // namespace
}  // namespace imsmc::reference
