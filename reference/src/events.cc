// Hybrid simulation with switching-event location (events.hpp).
#include "imsmc/reference/events.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::reference {

namespace {

template <typename T>
int sign_of(const T& v) {
  return (v > 0) - (v < 0);
}

}  // namespace

template <typename T>
T locate_sign_change(const std::function<T(const T&)>& g, T a, T b, T ga, T gb, const T& time_tol) {
  if (gb == 0) return b;
  const int sign_b = sign_of(gb);
  int retained = 0;  // +1: b kept its end twice in a row (Illinois halves ga), -1: a did
  for (int iter = 0; iter < 2000; ++iter) {
    if (b - a <= time_tol) break;
    T c;
    if (iter % 4 == 3) {
      c = (a + b) / T(2);  // bisection guarantees the bracket halves at least every 4 iterations
    } else {
      c = (a * gb - b * ga) / (gb - ga);
      if (!(c > a && c < b)) c = (a + b) / T(2);
    }
    if (!(c > a && c < b)) break;  // a and b adjacent at working precision
    const T gc = g(c);
    if (gc == 0) return c;
    if (sign_of(gc) == sign_b) {
      b = c;
      gb = gc;
      if (retained == -1) ga /= T(2);
      retained = -1;
    } else {
      a = c;
      ga = gc;
      if (retained == +1) gb /= T(2);
      retained = +1;
    }
  }
  return b;
}

template <typename T>
HybridResult<T> integrate_hybrid(const HybridSystem<T>& system, const Vec<T>& x0, int mode0,
                                 const T& t0, const T& t1, const HybridOptions<T>& options) {
  using std::abs;
  using std::max;
  using std::min;
  const T time_tol = options.time_tol.has_value()
                         ? *options.time_tol
                         : T(8) * unit_roundoff<T>() * max(max(T(abs(t0)), T(abs(t1))), T(1e-300));
  if (!(options.max_step > 0)) {
    throw InputError("out_of_range", "max_step", "hybrid integration needs max_step > 0");
  }
  HybridResult<T> result{x0, mode0, {}};
  Vec<T>& x = result.x;
  int& mode = result.mode;
  T t = t0;
  T g_prev = system.guard(x, mode, t);
  while (t < t1) {
    const T remaining = t1 - t;
    const bool last = !(options.max_step < remaining);
    const T dt = last ? remaining : options.max_step;
    const T t_next = last ? t1 : T(t + dt);
    if (!(t_next > t)) {
      throw NumericalError("integrate_hybrid: max_step below the time resolution at t = " +
                           std::to_string(static_cast<double>(t)));
    }
    Vec<T> x_next = system.flow(x, mode, t, dt);
    const T g_next = system.guard(x_next, mode, t_next);
    const bool crossed = g_prev != 0 && (g_next == 0 || sign_of(g_next) != sign_of(g_prev));
    if (!crossed) {
      x = std::move(x_next);
      t = t_next;
      g_prev = g_next;
      continue;
    }
    const Vec<T> x_start = x;
    const T t_start = t;
    const int mode_start = mode;
    const std::function<T(const T&)> g_along = [&](const T& tau) {
      return system.guard(system.flow(x_start, mode_start, t_start, T(tau - t_start)), mode_start,
                          tau);
    };
    const T t_event = locate_sign_change(g_along, t_start, t_next, g_prev, g_next, time_tol);
    Vec<T> x_event =
        t_event == t_next ? x_next : system.flow(x_start, mode, t_start, T(t_event - t_start));
    if (result.events.size() >= options.max_events) {
      throw NumericalError("integrate_hybrid: more than " + std::to_string(options.max_events) +
                           " events (Zeno behaviour?) before t = " +
                           std::to_string(static_cast<double>(t_event)));
    }
    HybridEvent<T> event{t_event, x_event, mode, mode};
    system.reset(x_event, mode, t_event);
    event.mode_after = mode;
    result.events.push_back(std::move(event));
    x = std::move(x_event);
    t = t_event;
    g_prev = system.guard(x, mode, t);
  }
  return result;
}

template <typename T>
ModeFlow<T> make_rkf78_mode_flow(ModeRhs<T> rhs, OdeTolerance<T> tol) {
  return [rhs = std::move(rhs), tol](const Vec<T>& x, int mode, const T& t, const T& dt) {
    if (!(dt > 0)) return Vec<T>(x);
    const OdeRhs<T> f = [&rhs, mode](const Vec<T>& state, Vec<T>& dxdt, const T& time) {
      rhs(state, mode, dxdt, time);
    };
    return integrate_rkf78<T>(f, x, t, T(t + dt), tol);
  };
}

#define IMSMC_EVENTS_INSTANTIATE(T)                                                            \
  template HybridResult<T> integrate_hybrid<T>(const HybridSystem<T>&, const Vec<T>&, int,      \
                                               const T&, const T&, const HybridOptions<T>&);   \
  template T locate_sign_change<T>(const std::function<T(const T&)>&, T, T, T, T, const T&);   \
  template ModeFlow<T> make_rkf78_mode_flow<T>(ModeRhs<T>, OdeTolerance<T>);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_EVENTS_INSTANTIATE)

}  // namespace imsmc::reference
