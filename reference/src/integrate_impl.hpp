// Template bodies of integrate.hpp, included by one integrate_<scalar>.cc per scalar (Odeint's
// RKF78 instantiation is heavy at multiprecision, so each scalar gets its own translation unit).
#ifndef IMSMC_REFERENCE_SRC_INTEGRATE_IMPL_HPP
#define IMSMC_REFERENCE_SRC_INTEGRATE_IMPL_HPP

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <string>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/integrate.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference {

template <typename T>
OdeTolerance<T> default_ode_tolerance() {
  using std::max;
  const T tol = max(T(1024) * unit_roundoff<T>(), T(1e-33));
  return {tol, tol};
}

template <typename T>
Vec<T> integrate_rkf78(const OdeRhs<T>& f, const Vec<T>& x0, const T& t0, const T& t1,
                       const OdeTolerance<T>& tol, OdeStats* stats) {
  namespace odeint = boost::numeric::odeint;
  using Stepper = odeint::runge_kutta_fehlberg78<Vec<T>, T, Vec<T>, T, odeint::vector_space_algebra>;
  Vec<T> x = x0;
  if (!(t1 > t0)) return x;
  auto system = [&f](const Vec<T>& state, Vec<T>& dxdt, const T& t) {
    dxdt.resize(state.size());
    f(state, dxdt, t);
  };
  auto controlled = odeint::make_controlled(tol.abs_tol, tol.rel_tol, Stepper());
  // The first step guess only affects the first few rejections.
  const T first_step = (t1 - t0) / T(64);
  std::size_t steps = 0;
  try {
    steps = odeint::integrate_adaptive(controlled, system, x, t0, t1, first_step);
  } catch (const odeint::step_adjustment_error& e) {
    throw NumericalError(std::string("RKF78 step size underflow: ") + e.what());
  } catch (const odeint::no_progress_error& e) {
    throw NumericalError(std::string("RKF78 made no progress: ") + e.what());
  }
  if (stats != nullptr) stats->steps += steps;
  return x;
}

template <typename T>
Vec<T> integrate_held_input(const HeldInputRhs<T>& f, const Vec<T>& x0, const Vec<T>& u,
                            const T& t0, const T& Ts, const OdeTolerance<T>& tol, OdeStats* stats) {
  const OdeRhs<T> held = [&f, &u](const Vec<T>& x, Vec<T>& dxdt, const T& t) { f(x, u, dxdt, t); };
  return integrate_rkf78<T>(held, x0, t0, t0 + Ts, tol, stats);
}

template <typename T>
std::vector<Vec<T>> simulate_sampled(const HeldInputRhs<T>& f, const SampledController<T>& controller,
                                     const Vec<T>& x0, const T& t0, const T& Ts,
                                     std::size_t samples, const OdeTolerance<T>& tol) {
  std::vector<Vec<T>> out;
  out.reserve(samples + 1);
  out.push_back(x0);
  for (std::size_t k = 0; k < samples; ++k) {
    // t_k computed from k (not accumulated) so that sample times carry no drift.
    const T t_k = t0 + T(k) * Ts;
    const Vec<T> u = controller(k, t_k, out.back());
    out.push_back(integrate_held_input<T>(f, out.back(), u, t_k, Ts, tol));
  }
  return out;
}

#define IMSMC_INTEGRATE_INSTANTIATE(T)                                                         \
  template OdeTolerance<T> default_ode_tolerance<T>();                                         \
  template Vec<T> integrate_rkf78<T>(const OdeRhs<T>&, const Vec<T>&, const T&, const T&,      \
                                     const OdeTolerance<T>&, OdeStats*);                       \
  template Vec<T> integrate_held_input<T>(const HeldInputRhs<T>&, const Vec<T>&, const Vec<T>&, \
                                          const T&, const T&, const OdeTolerance<T>&,          \
                                          OdeStats*);                                          \
  template std::vector<Vec<T>> simulate_sampled<T>(const HeldInputRhs<T>&,                     \
                                                   const SampledController<T>&, const Vec<T>&, \
                                                   const T&, const T&, std::size_t,            \
                                                   const OdeTolerance<T>&);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_SRC_INTEGRATE_IMPL_HPP
