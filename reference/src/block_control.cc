// Block-control law of paper 2, transcribed step by step from the per-step algorithm
// (docs/equations.md [P2 steps]); instantiated for every reference scalar.
#include "imsmc/reference/block_control.hpp"

#include <cmath>
#include <string>

#include "imsmc/reference/errors.hpp"
#include "rotation.hpp"

namespace imsmc::reference {
namespace {

/// J v = [[0,-1],[1,0]] v = [-v_beta, v_alpha].
template <typename T>
AlphaBetaVec<T> apply_J(const AlphaBetaVec<T>& v) {
  return AlphaBetaVec<T>(-v(1), v(0));
}

}  // namespace

template <typename T>
Eigen::Matrix<T, 2, 2> block_W(const AlphaBetaVec<T>& psi) {
  Eigen::Matrix<T, 2, 2> W;
  W << -psi(1), psi(0), psi(0), psi(1);
  return W;
}

template <typename T>
AlphaBetaVec<T> block_desired_current(const Paper2Constants<T>& c, const AlphaBetaVec<T>& psi,
                                      const AlphaBetaVec<T>& v, const char* field) {
  const T norm2 = psi.squaredNorm();
  if (norm2 == T(0)) {
    throw InputError("singular_flux", field,
                     "the flux is zero, where B_1 = diag(c1, c2) W(Psi) is singular");
  }
  // W(Psi)^{-1} = W(Psi) / |Psi|^2, and the inverse of diag(c1,c2) W is W^{-1} diag(1/c1, 1/c2).
  const AlphaBetaVec<T> scaled(v(0) / c.c1, v(1) / c.c2);
  return AlphaBetaVec<T>(block_W(psi) * scaled / norm2);
}

template <typename T>
BlockControlStep<T> block_control_step(const BlockControlSpec<T>& spec, const Paper2Constants<T>& c,
                                       const BlockControlInput<T>& in, const BlockControlRefs<T>& refs) {
  using std::sqrt;
  const auto& m = spec.motor;
  const T& Ts = spec.T_s;
  const T TJ = Ts / m.J;  // T/J
  const T one_minus_a = T(1) - c.a;
  BlockControlStep<T> out;

  // 1: Psi, TL are the plant's (full state) or the observer's estimates (observer mode).
  const AlphaBetaVec<T>& Psi = in.psi;
  const T& TL = in.TL;
  const T& w = in.omega;
  const AlphaBetaVec<T>& i = in.i;
  // 2: current-magnitude observer.
  const T Im = i.norm();
  out.Im_hat_next = in.Im_hat + spec.g * (Im - in.Im_hat);
  // 3: tau = i^T J Psi = i_beta psi_alpha - i_alpha psi_beta.
  const T tau = i(1) * Psi(0) - i(0) * Psi(1);
  // 4: predicted speed.
  out.omega_next = w + c.c1 * tau - TJ * TL;
  // 5: rotation angle over the step.
  T dth;
  if (spec.mode == BlockControlMode::kObserver) {
    dth = Ts * w;  // G_k = R(n_p T w_k)
  } else {
    dth = Ts * w + c.mu / c.alpha * (Ts - one_minus_a / c.alpha) * tau - TL * Ts * Ts / (T(2) * m.J);
  }
  // 6: predicted flux.
  out.psi_next = detail::rotation(T(m.np * dth)) * (c.a * Psi + one_minus_a * m.M * i);
  // 7: squared magnitudes.
  const T psi = Psi.squaredNorm();
  const T psi1 = out.psi_next.squaredNorm();
  const T aa = c.a * c.a;
  const T bM2 = one_minus_a * one_minus_a * m.M * m.M;  // (1-a)^2 M^2
  const AlphaBetaVec<T> K1z_scale(spec.k1, spec.k2);
  // 8: first error.
  out.z1 = AlphaBetaVec<T>(w - refs.omega_r[0], psi - refs.psi_r[0]);
  // 9: f1.
  const AlphaBetaVec<T> f1(w - TJ * TL - refs.omega_r[1], aa * psi + bM2 * i.squaredNorm() - refs.psi_r[1]);
  // 10: desired current and sliding variable.
  out.x2d = block_desired_current(c, Psi, AlphaBetaVec<T>(-f1 + K1z_scale.cwiseProduct(out.z1)), "x");
  out.S = out.x2d - i;
  // 11: first error at k+1.
  out.z1_next = AlphaBetaVec<T>(out.omega_next - refs.omega_r[1], psi1 - refs.psi_r[1]);
  // 12: f1 one step ahead, with |i_{k+1}|^2 replaced by Im_hat_next^2 (T_L held).
  const AlphaBetaVec<T> f1b(out.omega_next - TJ * TL - refs.omega_r[2],
                            aa * psi1 + bM2 * out.Im_hat_next * out.Im_hat_next - refs.psi_r[2]);
  // 13: desired current at k+1.
  out.x2d_next = block_desired_current(c, out.psi_next,
                                       AlphaBetaVec<T>(-f1b + K1z_scale.cwiseProduct(out.z1_next)), "x");
  // 14: Euler current drift.
  out.phi = i + Ts * (c.alpha * c.beta * Psi - m.np * c.beta * w * apply_J(Psi) - c.gamma * i);
  // 15: deadbeat equivalent control.
  out.u_eq = c.sigma / Ts * (out.x2d_next - out.phi);
  // 16: saturation.
  out.u_eq_norm = out.u_eq.norm();
  out.margin_saturation = out.u_eq_norm - spec.u0;
  out.saturated = out.u_eq_norm > spec.u0;
  out.u = out.saturated ? AlphaBetaVec<T>(spec.u0 * out.u_eq / out.u_eq_norm) : out.u_eq;
  return out;
}

#define IMSMC_BLOCK_CONTROL_INSTANTIATE(T)                                                           \
  template Eigen::Matrix<T, 2, 2> block_W<T>(const AlphaBetaVec<T>&);                                \
  template AlphaBetaVec<T> block_desired_current<T>(const Paper2Constants<T>&, const AlphaBetaVec<T>&, \
                                                    const AlphaBetaVec<T>&, const char*);            \
  template BlockControlStep<T> block_control_step<T>(const BlockControlSpec<T>&,                     \
                                                     const Paper2Constants<T>&,                      \
                                                     const BlockControlInput<T>&,                    \
                                                     const BlockControlRefs<T>&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_BLOCK_CONTROL_INSTANTIATE)

}  // namespace imsmc::reference
