// Reaching under voltage saturation, paper 2 eqs. (12)-(13) ([P2 (12)]), on the block-control
// law's own model i_{k+1} = phi_k + (T/sigma) u_k (the model the sliding variable is defined on).
// With S_k = x2d_k - i_k and d_k = f2bar - x2d_k + x2_k = (x2d_{k+1} - phi_k) - S_k, the law's
// u_eq = (sigma/T)(S_k + d_k), so when ||u_eq|| > u0:
//   S_{k+1} = x2d_{k+1} - i_{k+1} = (S_k + d_k)(1 - u0/||u_eq||),
//   ||S_{k+1}|| = ||S_k + d_k|| - (T/sigma) u0 <= ||S_k|| - ((T/sigma) u0 - ||d_k||).
// Inside the region ||d_k|| < r := (T/sigma) u0 (condition (13)) the norm therefore drops by at
// least r - ||d_k||; outside it need not drop at all (the counterexample below). The obligation
// block_control.saturated_reaching certifies the same region for the deployed coefficients.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "imsmc/reference/block_control.hpp"
#include "paper2_laws_test_support.hpp"

namespace imsmc::test::laws {
namespace {

using reference::AlphaBetaVec;
using reference::Mp50;

struct Reaching {
  AlphaBetaVec<Mp50> S, d, S_next;
  Mp50 radius;  // r = (T/sigma) u0 [A]
};

Reaching reaching_terms(const reference::BlockControlSpec<Mp50>& spec, const reference::Paper2Constants<Mp50>& c,
                        const reference::BlockControlStep<Mp50>& step) {
  Reaching out;
  out.S = step.S;
  out.d = (step.x2d_next - step.phi) - step.S;
  out.S_next = step.x2d_next - (step.phi + spec.T_s / c.sigma * step.u);
  out.radius = spec.T_s / c.sigma * spec.u0;
  return out;
}

RC_GTEST_PROP(BlockControlReaching, SaturatedStepShrinksSByTheMarginOfCondition13, ()) {
  auto spec = table2_spec<Mp50>();
  spec.u0 = Mp50(*uniform(100, 400));  // Table 2: 330 V
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const bool near_tracking = *full_range(rc::gen::inRange(0, 4)) != 0;  // 3 in 4 draws
  auto drawn = near_tracking ? draw_input<Mp50>(2, 0.005) : draw_input<Mp50>(*uniform(0, 200), *uniform(0, 0.3));
  if (near_tracking) {
    // Slow speed and smooth references keep d_k small (the flux turns by np omega T per step);
    // a current 6 to 16 A away from x2d_k makes S_k large enough to saturate: the region of
    // (13) with saturation is then well populated.
    drawn.in.omega = Mp50(*uniform(-20, 20));
    for (auto& w : drawn.refs.omega_r) w = drawn.in.omega + Mp50(*uniform(-0.5, 0.5));
    const AlphaBetaVec<Mp50> x2d = reference::block_control_step(spec, c, drawn.in, drawn.refs).x2d;
    RC_PRE(x2d.norm() < Mp50(10));
    const double off = *uniform(6, 16), angle = *uniform(-3.14159, 3.14159);
    drawn.in.i = x2d + AlphaBetaVec<Mp50>(Mp50(off * std::cos(angle)), Mp50(off * std::sin(angle)));
  }
  const auto step = reference::block_control_step(spec, c, drawn.in, drawn.refs);
  RC_PRE(step.saturated);
  const Reaching r = reaching_terms(spec, c, step);
  const Mp50 scale = step.x2d_next.norm() + step.phi.norm() + r.S.norm() + r.radius;
  // The identity of the saturated case, then the decrease inside the region.
  RC_ASSERT(abs(r.S_next.norm() - ((r.S + r.d).norm() - r.radius)) <= kRound * scale);
  const bool inside = r.d.norm() < r.radius;
  RC_TAG(near_tracking, inside ? "inside (13)" : "outside (13)");
  if (inside) RC_ASSERT(r.S.norm() - r.S_next.norm() >= (r.radius - r.d.norm()) - kRound * scale);
}

// Outside the region the decrease fails: a state already on its desired current (S_k = 0,
// i_k = x2d_k) with a reference that jumps by 60 rad/s two samples ahead needs
// ||x2d_{k+1} - phi_k|| far above r, so the step saturates and ||S_{k+1}|| > 0 = ||S_k||.
TEST(BlockControlReaching, OutsideCondition13TheNormCanGrow) {
  auto spec = table2_spec<Mp50>();
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  reference::BlockControlInput<Mp50> in{Mp50(50), AlphaBetaVec<Mp50>(Mp50("0.3"), Mp50("0.2")),
                                        AlphaBetaVec<Mp50>(Mp50(0), Mp50(0)), Mp50(0), Mp50(0)};
  reference::BlockControlRefs<Mp50> refs{{Mp50(50), Mp50(50), Mp50(110)}, {Mp50("0.13"), Mp50("0.13"), Mp50("0.13")}};
  // x2d_k depends on i_k only through step 10's |i_k|^2 term ((1-a)^2 M^2 ~ 8e-5): a few
  // fixed-point sweeps put i_k on x2d_k to working precision.
  reference::BlockControlStep<Mp50> step;
  for (int sweep = 0; sweep < 40; ++sweep) {
    step = reference::block_control_step(spec, c, in, refs);
    in.i = step.x2d;
    in.Im_hat = step.x2d.norm();  // Im_hat_next = |i_k| then, whatever g
  }
  step = reference::block_control_step(spec, c, in, refs);
  const Reaching r = reaching_terms(spec, c, step);
  ASSERT_TRUE(step.saturated) << static_cast<double>(step.u_eq_norm);
  EXPECT_LT(static_cast<double>(r.S.norm()), 1e-30);
  EXPECT_GE(r.d.norm(), r.radius);  // outside condition (13), as it must be
  EXPECT_GT(r.S_next.norm(), r.S.norm() + Mp50(1));  // grows by more than 1 A
}

}  // namespace
}  // namespace imsmc::test::laws
