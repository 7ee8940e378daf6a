// High-precision integration of ODEs with a sample-and-hold input.
//
// Method: Boost.Odeint's embedded Runge-Kutta-Fehlberg 7(8) (runge_kutta_fehlberg78, 13 stages)
// with its standard error control (odeint's default_error_checker: per component
// |err_i| <= abs_tol + rel_tol (|x_i| + h |dx_i/dt|)), on an Eigen dynamic vector state with
// vector_space_algebra (std::array of multiprecision scalars does not compile with odeint of
// Boost 1.74). Default tolerance: max(1024 u, 1e-33) for both abs_tol and rel_tol (u = unit
// roundoff), i.e. 1e-33 at 50 digits, which keeps the per-sample relative error below 1e-30
// (tests/models/integrate_test.cc checks it against closed forms); at double and binary128 it is
// 1024 u. Paper 2's motor flow has its own faster working-precision Taylor integrator
// (motor_paper2.hpp); this one serves arbitrary right-hand sides.
#ifndef IMSMC_REFERENCE_INTEGRATE_HPP
#define IMSMC_REFERENCE_INTEGRATE_HPP

#include <cstddef>
#include <functional>
#include <vector>

#include "imsmc/reference/eigen_glue.hpp"

namespace imsmc::reference {

/// Right-hand side dx/dt = f(x, t): writes dxdt (already sized like x).
template <typename T>
using OdeRhs = std::function<void(const Vec<T>& x, Vec<T>& dxdt, const T& t)>;

/// Right-hand side with an input held constant over the sample: dx/dt = f(x, u, t).
template <typename T>
using HeldInputRhs = std::function<void(const Vec<T>& x, const Vec<T>& u, Vec<T>& dxdt, const T& t)>;

/// Absolute and relative local error tolerances (per step, per component).
template <typename T>
struct OdeTolerance {
  T abs_tol;
  T rel_tol;
};

/// max(1024 u, 1e-33) for both tolerances (see the file comment).
template <typename T>
OdeTolerance<T> default_ode_tolerance();

/// Work counters.
struct OdeStats {
  std::size_t steps = 0;  ///< accepted steps
};

/// Integrates dx/dt = f(x, t) from t0 to t1 (t1 > t0) with RKF78 and error control `tol`.
/// @throws NumericalError if the step size underflows.
template <typename T>
Vec<T> integrate_rkf78(const OdeRhs<T>& f, const Vec<T>& x0, const T& t0, const T& t1,
                       const OdeTolerance<T>& tol, OdeStats* stats = nullptr);

/// One sample with a zero-order-hold input: the state at t0 + Ts of dx/dt = f(x, u, t),
/// x(t0) = x0, with u constant on [t0, t0 + Ts]. @pre Ts > 0.
template <typename T>
Vec<T> integrate_held_input(const HeldInputRhs<T>& f, const Vec<T>& x0, const Vec<T>& u,
                            const T& t0, const T& Ts, const OdeTolerance<T>& tol,
                            OdeStats* stats = nullptr);

/// A sampled controller: the input u_k computed at t_k = t0 + k Ts from the sampled state x_k.
template <typename T>
using SampledController = std::function<Vec<T>(std::size_t k, const T& t_k, const Vec<T>& x_k)>;

/// Sampled-data closed loop: at each t_k the controller gives u_k, which is held while the plant
/// is integrated over [t_k, t_k + Ts]. Returns the `samples + 1` states x_0 .. x_samples.
template <typename T>
std::vector<Vec<T>> simulate_sampled(const HeldInputRhs<T>& f, const SampledController<T>& controller,
                                     const Vec<T>& x0, const T& t0, const T& Ts,
                                     std::size_t samples, const OdeTolerance<T>& tol);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_INTEGRATE_HPP
