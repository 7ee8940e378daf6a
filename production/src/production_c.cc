// The C interface (imsmc/production_c.h) over the C++ production cores: each opaque C state
// holds one C++ core object (placement new; sizes and alignment checked at compile time), each
// function converts the C records field by field. C++17, no heap, no exceptions.
#include "imsmc/production_c.h"

#include <new>

#include "imsmc/production.hpp"

namespace {

namespace p = imsmc::production;

template <typename Core, typename Opaque>
Core& core(Opaque* self) noexcept {
  static_assert(sizeof(Core) <= sizeof(Opaque), "opaque C state too small for the C++ core");
  static_assert(alignof(Core) <= alignof(Opaque), "opaque C state under-aligned for the C++ core");
  return *std::launder(reinterpret_cast<Core*>(self));
}
template <typename Core, typename Opaque>
const Core& core(const Opaque* self) noexcept {
  return *std::launder(reinterpret_cast<const Core*>(self));
}

// The C enumerators mirror p::Status value for value, so that a cast converts them.
static_assert(IMSMC_OK == static_cast<int>(p::Status::kOk) && IMSMC_SATURATED == static_cast<int>(p::Status::kSaturated) &&
                  IMSMC_NON_FINITE_INPUT == static_cast<int>(p::Status::kNonFiniteInput) &&
                  IMSMC_FLUX_TOO_SMALL == static_cast<int>(p::Status::kFluxTooSmall) &&
                  IMSMC_SINGULAR_GAIN == static_cast<int>(p::Status::kSingularGain) &&
                  IMSMC_INVALID_GAINS == static_cast<int>(p::Status::kInvalidGains) &&
                  IMSMC_OVERFLOW == static_cast<int>(p::Status::kOverflow),
              "imsmc_status and imsmc::production::Status disagree");
imsmc_status c_status(p::Status s) noexcept { return static_cast<imsmc_status>(s); }

template <typename T, typename G>
p::PrSectorDiscreteGains<T, 2> discrete_gains(const G& c) noexcept {
  p::PrSectorDiscreteGains<T, 2> g{};
  for (int i = 0; i < 2; ++i) {
    g.S_d[i] = c.S_d[i], g.F[i] = c.F[i];
    for (int j = 0; j < 2; ++j) g.Delta_d[i][j] = c.Delta_d[i][j];
  }
  g.S_d_Gamma = c.S_d_Gamma, g.kd_over_abs_sg = c.kd_over_abs_sg, g.alpha = c.alpha, g.hysteresis = c.hysteresis;
  return g;
}

template <typename T, typename G>
p::PrSectorContinuousGains<T, 2> continuous_gains(const G& c) noexcept {
  p::PrSectorContinuousGains<T, 2> g{};
  for (int i = 0; i < 2; ++i) {
    g.S[i] = c.S[i], g.G[i] = c.G[i];
    for (int j = 0; j < 2; ++j) g.Delta[i][j] = c.Delta[i][j];
  }
  g.SB = c.SB, g.alpha = c.alpha;
  return g;
}

template <typename T, typename G>
p::BlockControlGains<T> block_gains(const G& c) noexcept {
  p::BlockControlGains<T> g{};
  g.T_s = c.T_s, g.a = c.a, g.a2 = c.a2, g.c1 = c.c1, g.inv_c1 = c.inv_c1, g.inv_c2 = c.inv_c2;
  g.T_over_J = c.T_over_J, g.c_theta = c.c_theta, g.c_load_theta = c.c_load_theta, g.np = c.np, g.npT = c.npT;
  g.m_i = c.m_i, g.m2 = c.m2, g.phi_ii = c.phi_ii, g.phi_ipsi = c.phi_ipsi, g.phi_wpsi = c.phi_wpsi;
  g.sigma_over_T = c.sigma_over_T, g.k1 = c.k1, g.k2 = c.k2, g.u0 = c.u0, g.u0_sq = c.u0_sq, g.g = c.g;
  g.psi2_min = c.psi2_min;
  g.mode = c.mode == IMSMC_BLOCK_CONTROL_OBSERVER ? p::BlockControlMode::kObserver : p::BlockControlMode::kFullState;
  return g;
}

template <typename T, typename G>
p::FluxLoadObserverGains<T> observer_gains(const G& c) noexcept {
  return p::FluxLoadObserverGains<T>{c.c1, c.T_over_J, c.l1, c.l2, c.a, c.m_i, c.npT};
}

template <typename T, typename G>
p::MotorDiscreteGains<T> motor_gains(const G& c) noexcept {
  return p::MotorDiscreteGains<T>{c.T_s, c.c1, c.T_over_J, c.c_theta, c.c_load_theta, c.np,
                                  c.a, c.m_i, c.phi_ii, c.phi_ipsi, c.phi_wpsi, c.T_over_sigma};
}

}  // namespace

