// Paper 2 test support: Table 1/2 specs, generators of controller inputs, and an independent
// transcription of the discrete model of [P2 (4)] (the plant the block control is
// designed on), written here from [P2 (4)] so the laws' properties do not depend on the motor module.
#ifndef IMSMC_TESTS_LAWS_PAPER2_LAWS_TEST_SUPPORT_HPP
#define IMSMC_TESTS_LAWS_PAPER2_LAWS_TEST_SUPPORT_HPP

#include <rapidcheck.h>

#include <cmath>
#include <utility>

#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/generators.hpp"
#include "support/paper_configs.hpp"

namespace imsmc::test::laws {

/// Paper 2 Table 1 (motor) and Table 2 (gains), T = 1 ms.
template <typename T>
reference::BlockControlSpec<T> table2_spec() {
  using S = reference::BlockControlSpec<T>;
  const std::pair<T S::*, const char*> table2[] = {{&S::T_s, "0.001"}, {&S::k1, "0.9"}, {&S::k2, "0.9"},
                                                   {&S::u0, "330"},    {&S::g, "1.9"},   {&S::l1, "0.5"},
                                                   {&S::l2, "-0.5"}};
  S s;
  s.motor = table1_machine<T>();
  for (const auto& [field, decimal] : table2) s.*field = reference::parse_scalar<T>(decimal);
  return s;
}

inline rc::Gen<double> uniform(double lo, double hi) { return full_range(gen_real(lo, hi)); }

/// Room for the rounding of every chain of Mp50 operations the paper-2 properties compare:
/// about 2e6 unit roundoffs of Mp50.
inline const reference::Mp50 kRound("1e-44");

/// Plant state of the [P2 (4)] discrete model.
template <typename T>
struct Plant2 {
  T omega;
  reference::AlphaBetaVec<T> psi, i;
};

/// [P2 (4)]: omega+ = omega + c1 tau - (T/J) TL; dth = T omega + (mu/alpha)(T - (1-a)/alpha) tau
/// - TL T^2/(2J); Psi+ = R(np dth)(a Psi + (1-a) M I); I+ = I + T(alpha beta Psi - np beta omega
/// J Psi - gamma I) + (T/sigma) u, with tau = i_beta psi_alpha - i_alpha psi_beta.
template <typename T>
Plant2<T> item5_step(const reference::BlockControlSpec<T>& spec, const reference::Paper2Constants<T>& c,
                     const Plant2<T>& x, const reference::AlphaBetaVec<T>& u, const T& TL) {
  using std::cos;
  using std::sin;
  const auto& m = spec.motor;
  const T h = spec.T_s;
  const T tau = x.i(1) * x.psi(0) - x.i(0) * x.psi(1);
  Plant2<T> n;
  n.omega = x.omega + c.c1 * tau - h / m.J * TL;
  const T dth = h * x.omega + c.mu / c.alpha * (h - (T(1) - c.a) / c.alpha) * tau - TL * h * h / (T(2) * m.J);
  const T ang = m.np * dth;
  const reference::AlphaBetaVec<T> v = c.a * x.psi + (T(1) - c.a) * m.M * x.i;
  n.psi = reference::AlphaBetaVec<T>(cos(ang) * v(0) - sin(ang) * v(1), sin(ang) * v(0) + cos(ang) * v(1));
  const reference::AlphaBetaVec<T> Jpsi(-x.psi(1), x.psi(0));
  n.i = x.i + h * (c.alpha * c.beta * x.psi - m.np * c.beta * x.omega * Jpsi - c.gamma * x.i) + h / c.sigma * u;
  return n;
}

/// Draws (inside a RapidCheck property) a controller input near a tracking situation: speed in
/// [-150, 150] rad/s, flux magnitude in [0.05, 0.7] Wb at any angle, currents in [-6, 6] A, load in
/// [-1.5, 1.5] N m, Im_hat in [0, 8] A; references offset from the state by up to `speed_spread`
/// rad/s and `flux_spread` Wb^2. All values are doubles, exact in every scalar.
template <typename T>
struct DrawnInput {
  reference::BlockControlInput<T> in;
  reference::BlockControlRefs<T> refs;
};

template <typename T>
DrawnInput<T> draw_input(double speed_spread, double flux_spread) {
  const double omega = *uniform(-150, 150);
  const double mag = *uniform(0.05, 0.7);
  const double angle = *uniform(-3.14159, 3.14159);
  DrawnInput<T> d;
  d.in.omega = T(omega);
  d.in.psi = reference::AlphaBetaVec<T>(T(mag * std::cos(angle)), T(mag * std::sin(angle)));
  d.in.i = reference::AlphaBetaVec<T>(T(*uniform(-6, 6)), T(*uniform(-6, 6)));
  d.in.TL = T(*uniform(-1.5, 1.5));
  d.in.Im_hat = T(*uniform(0, 8));
  const double psi2 = static_cast<double>(d.in.psi.squaredNorm());
  for (int k = 0; k < 3; ++k) {
    d.refs.omega_r[static_cast<std::size_t>(k)] = T(omega + *uniform(-speed_spread, speed_spread));
    d.refs.psi_r[static_cast<std::size_t>(k)] = T(psi2 + *uniform(-flux_spread, flux_spread));
  }
  return d;
}

}  // namespace imsmc::test::laws

#endif  // IMSMC_TESTS_LAWS_PAPER2_LAWS_TEST_SUPPORT_HPP
