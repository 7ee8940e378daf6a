// The flux/load observer (15) of paper 2 against the TRUE plant: the continuous model [P2 (1)]
// integrated exactly (Taylor flow, 32 substeps per sample, voltage held), with the plant's own
// rotation and current variation inside each step, started from a flux and a load the observer
// does not know. Errors e_psi = Psi - psi_hat, e_w = w - w_hat, e_L = TL - TL_hat.
//
// Bounds, from the error dynamics [P2 (16)-(19)] plus the model mismatch (derived here):
// * Flux. In rotor coordinates Y = R(-np theta) Psi, X = R(-np theta) I the model is exactly
//   Y' = -alpha Y + alpha M X, so Y_{k+1} = a Y_k + (1 - a) M X_k + dY_k with
//   |dY_k| <= (1 - a) M max_s |X(s) - X_k| (the kernel alpha e^{-alpha (T - s)} integrates to 1 - a).
//   Back in alpha-beta, Psi_{k+1} = R(np dth_k) v_k + R(np theta_{k+1}) dY_k, v_k = a Psi_k +
//   (1 - a) M i_k, while psi_hat_{k+1} = G_k (a psi_hat_k + (1 - a) M i_k), G_k = R(np T w_k):
//     e_{k+1} = a G_k e_k + r_k,  |r_k| <= eta_k := np |dth_k - T w_k| |v_k| + (1 - a) M max_s |X(s) - X_k|
//   (|R(p) - R(q)| <= |p - q|), hence |e_psi_k| <= B_k with B_0 = |e_psi_0|, B_{k+1} = a B_k + eta_k.
// * Speed and load. With tau = i^T J Psi, the true speed obeys w_{k+1} = w_k + c1 tau_k -
//   (T/J) TL + rho_k, |rho_k| <= mu T max_s |tau(s) - e^{-alpha s} tau_k| (the discrete model is the
//   flow with X held, where tau(s) = e^{-alpha s} tau_k). With E = [e_w; e_L] and M18 of (18):
//     E_{k+1} = M18 E_k + [c1 i_k^T J e_psi_k + rho_k; 0],
//   so |E_k| <= ||M18^k|| |E_0| + sum_j ||M18^(k-1-j)|| (c1 |i_j| B_j + |rho_j|bound).
// The sup over a step is taken on the 32 substep samples (the signals are smooth; the sampling
// error is second order in T/32) and inflated by 10 %.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/observers.hpp"
#include "paper2_laws_test_support.hpp"

