/* C99 interface of the production cores (imsmc/production.hpp) for C firmware: per core and
 * scalar (suffix _f float, _d double) a gains record with the fields of the C++ Gains record of
 * the same name (so `imsmc design --emit-header F.h --lang c` fills it), an opaque state of
 * fixed size (no heap: declare it where the firmware keeps its state), and
 *   imsmc_status imsmc_<core>_<s>_init(state*, const gains*[, initial values]);
 *   imsmc_status imsmc_<core>_<s>_step(state*, inputs..., output*);
 *   void         imsmc_<core>_<s>_reset(state*);
 * init returns the verdict of the gains' validation (a state built from invalid gains returns
 * that status and the safe output from every step); step returns the output's status. The
 * status codes, safe outputs and error budgets are those of the C++ cores
 * (imsmc/production/status.hpp and the core headers). The sector laws have the state dimension
 * of the papers, n = 2. Implemented over the C++ cores in one C++17 translation unit,
 * production/src/production_c.cc, which the CMake target imsmc::production_c compiles into the
 * consumer with the consumer's compiler and flags. */
#ifndef IMSMC_PRODUCTION_C_H
#define IMSMC_PRODUCTION_C_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The values of imsmc::production::Status. */
typedef enum imsmc_status {
  IMSMC_OK = 0,
  IMSMC_SATURATED = 1,
  IMSMC_NON_FINITE_INPUT = 2,
  IMSMC_FLUX_TOO_SMALL = 3,
  IMSMC_SINGULAR_GAIN = 4,
  IMSMC_INVALID_GAINS = 5,
  IMSMC_OVERFLOW = 6
} imsmc_status;

/* Nonzero for every fault status (the output is the safe output, the state did not advance). */
static inline int imsmc_is_fault(imsmc_status s) { return s != IMSMC_OK && s != IMSMC_SATURATED; }

/* imsmc::production::BlockControlMode. */
typedef enum imsmc_block_control_mode {
  IMSMC_BLOCK_CONTROL_FULL_STATE = 0,
  IMSMC_BLOCK_CONTROL_OBSERVER = 1
} imsmc_block_control_mode;

/* Opaque storage of one core object: size and alignment are checked against the C++ object in
 * production_c.cc. */
#define IMSMC_C_OPAQUE(name, bytes) \
  typedef struct name {             \
    union {                         \
      double align_;                \
      unsigned char bytes_[bytes];  \
    } opaque_;                      \
  } name

