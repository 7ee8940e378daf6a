// Glue from the production Gains records (the coefficients the firmware runs) to the proof
// obligations' exact inputs: every deployed float/double is converted exactly, never rounded.
// What a Gains record does not carry (the plant A, B, the Riccati weight Q, the Lyapunov
// matrix P, r, the spec's alpha T) comes from the spec / reference design, as exact rationals.
#ifndef IMSMC_PROOFS_DEPLOYED_HPP
#define IMSMC_PROOFS_DEPLOYED_HPP

#include <cstddef>

#include "imsmc/production/gains.hpp"
#include "imsmc/proofs/obligations.hpp"

namespace imsmc::proofs {

/// Certificate input for prove_block_control from the deployed block-control and flux/load
/// observer records (paper 2): k1, k2, u0, g from `control`; l1, l2, T/J and a from `observer`
/// (the observer's own stored coefficients, which its error recursion runs on).
/// `alpha_T` is the exact alpha T = (Rr/Lr) T of the spec (see exact_alpha_T).
template <typename T>
BlockControlCertificateInput block_control_input(
    const production::BlockControlGains<T>& control,
    const production::FluxLoadObserverGains<T>& observer, const Rational& alpha_T) {
  BlockControlCertificateInput in;
  in.k1 = exact(control.k1, "gains.k1");
  in.k2 = exact(control.k2, "gains.k2");
  in.u0 = exact(control.u0, "gains.u0");
  in.g = exact(control.g, "gains.g");
  in.l1 = exact(observer.l1, "gains.l1");
  in.l2 = exact(observer.l2, "gains.l2");
  in.T_over_J = exact(observer.T_over_J, "gains.T_over_J");
  in.alpha_T = alpha_T;
  in.a = exact(observer.a, "gains.a");
  in.sigma_over_T = exact(control.sigma_over_T, "gains.sigma_over_T");
  return in;
}

/// alpha T = (Rr / Lr) T exactly, from the spec's values (e.g. exact_text("10.1")).
inline Rational exact_alpha_T(const Rational& Rr, const Rational& Lr, const Rational& T_s) {
  return Rr / Lr * T_s;
}

/// Certificate input for prove_continuous_sector from the deployed continuous PR-sector record
/// (S, SB, Delta, alpha as stored) and the spec/design values the record does not carry:
/// A (n x n), B (n x 1), Q, r (R = (1 - r) Q exactly), the design gain K, and a Lyapunov
/// matrix P (the reference design's P, exact; it is only a candidate, the firmware never uses
/// it). The record folds K into G = (S A + K S)/SB: the stored G is what
/// pr_continuous.active_decrease checks; K feeds only the gain-hypothesis obligation.
template <typename T, std::size_t N>
ContinuousSectorCertificateInput continuous_sector_input(
    const production::PrSectorContinuousGains<T, N>& gains, const Matrix& A, const Matrix& B,
    const Matrix& Q, const Rational& r, const Rational& K, const Matrix& P,
    const Rational& eps) {
  ContinuousSectorCertificateInput in;
  in.A = A;
  in.B = B;
  in.Q = Q;
  in.r = r;
  in.K = K;
  in.P = P;
  in.R = (1 - r) * Q;
  in.eps = eps;
  in.alpha = exact(gains.alpha, "gains.alpha");
  in.SB = exact(gains.SB, "gains.SB");
  in.S = Matrix(1, N);
  in.G = Matrix(1, N);
  in.Delta = Matrix(N, N);
  for (std::size_t i = 0; i < N; ++i) {
    in.S(0, i) = exact(gains.S[i], "gains.S");
    (*in.G)(0, i) = exact(gains.G[i], "gains.G");
    for (std::size_t j = 0; j < N; ++j) in.Delta(i, j) = exact(gains.Delta[i][j], "gains.Delta");
  }
  return in;
}

}  // namespace imsmc::proofs

#endif  // IMSMC_PROOFS_DEPLOYED_HPP