// One definition per scalar, X its C suffix.
#define IMSMC_C_DEFINE(Scalar, X)                                                                              \
  imsmc_status imsmc_pr_sector_discrete_##X##_init(imsmc_pr_sector_discrete_##X* self,                    \
                                                   const imsmc_pr_sector_discrete_gains_##X* g) {         \
    using Core = p::PrSectorDiscrete<Scalar, 2>;                                                               \
    return c_status((new (self) Core(discrete_gains<Scalar>(*g)))->gains_status());                            \
  }                                                                                                       \
  imsmc_status imsmc_pr_sector_discrete_##X##_step(imsmc_pr_sector_discrete_##X* self, const Scalar x[2],      \
                                                   imsmc_pr_sector_discrete_out_##X* out) {               \
    using Core = p::PrSectorDiscrete<Scalar, 2>;                                                               \
    const Core::Output o = core<Core>(self).step({x[0], x[1]});                                           \
    *out = {o.u, o.s, o.delta, o.in_sector, o.active, c_status(o.status)};                                \
    return out->status;                                                                                   \
  }                                                                                                       \
  void imsmc_pr_sector_discrete_##X##_reset(imsmc_pr_sector_discrete_##X* self) {                         \
    core<p::PrSectorDiscrete<Scalar, 2>>(self).reset();                                                        \
  }                                                                                                       \
  imsmc_status imsmc_pr_sector_continuous_##X##_init(imsmc_pr_sector_continuous_##X* self,                \
                                                     const imsmc_pr_sector_continuous_gains_##X* g) {     \
    using Core = p::PrSectorContinuous<Scalar, 2>;                                                             \
    return c_status((new (self) Core(continuous_gains<Scalar>(*g)))->gains_status());                          \
  }                                                                                                       \
  imsmc_status imsmc_pr_sector_continuous_##X##_step(imsmc_pr_sector_continuous_##X* self, const Scalar x[2],  \
                                                     imsmc_pr_sector_continuous_out_##X* out) {           \
    using Core = p::PrSectorContinuous<Scalar, 2>;                                                             \
    const Core::Output o = core<Core>(self).step({x[0], x[1]});                                           \
    *out = {o.u, o.s, o.delta, o.sigma, static_cast<uint8_t>(o.region), c_status(o.status)};              \
    return out->status;                                                                                   \
  }                                                                                                       \
  void imsmc_pr_sector_continuous_##X##_reset(imsmc_pr_sector_continuous_##X* self) {                     \
    core<p::PrSectorContinuous<Scalar, 2>>(self).reset();                                                      \
  }                                                                                                       \
  imsmc_status imsmc_block_control_##X##_init(imsmc_block_control_##X* self,                              \
                                              const imsmc_block_control_gains_##X* g) {                   \
    return c_status((new (self) p::BlockControl<Scalar>(block_gains<Scalar>(*g)))->gains_status());                 \
  }                                                                                                       \
  imsmc_status imsmc_block_control_##X##_step(imsmc_block_control_##X* self,                              \
                                              const imsmc_block_control_in_##X* in,                       \
                                              imsmc_block_control_out_##X* out) {                         \
    const p::BlockControlInput<Scalar> i{in->omega,    in->i_alpha,  in->i_beta, in->psi_alpha, in->psi_beta, \
                                    in->TL,                                                               \
                                    {in->omega_r[0], in->omega_r[1], in->omega_r[2]},                     \
                                    {in->psi_r[0], in->psi_r[1], in->psi_r[2]}};                          \
    const p::BlockControlOutput<Scalar> o = core<p::BlockControl<Scalar>>(self).step(i);                            \
    *out = {{o.u[0], o.u[1]}, {o.u_eq[0], o.u_eq[1]}, {o.S[0], o.S[1]}, o.Im_hat_next, o.saturated,       \
            c_status(o.status)};                                                                          \
    return out->status;                                                                                   \
  }                                                                                                       \
  void imsmc_block_control_##X##_reset(imsmc_block_control_##X* self) {                                   \
    core<p::BlockControl<Scalar>>(self).reset();                                                               \
  }                                                                                                       \
  Scalar imsmc_block_control_##X##_im_hat(const imsmc_block_control_##X* self) {                               \
    return core<p::BlockControl<Scalar>>(self).im_hat();                                                       \
  }                                                                                                       \
  imsmc_status imsmc_flux_load_observer_##X##_init(imsmc_flux_load_observer_##X* self,                    \
                                                   const imsmc_flux_load_observer_gains_##X* g,           \
                                                   const imsmc_flux_load_estimate_##X* initial) {         \
    using Core = p::FluxLoadObserver<Scalar>;                                                                  \
    const Core::Estimate e = initial == nullptr ? Core::kPaperInitial                                     \
                                                : Core::Estimate{initial->omega_hat, initial->TL_hat,     \
                                                                 initial->psi_hat_alpha,                  \
                                                                 initial->psi_hat_beta};                  \
    return c_status((new (self) Core(observer_gains<Scalar>(*g), e))->gains_status());                         \
  }                                                                                                       \
  imsmc_status imsmc_flux_load_observer_##X##_step(imsmc_flux_load_observer_##X* self, Scalar omega,           \
                                                   Scalar i_alpha, Scalar i_beta, imsmc_flux_load_estimate_##X* next) { \
    const auto o = core<p::FluxLoadObserver<Scalar>>(self).step(omega, i_alpha, i_beta);                       \
    *next = {o.next.omega_hat, o.next.TL_hat, o.next.psi_hat_alpha, o.next.psi_hat_beta};                 \
    return c_status(o.status);                                                                            \
  }                                                                                                       \
  void imsmc_flux_load_observer_##X##_reset(imsmc_flux_load_observer_##X* self) {                         \
    core<p::FluxLoadObserver<Scalar>>(self).reset();                                                           \
  }                                                                                                       \
  imsmc_status imsmc_motor_discrete_##X##_init(imsmc_motor_discrete_##X* self,                            \
                                               const imsmc_motor_discrete_gains_##X* g,                   \
                                               const imsmc_motor_state_##X* x0) {                         \
    const p::MotorState<Scalar> x = x0 == nullptr ? p::MotorState<Scalar>{}                                         \
                                             : p::MotorState<Scalar>{x0->omega,   x0->psi_alpha, x0->psi_beta, \
                                                                x0->i_alpha, x0->i_beta,    x0->theta};   \
    return c_status((new (self) p::MotorDiscrete<Scalar>(motor_gains<Scalar>(*g), x))->gains_status());             \
  }                                                                                                       \
  imsmc_status imsmc_motor_discrete_##X##_step(imsmc_motor_discrete_##X* self, Scalar u_alpha, Scalar u_beta,       \
                                               Scalar load, imsmc_motor_state_##X* next) {                     \
    const auto o = core<p::MotorDiscrete<Scalar>>(self).step(u_alpha, u_beta, load);                           \
    *next = {o.x.omega, o.x.psi_alpha, o.x.psi_beta, o.x.i_alpha, o.x.i_beta, o.x.theta};                 \
    return c_status(o.status);                                                                            \
  }                                                                                                       \
  void imsmc_motor_discrete_##X##_reset(imsmc_motor_discrete_##X* self) {                                 \
    core<p::MotorDiscrete<Scalar>>(self).reset();                                                              \
  }

extern "C" {
IMSMC_C_DEFINE(float, f)
IMSMC_C_DEFINE(double, d)
}