/* Declares the types and functions of every core for one scalar with suffix X. */
#define IMSMC_C_DECLARE(Scalar, X)                                                                     \
  typedef struct imsmc_pr_sector_discrete_gains_##X {                                             \
    Scalar S_d[2], F[2], S_d_Gamma, kd_over_abs_sg, Delta_d[2][2], alpha;                              \
    bool hysteresis;                                                                              \
  } imsmc_pr_sector_discrete_gains_##X;                                                           \
  typedef struct imsmc_pr_sector_discrete_out_##X {                                               \
    Scalar u, s, delta;                                                                                \
    bool in_sector, active;                                                                       \
    imsmc_status status;                                                                          \
  } imsmc_pr_sector_discrete_out_##X;                                                             \
  IMSMC_C_OPAQUE(imsmc_pr_sector_discrete_##X, 24 * sizeof(Scalar) + 16);                               \
  imsmc_status imsmc_pr_sector_discrete_##X##_init(imsmc_pr_sector_discrete_##X* self,            \
                                                   const imsmc_pr_sector_discrete_gains_##X* g);  \
  imsmc_status imsmc_pr_sector_discrete_##X##_step(imsmc_pr_sector_discrete_##X* self,            \
                                                   const Scalar x[2], imsmc_pr_sector_discrete_out_##X* out); \
  void imsmc_pr_sector_discrete_##X##_reset(imsmc_pr_sector_discrete_##X* self);                  \
                                                                                                  \
  typedef struct imsmc_pr_sector_continuous_gains_##X {                                           \
    Scalar S[2], G[2], SB, Delta[2][2], alpha;                                                         \
  } imsmc_pr_sector_continuous_gains_##X;                                                         \
  typedef struct imsmc_pr_sector_continuous_out_##X {                                             \
    Scalar u, s, delta;                                                                                \
    bool sigma;                                                                                   \
    uint8_t region; /* 0 inner (sigma := 0), 1 outer (kept), 2 outside (sigma := 1) */            \
    imsmc_status status;                                                                          \
  } imsmc_pr_sector_continuous_out_##X;                                                           \
  IMSMC_C_OPAQUE(imsmc_pr_sector_continuous_##X, 24 * sizeof(Scalar) + 16);                             \
  imsmc_status imsmc_pr_sector_continuous_##X##_init(imsmc_pr_sector_continuous_##X* self,        \
                                                     const imsmc_pr_sector_continuous_gains_##X* g); \
  imsmc_status imsmc_pr_sector_continuous_##X##_step(imsmc_pr_sector_continuous_##X* self,        \
                                                     const Scalar x[2], imsmc_pr_sector_continuous_out_##X* out); \
  void imsmc_pr_sector_continuous_##X##_reset(imsmc_pr_sector_continuous_##X* self);              \
                                                                                                  \
  typedef struct imsmc_block_control_gains_##X {                                                  \
    Scalar T_s, a, a2, c1, inv_c1, inv_c2, T_over_J, c_theta, c_load_theta, np, npT, m_i, m2, phi_ii,  \
        phi_ipsi, phi_wpsi, sigma_over_T, k1, k2, u0, u0_sq, g, psi2_min;                         \
    imsmc_block_control_mode mode;                                                                \
  } imsmc_block_control_gains_##X;                                                                \
  /* Psi and TL are the plant's (full state) or the observer's estimates (observer mode). */      \
  typedef struct imsmc_block_control_in_##X {                                                     \
    Scalar omega, i_alpha, i_beta, psi_alpha, psi_beta, TL, omega_r[3], psi_r[3];                      \
  } imsmc_block_control_in_##X;                                                                   \
  typedef struct imsmc_block_control_out_##X {                                                    \
    Scalar u[2], u_eq[2], S[2], Im_hat_next;                                                           \
    bool saturated;                                                                               \
    imsmc_status status;                                                                          \
  } imsmc_block_control_out_##X;                                                                  \
  IMSMC_C_OPAQUE(imsmc_block_control_##X, 40 * sizeof(Scalar) + 16);                                    \
  imsmc_status imsmc_block_control_##X##_init(imsmc_block_control_##X* self,                      \
                                              const imsmc_block_control_gains_##X* g);            \
  imsmc_status imsmc_block_control_##X##_step(imsmc_block_control_##X* self,                      \
                                              const imsmc_block_control_in_##X* in,               \
                                              imsmc_block_control_out_##X* out);                  \
  void imsmc_block_control_##X##_reset(imsmc_block_control_##X* self);                            \
  Scalar imsmc_block_control_##X##_im_hat(const imsmc_block_control_##X* self);                        \
                                                                                                  \
  typedef struct imsmc_flux_load_observer_gains_##X {                                             \
    Scalar c1, T_over_J, l1, l2, a, m_i, npT;                                                          \
  } imsmc_flux_load_observer_gains_##X;                                                           \
  typedef struct imsmc_flux_load_estimate_##X {                                                   \
    Scalar omega_hat, TL_hat, psi_hat_alpha, psi_hat_beta;                                             \
  } imsmc_flux_load_estimate_##X;                                                                 \
  IMSMC_C_OPAQUE(imsmc_flux_load_observer_##X, 24 * sizeof(Scalar) + 16);                               \
  /* initial NULL: the paper's initial estimates (0, 0, 0.001 Wb, 0.001 Wb). */                   \
  imsmc_status imsmc_flux_load_observer_##X##_init(imsmc_flux_load_observer_##X* self,            \
                                                   const imsmc_flux_load_observer_gains_##X* g,   \
                                                   const imsmc_flux_load_estimate_##X* initial);  \
  imsmc_status imsmc_flux_load_observer_##X##_step(imsmc_flux_load_observer_##X* self, Scalar omega,   \
                                                   Scalar i_alpha, Scalar i_beta,                           \
                                                   imsmc_flux_load_estimate_##X* next);           \
  void imsmc_flux_load_observer_##X##_reset(imsmc_flux_load_observer_##X* self);                  \
                                                                                                  \
  typedef struct imsmc_motor_discrete_gains_##X {                                                 \
    Scalar T_s, c1, T_over_J, c_theta, c_load_theta, np, a, m_i, phi_ii, phi_ipsi, phi_wpsi,           \
        T_over_sigma;                                                                             \
  } imsmc_motor_discrete_gains_##X;                                                               \
  typedef struct imsmc_motor_state_##X {                                                          \
    Scalar omega, psi_alpha, psi_beta, i_alpha, i_beta, theta;                                         \
  } imsmc_motor_state_##X;                                                                        \
  IMSMC_C_OPAQUE(imsmc_motor_discrete_##X, 40 * sizeof(Scalar) + 16);                                   \
  /* x0 NULL: the zero state. */                                                                  \
  imsmc_status imsmc_motor_discrete_##X##_init(imsmc_motor_discrete_##X* self,                    \
                                               const imsmc_motor_discrete_gains_##X* g,           \
                                               const imsmc_motor_state_##X* x0);                  \
  imsmc_status imsmc_motor_discrete_##X##_step(imsmc_motor_discrete_##X* self, Scalar u_alpha,         \
                                               Scalar u_beta, Scalar load, imsmc_motor_state_##X* next);    \
  void imsmc_motor_discrete_##X##_reset(imsmc_motor_discrete_##X* self)

IMSMC_C_DECLARE(float, f);
IMSMC_C_DECLARE(double, d);

#ifdef __cplusplus
}
#endif

#endif /* IMSMC_PRODUCTION_C_H */
