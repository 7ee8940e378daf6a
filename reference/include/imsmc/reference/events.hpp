// Hybrid (switched) simulation with switching-event location: a continuous flow per discrete
// mode, a guard function whose sign change marks a switching event, and a reset map applied at
// the located event.
//
// The facility is generic in how the flow is computed: a ModeFlow maps (x, mode, t, dt) to the
// state at t + dt, e.g. an RKF78 re-integration (make_rkf78_mode_flow), a Taylor flow, or an
// exact matrix-exponential flow for a linear closed loop. Each event is bracketed by the sign
// change of the guard over a step of at most `max_step`, then refined by the Illinois variant of
// regula falsi (with a bisection every fourth iteration) until the bracket is no wider than
// `time_tol` (default 8 u max(|t0|, |t1|), i.e. working precision in time). Each refinement
// re-integrates from the start of the bracketing step, so the event state carries the flow's
// own accuracy. Example: the continuous PR-sector law ([P1 (38)]) switches on when
// |s| - delta crosses 0 (mode 0 -> 1) and off when |s| - alpha delta crosses 0 (mode 1 -> 0).
#ifndef IMSMC_REFERENCE_EVENTS_HPP
#define IMSMC_REFERENCE_EVENTS_HPP

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "imsmc/reference/eigen_glue.hpp"
#include "imsmc/reference/integrate.hpp"

namespace imsmc::reference {

/// State at t + dt of the flow of discrete mode `mode` started at x(t) = x (dt >= 0).
template <typename T>
using ModeFlow = std::function<Vec<T>(const Vec<T>& x, int mode, const T& t, const T& dt)>;
/// Guard g(x, mode, t): an event occurs where g changes sign along the flow of `mode`.
template <typename T>
using Guard = std::function<T(const Vec<T>& x, int mode, const T& t)>;
/// Reset map applied at an event: may change the state and must give the new mode.
template <typename T>
using ResetMap = std::function<void(Vec<T>& x, int& mode, const T& t)>;
/// Mode-dependent right-hand side dx/dt = f(x, mode, t) (for make_rkf78_mode_flow).
template <typename T>
using ModeRhs = std::function<void(const Vec<T>& x, int mode, Vec<T>& dxdt, const T& t)>;

template <typename T>
struct HybridSystem {
  ModeFlow<T> flow;
  Guard<T> guard;
  ResetMap<T> reset;
};

template <typename T>
struct HybridOptions {
  T max_step{};                  ///< longest step (> 0) over which a sign change is looked for [s]
  std::optional<T> time_tol;     ///< event-time bracket width; default 8 u max(|t0|, |t1|)
  std::size_t max_events = 100000;  ///< guards against Zeno behaviour (NumericalError beyond)
};

/// One located event: time, state there (before the reset), modes before and after.
template <typename T>
struct HybridEvent {
  T t;
  Vec<T> x;
  int mode_before;
  int mode_after;
};

template <typename T>
struct HybridResult {
  Vec<T> x;   ///< state at t1
  int mode;   ///< mode at t1
  std::vector<HybridEvent<T>> events;
};

/// Simulates the hybrid system from (x0, mode0) at t0 to t1 (t1 >= t0), locating and applying
/// every event. An event is a sign change of the guard between the ends of a step (the guard
/// reaching exactly 0 counts); a guard that starts at exactly 0 arms on its first non-zero value.
/// Sign changes that cancel within one max_step are not seen: choose max_step below the
/// shortest interval between events.
/// @throws InputError("out_of_range", "max_step") unless max_step > 0;
///         NumericalError after max_events events or when t + max_step rounds to t.
template <typename T>
HybridResult<T> integrate_hybrid(const HybridSystem<T>& system, const Vec<T>& x0, int mode0,
                                 const T& t0, const T& t1, const HybridOptions<T>& options);

/// Locates the sign change of the scalar function g on [a, b] (g(a) = ga and g(b) = gb have
/// opposite signs or gb = 0) by Illinois regula falsi with periodic bisection, to a bracket no
/// wider than time_tol. Returns the end of the final bracket on b's side, where g has already
/// changed sign (or is 0).
template <typename T>
T locate_sign_change(const std::function<T(const T&)>& g, T a, T b, T ga, T gb, const T& time_tol);

/// A ModeFlow that integrates a mode-dependent right-hand side with RKF78 (integrate.hpp).
template <typename T>
ModeFlow<T> make_rkf78_mode_flow(ModeRhs<T> rhs, OdeTolerance<T> tol);

}  // namespace imsmc::reference

#endif  // IMSMC_REFERENCE_EVENTS_HPP
