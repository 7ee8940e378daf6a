// Paper 2 alpha-beta model: flow over one sample with the input held, by a Taylor-series method
// at working precision (motor_paper2.hpp documents the order and step-size rule).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/motor_paper2.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference {

namespace {

enum Component : int { kOmega = 0, kPsiA, kPsiB, kIA, kIB, kTheta, kCount };

/// Far beyond any physical state: a 1 ms sample takes 1 step, 10 ms about 7.
constexpr std::size_t kMaxSteps = 1000000;

}  // namespace

template <typename T>
MotorState2<T> paper2_continuous_flow(const MotorParams<T>& m, const T& Ts,
                                      const MotorState2<T>& x0, const Voltage2<T>& u, const T& TL,
                                      FlowStats* stats) {
  using std::abs;
  using std::log;
  const Paper2Constants<T> c = paper2_constants(m, Ts);
  const int p = precision_bits<T>();
  // e^{-2(N+1)} <= 2^{-p} needs N + 1 >= p ln2 / 2; +3 leaves margin for the step safety factor.
  const int N = static_cast<int>(std::ceil(p * std::log(2.0) / 2.0)) + 3;

  const T alpha_M = c.alpha * m.M;
  const T alpha_beta = c.alpha * c.beta;
  const T np_beta = m.np * c.beta;
  const T load = TL / m.J;
  const T ua = u.u_alpha / c.sigma;
  const T ub = u.u_beta / c.sigma;

  std::array<std::vector<T>, kCount> cf;
  for (auto& v : cf) v.assign(static_cast<std::size_t>(N) + 1, T(0));
  std::array<T, kCount> x{x0.omega, x0.psi_alpha, x0.psi_beta, x0.i_alpha, x0.i_beta, x0.theta};

  T t(0);
  std::size_t steps = 0;
  while (t < Ts) {
    for (int i = 0; i < kCount; ++i) cf[i][0] = x[i];
    const auto& w = cf[kOmega];
    const auto& pa = cf[kPsiA];
    const auto& pb = cf[kPsiB];
    const auto& ia = cf[kIA];
    const auto& ib = cf[kIB];
    for (int k = 0; k < N; ++k) {
      // k-th Taylor coefficient of each bilinear product (Cauchy products).
      T w_pb(0), w_pa(0), pa_ib(0), pb_ia(0);
      for (int j = 0; j <= k; ++j) {
        w_pb += w[j] * pb[k - j];
        w_pa += w[j] * pa[k - j];
        pa_ib += pa[j] * ib[k - j];
        pb_ia += pb[j] * ia[k - j];
      }
      const T f_omega = c.mu * (pa_ib - pb_ia) - (k == 0 ? load : T(0));
      const T f_pa = -c.alpha * pa[k] - m.np * w_pb + alpha_M * ia[k];
      const T f_pb = -c.alpha * pb[k] + m.np * w_pa + alpha_M * ib[k];
      const T f_ia = alpha_beta * pa[k] + np_beta * w_pb - c.gamma * ia[k] + (k == 0 ? ua : T(0));
      const T f_ib = alpha_beta * pb[k] - np_beta * w_pa - c.gamma * ib[k] + (k == 0 ? ub : T(0));
      const T kp1(k + 1);
      cf[kOmega][k + 1] = f_omega / kp1;
      cf[kPsiA][k + 1] = f_pa / kp1;
      cf[kPsiB][k + 1] = f_pb / kp1;
      cf[kIA][k + 1] = f_ia / kp1;
      cf[kIB][k + 1] = f_ib / kp1;
      cf[kTheta][k + 1] = w[k] / kp1;
    }
    // Radius of convergence from the last three coefficients, relative to the state scale
    // (max-norm, floor 1); the estimate needs no precision, so it is taken in double.
    T scale(1);
    for (int i = 0; i < kCount; ++i) scale = std::max(scale, T(abs(x[i])));
    const double log_scale = static_cast<double>(log(scale));
    double log_rho = std::numeric_limits<double>::infinity();
    for (int k = N - 2; k <= N; ++k) {
      T nrm(0);
      for (int i = 0; i < kCount; ++i) nrm = std::max(nrm, T(abs(cf[i][k])));
      if (nrm > 0) log_rho = std::min(log_rho, (log_scale - static_cast<double>(log(nrm))) / k);
    }
    // h = 0.9 rho e^-2: the first omitted term is about scale (0.9 e^-2)^(N+1) < u scale.
    const T remaining = Ts - t;
    T h = remaining;
    if (std::isfinite(log_rho)) {
      const double h_est = 0.9 * std::exp(log_rho - 2.0);
      if (T(h_est) < remaining) h = T(h_est);
    }
    for (int i = 0; i < kCount; ++i) {
      T acc = cf[i][N];
      for (int k = N - 1; k >= 0; --k) acc = acc * h + cf[i][k];
      x[i] = acc;
    }
    const T t_next = (h == remaining) ? Ts : T(t + h);
    // A step that cannot advance time (state so large that the series radius underflows the
    // time resolution) would loop for ever: report it instead.
    if (!(t_next > t) || steps >= kMaxSteps) {
      throw NumericalError("paper2_continuous_flow: Taylor step size underflow at t = " +
                           std::to_string(static_cast<double>(t)) + " s");
    }
    t = t_next;
    ++steps;
  }
  if (stats != nullptr) {
    stats->steps = steps;
    stats->order = N;
  }
  return {x[kOmega], x[kPsiA], x[kPsiB], x[kIA], x[kIB], x[kTheta]};
}

#define IMSMC_MOTOR_PAPER2_FLOW_INSTANTIATE(T)                                   \
  template MotorState2<T> paper2_continuous_flow<T>(const MotorParams<T>&, const T&, \
                                                    const MotorState2<T>&,         \
                                                    const Voltage2<T>&, const T&, FlowStats*);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_MOTOR_PAPER2_FLOW_INSTANTIATE)

}  // namespace imsmc::reference
