// Tests of the Clarke/Park transforms and the paper-1 field-orientation relations
// ([P1 (2)-(4)], [P1 defaults] numbers).
#include "imsmc/production/transforms.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "production_test_util.hpp"
#include "support/generators.hpp"

namespace imsmc::production::test {
namespace {

constexpr LD kPi = 3.14159265358979323846264338327950288L;

/// A balanced three-phase set a = A cos th, b = A cos(th - 2pi/3), c = A cos(th + 2pi/3) maps
/// to alpha = A cos th, beta = A sin th (amplitude-invariant Clarke).
template <typename T>
void clarke_balanced() {
  const LD th = *imsmc::test::gen_real(-4, 4), amp = *imsmc::test::gen_real(0.1, 400);
  const T a = T(amp * std::cos(th)), b = T(amp * std::cos(th - 2 * kPi / 3)), c = T(amp * std::cos(th + 2 * kPi / 3));
  const Vec2<T> ab = clarke(a, b, c);
  // Tolerance: inputs rounded (u |x| each, |x| <= amp), alpha = (2a - b - c)/3: gamma_4 of
  // (2|a| + |b| + |c|)/3 <= 4 amp/3 plus input errors 4 u amp/3; beta: gamma_3 (|b|+|c|)/sqrt3
  // plus input errors; both <= gamma_6 * 2 amp.
  const LD tol = gamma_n<T>(6) * 2 * amp;
  RC_ASSERT(std::fabs(ab[0] - amp * std::cos(th)) <= tol);
  RC_ASSERT(std::fabs(ab[1] - amp * std::sin(th)) <= tol);
  const auto abc = inverse_clarke(ab);
  RC_ASSERT(std::fabs(abc[0] - LD(a)) <= 2 * tol);
  RC_ASSERT(std::fabs(abc[1] - LD(b)) <= 2 * tol);
  RC_ASSERT(std::fabs(abc[2] - LD(c)) <= 2 * tol);
  // Power invariance: |(alpha, beta)|^2 = a^2 + b^2 + c^2 for a zero-sum set.
  const Vec2<T> pi = clarke_power_invariant(a, b, c);
  const LD p_ab = LD(pi[0]) * pi[0] + LD(pi[1]) * pi[1];
  const LD p_abc = LD(a) * a + LD(b) * b + LD(c) * c;
  const LD zero_sum = LD(a) + b + c;  // rounding of the inputs leaves a tiny zero-sequence part
  RC_ASSERT(std::fabs(p_ab - p_abc) <= 2 * gamma_n<T>(6) * p_abc + 2 * zero_sum * zero_sum + 4 * amp * std::fabs(zero_sum));
}
RC_GTEST_PROP(TransformsProp, ClarkeOfBalancedSetDouble, ()) { clarke_balanced<double>(); }
RC_GTEST_PROP(TransformsProp, ClarkeOfBalancedSetFloat, ()) { clarke_balanced<float>(); }

template <typename T>
void park_round_trip() {
  const T th = T(*imsmc::test::gen_real(-7, 7));
  const Vec2<T> v{T(*imsmc::test::gen_real(-10, 10)), T(*imsmc::test::gen_real(-10, 10))};
  const auto r = Rotation<T>::from_angle(th);
  const Vec2<T> dq = park(v, r);
  const Vec2<T> back = inverse_park(dq, r);
  // Tolerance: each rotation gamma_2 + 2u (sincos) per term, |terms| <= |v0| + |v1|; the round
  // trip also carries c^2 + s^2 = 1 + 4u: total <= gamma_10 (|v0| + |v1|).
  const LD tol = gamma_n<T>(10) * (std::fabs(LD(v[0])) + std::fabs(LD(v[1])));
  RC_ASSERT(std::fabs(back[0] - LD(v[0])) <= tol);
  RC_ASSERT(std::fabs(back[1] - LD(v[1])) <= tol);
  // park of the unit vector at angle th is (1, 0).
  const Vec2<T> unit = park(Vec2<T>{std::cos(th), std::sin(th)}, th);
  RC_ASSERT(std::fabs(unit[0] - 1) <= gamma_n<T>(6));
  RC_ASSERT(std::fabs(unit[1]) <= gamma_n<T>(6));
  // Overloads by angle and by Rotation agree bit for bit (same sincos).
  const Vec2<T> dq2 = park(v, th);
  RC_ASSERT(dq2[0] == dq[0] && dq2[1] == dq[1]);
}
RC_GTEST_PROP(TransformsProp, ParkRoundTripDouble, ()) { park_round_trip<double>(); }
RC_GTEST_PROP(TransformsProp, ParkRoundTripFloat, ()) { park_round_trip<float>(); }

TEST(FieldOrientation, Item9Numbers) {
  // Table-1 machine, psi_r* = 1 Wb ([P1 defaults]): ids* = 1/0.377 = 2.6525 A; Kt = np Lm psi/Lr
  // = 1.826550 N m/A so iqs* = Te*/Kt; slip = (Lm Rr/Lr) iqs*/psi.
  auto r = FieldOrientationGains<double>::from_motor(0.377, 0.4128, 10.1, 2.0, 1.0, 0.01);
  ASSERT_EQ(r.status, Status::kOk);
  FieldOrientation<double> foc(r.gains);
  const auto o = foc.step(1.8265500, 50.0);
  ASSERT_EQ(o.status, Status::kOk);
  EXPECT_NEAR(o.ids_ref, 2.6525, 0.5e-4);               // 4 printed decimals
  EXPECT_NEAR(o.iqs_ref, 1.0, 0.5e-6 / 1.82655);        // Kt printed to 7 digits
  const double slip = 0.377 * 10.1 / 0.4128 * o.iqs_ref;
  EXPECT_NEAR(o.omega_sg, slip, 4 * 1.2e-16 * slip);  // 2 products here and in the gains
  EXPECT_NEAR(o.omega_s, 2 * 50.0 + slip, 8 * 1.2e-16 * 200);
  EXPECT_EQ(o.theta_s, 0.0);  // angle at this sample, before the update
  EXPECT_NEAR(foc.theta(), 0.01 * o.omega_s, 4 * 1.2e-16 * 2);
}

TEST(FieldOrientation, AngleWrapsIntoMinusPiPi) {
  auto r = FieldOrientationGains<float>::from_motor(0.377f, 0.4128f, 10.1f, 2.0f, 1.0f, 0.01f);
  FieldOrientation<float> foc(r.gains);
  for (int k = 0; k < 100000; ++k) {
    foc.step(0.0f, 150.0f);  // w_s = 300 rad/s, 3 rad per step
    ASSERT_GE(foc.theta(), -3.14159265f);
    ASSERT_LT(foc.theta(), 3.14159266f);
  }
  foc.reset();
  EXPECT_EQ(foc.theta(), 0.0f);
}

TEST(FieldOrientation, BadInputs) {
  auto r = FieldOrientationGains<double>::from_motor(0.377, 0.4128, 10.1, 2.0, 1.0, 0.01);
  FieldOrientation<double> foc(r.gains, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto o = foc.step(nan, 1.0);
  EXPECT_EQ(o.status, Status::kNonFiniteInput);
  EXPECT_EQ(o.iqs_ref, 0.0);
  EXPECT_EQ(foc.theta(), 1.0);
  o = foc.step(1.0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(o.status, Status::kNonFiniteInput);
  // Te* = max: iqs* = 0.547 max is finite, slip = 9.22 iqs* overflows.
  o = foc.step(std::numeric_limits<double>::max(), 0.0);
  EXPECT_EQ(o.status, Status::kOverflow);
  EXPECT_EQ(foc.theta(), 1.0);
  EXPECT_EQ((FieldOrientationGains<double>::from_motor(0.377, 0.4128, 10.1, 2.0, 0.0, 0.01).status),
            Status::kInvalidGains);  // psi_r* = 0 makes iqs* singular
  FieldOrientationGains<double> g = r.gains;
  g.np = 0;
  FieldOrientation<double> bad(g);
  EXPECT_EQ(bad.step(1.0, 1.0).status, Status::kInvalidGains);
}

}  // namespace
}  // namespace imsmc::production::test
