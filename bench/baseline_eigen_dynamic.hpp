// Baseline for the per-step benchmarks: the control laws transcribed straightforwardly with
// dynamic-size Eigen matrices (Eigen::MatrixXd/VectorXd), the way a user would first write them
// from docs/equations.md ([P1 (47)], [P2 steps], [P2 (15)]): no precomputed rows, an explicit matrix inverse, heap temporaries.
// double only. Not used by any test or by production; it only sets the bar in bench/.
#ifndef IMSMC_BENCH_BASELINE_EIGEN_DYNAMIC_HPP
#define IMSMC_BENCH_BASELINE_EIGEN_DYNAMIC_HPP

#include <Eigen/Dense>
#include <cmath>

namespace imsmc::bench::baseline {

using Eigen::MatrixXd;
using Eigen::RowVectorXd;
using Eigen::VectorXd;

/// [P1 (47)]: u = 0 if |s| <= delta, else -(S_d Gamma)^{-1}(S_d Phi x + K_d sign(S_d Gamma s) delta).
struct PrSectorDiscrete {
  MatrixXd Phi, Delta;
  VectorXd Gamma;
  RowVectorXd S;
  double Kd;
  double step(const VectorXd& x) const {
    const double s = (S * x)(0);
    const double delta = std::sqrt((x.transpose() * Delta * x)(0));
    if (std::abs(s) <= delta) return 0.0;
    const double sg = (S * Gamma)(0);
    const double sgn = (sg * s > 0) ? 1.0 : -1.0;
    return -(1.0 / sg) * ((S * Phi * x)(0) + Kd * sgn * delta);
  }
};

/// [P1 (39)], [P1 (38)]: u = -sigma (SB)^{-1}(S A x + K s) with the hysteresis sigma.
struct PrSectorContinuous {
  MatrixXd A, Delta;
  VectorXd B;
  RowVectorXd S;
  double K, alpha;
  bool sigma = false;
  double step(const VectorXd& x) {
    const double s = (S * x)(0);
    const double delta = std::sqrt((x.transpose() * Delta * x)(0));
    if (std::abs(s) > delta) {
      sigma = true;
    } else if (std::abs(s) <= alpha * delta) {
      sigma = false;
    }
    if (!sigma) return 0.0;
    return -(1.0 / (S * B)(0)) * ((S * A * x)(0) + K * s);
  }
};

/// Paper-2 constants from the motor ([P2 (1)], [P2 (5)-(8)]).
struct Paper2 {
  double T, alpha, sigma, beta, gamma, mu, a, c1, c2, M, np, J;
  Paper2(double Rs, double Ls, double M_, double Rr, double Lr, double np_, double J_, double T_)
      : T(T_), M(M_), np(np_), J(J_) {
    alpha = Rr / Lr;
    sigma = Ls - M * M / Lr;
    beta = M / (sigma * Lr);
    gamma = M * M * Rr / (sigma * Lr * Lr) + Rs / sigma;
    mu = 1.5 * np * M / (J * Lr);
    a = std::exp(-alpha * T);
    c1 = mu / alpha * (1 - a);
    c2 = 2 * a * (1 - a) * M;
  }
  static MatrixXd J2() {
    MatrixXd Jm(2, 2);
    Jm << 0, -1, 1, 0;
    return Jm;
  }
  static MatrixXd rot(double phi) {
    MatrixXd R(2, 2);
    R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    return R;
  }
  static MatrixXd W(const VectorXd& psi) {
    MatrixXd Wm(2, 2);
    Wm << -psi(1), psi(0), psi(0), psi(1);
    return Wm;
  }
};

/// [P2 (4)] model step: state (omega, Psi, i, theta) as dynamic vectors.
struct MotorDiscrete {
  Paper2 p;
  struct State {
    double omega;
    VectorXd psi, i;
    double theta;
  };
  State step(const State& x, const VectorXd& u, double TL) const {
    const MatrixXd Jm = Paper2::J2();
    const double tau = (x.i.transpose() * Jm * x.psi)(0);
    State n;
    n.omega = x.omega + (p.mu / p.alpha) * (1 - p.a) * tau - (p.T / p.J) * TL;
    const double dth = p.T * x.omega + (p.mu / p.alpha) * (p.T - (1 - p.a) / p.alpha) * tau - TL * p.T * p.T / (2 * p.J);
    n.theta = x.theta + dth;
    n.psi = Paper2::rot(p.np * dth) * (p.a * x.psi + (1 - p.a) * p.M * x.i);
    const VectorXd phi = x.i + p.T * (p.alpha * p.beta * x.psi - p.np * p.beta * x.omega * Jm * x.psi - p.gamma * x.i);
    n.i = phi + (p.T / p.sigma) * u;
    return n;
  }
};

/// [P2 (15)] observer step.
struct FluxLoadObserver {
  Paper2 p;
  double l1, l2;
  struct Estimate {
    double omega_hat, TL_hat;
    VectorXd psi_hat;
  };
  Estimate step(const Estimate& e, double omega, const VectorXd& i) const {
    const MatrixXd Jm = Paper2::J2();
    Estimate n;
    n.omega_hat = omega + p.c1 * (i.transpose() * Jm * e.psi_hat)(0) - (p.T / p.J) * e.TL_hat + l1 * (omega - e.omega_hat);
    n.TL_hat = e.TL_hat + l2 * (omega - e.omega_hat);
    const MatrixXd G = Paper2::rot(p.np * p.T * omega);
    n.psi_hat = p.a * G * e.psi_hat + (1 - p.a) * p.M * G * i;
    return n;
  }
};

/// [P2 steps] per-step algorithm (full state), literally.
struct BlockControl {
  Paper2 p;
  double k1, k2, u0, g;
  double imh = 0;
  VectorXd S = VectorXd::Zero(2);
  struct Input {
    double omega;
    VectorXd i, psi;
    double TL;
    VectorXd wr, psir;  // 3 values each: t, t+T, t+2T
  };
  VectorXd step(const Input& in) {
    const MatrixXd Jm = Paper2::J2();
    MatrixXd K1 = MatrixXd::Zero(2, 2);
    K1(0, 0) = k1;
    K1(1, 1) = k2;
    MatrixXd D = MatrixXd::Zero(2, 2);
    D(0, 0) = p.c1;
    D(1, 1) = p.c2;
    const double imh_next = imh + g * (in.i.norm() - imh);
    const double tau = (in.i.transpose() * Jm * in.psi)(0);
    const double w1 = in.omega + p.c1 * tau - (p.T / p.J) * in.TL;
    const double dth = p.T * in.omega + (p.mu / p.alpha) * (p.T - (1 - p.a) / p.alpha) * tau - in.TL * p.T * p.T / (2 * p.J);
    const VectorXd psi1v = Paper2::rot(p.np * dth) * (p.a * in.psi + (1 - p.a) * p.M * in.i);
    const double psi = in.psi.squaredNorm(), psi1 = psi1v.squaredNorm();
    VectorXd z1(2), f1(2);
    z1 << in.omega - in.wr(0), psi - in.psir(0);
    f1 << in.omega - (p.T / p.J) * in.TL - in.wr(1),
        p.a * p.a * psi + (1 - p.a) * (1 - p.a) * p.M * p.M * in.i.squaredNorm() - in.psir(1);
    const VectorXd x2d = (D * Paper2::W(in.psi)).inverse() * (-f1 + K1 * z1);
    S = x2d - in.i;  // sliding variable (monitoring)
    VectorXd z1n(2), f1b(2);
    z1n << w1 - in.wr(1), psi1 - in.psir(1);
    f1b << w1 - (p.T / p.J) * in.TL - in.wr(2),
        p.a * p.a * psi1 + (1 - p.a) * (1 - p.a) * p.M * p.M * imh_next * imh_next - in.psir(2);
    const VectorXd x2d1 = (D * Paper2::W(psi1v)).inverse() * (-f1b + K1 * z1n);
    const VectorXd phi = in.i + p.T * (p.alpha * p.beta * in.psi - p.np * p.beta * in.omega * Jm * in.psi - p.gamma * in.i);
    VectorXd ueq = (p.sigma / p.T) * (x2d1 - phi);
    imh = imh_next;
    if (ueq.norm() > u0) ueq = u0 * ueq / ueq.norm();
    return ueq;
  }
};

}  // namespace imsmc::bench::baseline

#endif  // IMSMC_BENCH_BASELINE_EIGEN_DYNAMIC_HPP