namespace imsmc::test::laws {
namespace {

using reference::AlphaBetaVec;
using reference::MotorState2;
using V = AlphaBetaVec<double>;

constexpr int kSubsteps = 32;
constexpr double kSupInflation = 1.1;

V rot(double angle, const V& v) {
  return V(std::cos(angle) * v(0) - std::sin(angle) * v(1), std::sin(angle) * v(0) + std::cos(angle) * v(1));
}
V psi_of(const MotorState2<double>& x) { return V(x.psi_alpha, x.psi_beta); }
V i_of(const MotorState2<double>& x) { return V(x.i_alpha, x.i_beta); }
double tau_of(const MotorState2<double>& x) { return x.i_beta * x.psi_alpha - x.i_alpha * x.psi_beta; }

struct Scenario {
  V psi0;        // plant flux at t = 0 [Wb] (the observer starts from paper 2's 0.001 Wb)
  double TL;     // constant load [N m] (the observer starts from 0)
  double U0, f;  // open-loop rotating voltage U0 [V] at f [Hz], held over each sample
  int steps;
};

struct ObserverRun {
  std::vector<double> e_psi, B_psi, e_E, B_E;
};

ObserverRun run_observer(const Scenario& sc) {
  const auto spec = table2_spec<double>();
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const double T = spec.T_s, np = spec.motor.np, M = spec.motor.M;
  MotorState2<double> x{0.0, sc.psi0(0), sc.psi0(1), 0.0, 0.0, 0.0};
  reference::FluxLoadEstimate<double> est{0.0, 0.0, V(0.001, 0.001)};
  const Eigen::Matrix2d M18 = reference::observer_error_matrix(spec.l1, spec.l2, T / spec.motor.J);
  std::vector<double> eta, beta_rho, i_norm;
  ObserverRun out;
  double B = (psi_of(x) - est.psi_hat).norm();
  for (int k = 0; k < sc.steps; ++k) {
    out.e_psi.push_back((psi_of(x) - est.psi_hat).norm());
    out.B_psi.push_back(B);
    out.e_E.push_back(Eigen::Vector2d(x.omega - est.omega_hat, sc.TL - est.TL_hat).norm());
    const double t = k * T;
    const reference::Voltage2<double> u{sc.U0 * std::cos(2 * std::numbers::pi * sc.f * t), sc.U0 * std::sin(2 * std::numbers::pi * sc.f * t)};
    const V X_k = rot(-np * x.theta, i_of(x));
    double dX = 0, dtau = 0;
    MotorState2<double> y = x;
    for (int s = 1; s <= kSubsteps; ++s) {
      y = reference::paper2_continuous_flow(spec.motor, T / kSubsteps, y, u, sc.TL);
      dX = std::max(dX, (rot(-np * y.theta, i_of(y)) - X_k).norm());
      dtau = std::max(dtau, std::abs(tau_of(y) - std::exp(-c.alpha * T * s / kSubsteps) * tau_of(x)));
    }
    const V v = c.a * psi_of(x) + (1 - c.a) * M * i_of(x);
    eta.push_back(np * std::abs((y.theta - x.theta) - T * x.omega) * v.norm() + (1 - c.a) * M * kSupInflation * dX);
    beta_rho.push_back(c.mu * T * kSupInflation * dtau);
    i_norm.push_back(i_of(x).norm());
    est = reference::flux_load_observer_step(spec, c, x.omega, i_of(x), est);
    x = y;
    B = c.a * B + eta.back();
  }
  // |E_k| <= ||M18^k|| |E_0| + sum_j ||M18^(k-1-j)|| (c1 |i_j| B_j + rho_j).
  std::vector<double> pow_norm{1.0};
  Eigen::Matrix2d Mp = Eigen::Matrix2d::Identity();
  for (int k = 1; k <= sc.steps; ++k) {
    Mp = M18 * Mp;
    pow_norm.push_back(Mp.norm());  // Frobenius >= spectral
  }
  for (int k = 0; k < sc.steps; ++k) {
    double bound = pow_norm[static_cast<std::size_t>(k)] * out.e_E[0];
    for (int j = 0; j < k; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      bound += pow_norm[static_cast<std::size_t>(k - 1 - j)] * (c.c1 * i_norm[uj] * out.B_psi[uj] + beta_rho[uj]);
    }
    out.B_E.push_back(bound);
  }
  return out;
}

TEST(ObserverOnTruePlant, ErrorsStayWithinTheDerivedBoundsAndConverge) {
  // Two plants the observer does not know: flux 0.3 resp. 0.45 Wb against its 0.001 Wb, load
  // 0.8 resp. -1.1 N m against its 0, driven by rotating voltages (10 Hz, 60 V; 5 Hz, 40 V).
  for (const Scenario& sc : {Scenario{V(0.3, 0.1), 0.8, 60.0, 10.0, 800}, Scenario{V(-0.2, 0.4), -1.1, 40.0, 5.0, 800}}) {
    const ObserverRun r = run_observer(sc);
    for (std::size_t k = 0; k < r.e_psi.size(); ++k) {
      ASSERT_LE(r.e_psi[k], r.B_psi[k] * (1 + 1e-9) + 1e-12) << "flux, step " << k;
      ASSERT_LE(r.e_E[k], r.B_E[k] * (1 + 1e-9) + 1e-12) << "speed/load, step " << k;
    }
    // The bounds themselves show convergence from the unknown start: after 800 samples the
    // flux bound has shed the initial error (a^800 ~ 3e-9) down to the mismatch floor
    // ~ eta/(1 - a), and the speed/load bound (||M18^800|| ~ 1e-12 plus the forced part) is a
    // fraction of the initial load error |E_0| = |TL|.
    EXPECT_LT(r.B_psi.back(), 0.25 * r.e_psi.front());
    EXPECT_LT(r.B_E.back(), 0.25 * r.e_E.front());
  }
}

}  // namespace
}  // namespace imsmc::test::laws
