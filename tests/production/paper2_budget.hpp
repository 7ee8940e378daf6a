// Exact paper-2 constants (long double, [P2 (1)], [P2 (5)-(8)], [P2 (15)]) and the production tests' view of
// the running-error budgets of the block-control, observer and motor cores. The budget rules and
// evaluators themselves are stated once, in oracle/include/imsmc/oracle/compare/paper2_budget.hpp
// (templated on the scalar the bounds are computed in); this header only evaluates them in long
// double with the coefficients transcribed here, under the signatures the tests use.
#ifndef IMSMC_TESTS_PRODUCTION_PAPER2_BUDGET_HPP
#define IMSMC_TESTS_PRODUCTION_PAPER2_BUDGET_HPP

#include <array>
#include <cmath>

#include "imsmc/oracle/compare/paper2_budget.hpp"
#include "production_test_util.hpp"

namespace imsmc::production::test {

/// [P2 (1)] constants for T = 1 ms and the Table 1 machine, in long double.
struct Paper2Exact {
  LD T = 0.001L, alpha, sigma, beta, gamma, mu, a, c1, c2, c_theta, J, M, np;
};
inline Paper2Exact paper2_exact() {
  const MotorParameters<LD> m = paper2_motor();
  Paper2Exact p{};
  p.J = m.J;
  p.M = m.M;
  p.np = m.np;
  p.alpha = m.Rr / m.Lr;
  p.sigma = m.Ls - m.M * m.M / m.Lr;
  p.beta = m.M / (p.sigma * m.Lr);
  p.gamma = m.M * m.M * m.Rr / (p.sigma * m.Lr * m.Lr) + m.Rs / p.sigma;
  p.mu = 1.5L * m.np * m.M / (m.J * m.Lr);
  p.a = std::exp(-p.alpha * p.T);
  p.c1 = p.mu / p.alpha * (1 - p.a);
  p.c2 = 2 * p.a * (1 - p.a) * m.M;
  // T - (1-a)/alpha: alpha T = 0.0245, so direct evaluation loses ~2 of long double's 19
  // digits, still far below double's 16 (this is an independent transcription of the builder).
  p.c_theta = p.mu / p.alpha * (p.T - (1 - p.a) / p.alpha);
  return p;
}

/// The paper-2 coefficients in long double (the builder's formulas transcribed from [P2 (1)];
/// each within 4 eps_LD of exact, the coefficient slack of oracle/paper2_budget.hpp).
inline oracle::budget::BasicPaper2Coefficients<LD> paper2_coefficients_ld(LD k1, LD k2, LD u0, LD g, LD l1, LD l2) {
  const Paper2Exact p = paper2_exact();
  oracle::budget::BasicPaper2Coefficients<LD> k{};
  k.T_s = p.T, k.a = p.a, k.a2 = p.a * p.a, k.c1 = p.c1, k.inv_c1 = 1 / p.c1, k.inv_c2 = 1 / p.c2;
  k.T_over_J = p.T / p.J, k.c_theta = p.c_theta, k.c_load_theta = p.T * p.T / (2 * p.J), k.np = p.np;
  k.npT = p.np * p.T, k.m_i = (1 - p.a) * p.M, k.m2 = (1 - p.a) * (1 - p.a) * p.M * p.M;
  k.phi_ii = 1 - p.T * p.gamma, k.phi_ipsi = p.T * p.alpha * p.beta, k.phi_wpsi = p.T * p.np * p.beta;
  k.sigma_over_T = p.sigma / p.T, k.T_over_sigma = p.T / p.sigma;
  k.k1 = k1, k.k2 = k2, k.u0 = u0, k.u0_sq = u0 * u0, k.g = g, k.l1 = l1, k.l2 = l2;
  return k;
}

/// A value with its error bound in long double (oracle/paper2_budget.hpp's Er).
template <typename T>
using Budget = oracle::budget::Er<T, LD>;

template <typename T>
struct BlockControlBudget {
  std::array<Budget<T>, 2> u, ueq, S;
  Budget<T> imh_next;
  bool saturated;
};

/// Budget of BlockControl::step (oracle::budget::block_control_budget in long double). `rounded`
/// says whether the inputs were rounded to T (decimal vectors) or are exact T values (property
/// tests).
template <typename T>
BlockControlBudget<T> block_control_budget(bool observer_mode, LD k1, LD k2, LD u0, LD g_obs,
                                           LD w_, LD ia_, LD ib_, LD pa_, LD pb_, LD TL_,
                                           const std::array<LD, 3>& wr_, const std::array<LD, 3>& pr_,
                                           LD imh_, bool rounded) {
  const oracle::budget::BasicBlockControlPoint<LD> x{w_, ia_, ib_, pa_, pb_, TL_, imh_, wr_, pr_};
  const auto e = oracle::budget::block_control_budget<T>(paper2_coefficients_ld(k1, k2, u0, g_obs, 0, 0),
                                                         observer_mode, x, rounded);
  BlockControlBudget<T> b{};
  b.saturated = e.n2.v > u0 * u0;
  b.u = b.saturated ? e.u_sat : e.u_eq;
  b.ueq = e.u_eq;
  b.S = e.S;
  b.imh_next = e.im_hat_next;
  return b;
}

/// Budget of MotorDiscrete::advance: omega, psi_a, psi_b, i_a, i_b, theta.
template <typename T>
std::array<Budget<T>, 6> motor_budget(const std::array<LD, 6>& x_, LD ua_, LD ub_, LD TL_, bool rounded) {
  return oracle::budget::motor_budget<T>(paper2_coefficients_ld(0, 0, 0, 0, 0, 0), x_, ua_, ub_, TL_, rounded);
}

/// Budget of FluxLoadObserver::advance: omega_hat, TL_hat, psi_hat_a, psi_hat_b.
template <typename T>
std::array<Budget<T>, 4> observer_budget(LD l1_, LD l2_, LD w_, LD ia_, LD ib_, LD wh_, LD tlh_, LD pha_,
                                         LD phb_, bool rounded) {
  return oracle::budget::observer_budget<T>(paper2_coefficients_ld(0, 0, 0, 0, l1_, l2_), w_, ia_, ib_, wh_, tlh_,
                                            pha_, phb_, rounded);
}

}  // namespace imsmc::production::test

#endif  // IMSMC_TESTS_PRODUCTION_PAPER2_BUDGET_HPP
