// "No heap" proof (style.md practice 5): a counting global operator new around many steps of
// every production core, for float and double. The counter counts every allocation made by
// this test binary while `counting` is set; the cores must add none.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "imsmc/production.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// The replacements pair malloc with free; g++ 12's -Wmismatched-new-delete cannot see that a
// replaced operator new returns malloc memory and flags the (correct) free in delete.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace imsmc::production {
namespace {

constexpr int kSteps = 100000;

/// Self-check: the counter sees an allocation made inside the counted window.
TEST(ZeroAllocation, CounterWorks) {
  g_allocations = 0;
  g_counting = true;
  int* volatile p = new int(3);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations.load(), 1);
}

template <typename T>
void run_all_cores() {
  const MotorParameters<double> m{14, 0.4, 0.377, 10.1, 0.4128, 2, 0.01};
  // Gains and cores are built outside the counted window (builders do not allocate either,
  // but the claim under test is about step()).
  const Matrix<double, 2> Phi{{{1.0, 0.0099950016662500833}, {0.0, 0.99900049983337499}}};
  const Matrix<double, 2> Delta{{{91.0, 0.0}, {0.0, 91.0}}};
  const Vector<double, 2> Gamma{0.0091297065109103129, 1.825637029348908969};
  const Vector<double, 2> S{10.0, 10.090214037486026};
  PrSectorDiscrete<T, 2> discrete(PrSectorDiscreteGains<T, 2>::from_design(Phi, Gamma, S, Delta, 0.012, 0.28, true).gains);
  const Matrix<double, 2> A{{{0, 1}, {0, -0.1}}};
  PrSectorContinuous<T, 2> continuous(
      PrSectorContinuousGains<T, 2>::from_design(A, {0.0, 182.655}, {1.0, 0.33254395494250356},
                                                 Matrix<double, 2>{{{0.91, 0}, {0, 0.091}}}, 45.0, 0.28).gains);
  BlockControl<T> block(BlockControlGains<T>::from_motor(m, 0.001, 0.9, 0.9, 330.0, 1.9, BlockControlMode::kObserver).gains);
  FluxLoadObserver<T> observer(FluxLoadObserverGains<T>::from_motor(m, 0.001, 0.5, -0.5).gains);
  MotorDiscrete<T> motor(MotorDiscreteGains<T>::from_motor(m, 0.001).gains,
                         MotorState<T>{T(0), T(0.001), T(0.001), T(0), T(0), T(0)});
  FieldOrientation<T> foc(FieldOrientationGains<T>::from_motor(0.377, 0.4128, 10.1, 2.0, 1.0, 0.01).gains);

  g_allocations = 0;
  g_counting = true;
  T sink = T(0);
  for (int k = 0; k < kSteps; ++k) {
    const T t = T(k) * T(0.001);
    const auto d = discrete.step({T(std::sin(t)), T(std::cos(3 * t))});
    const auto c = continuous.step({T(std::cos(t)), T(std::sin(2 * t))});
    const auto& x = motor.state();
    const auto& e = observer.estimate();
    const auto b = block.step({x.omega, x.i_alpha, x.i_beta, e.psi_hat_alpha, e.psi_hat_beta, e.TL_hat,
                               {T(10), T(10), T(10)}, {T(0.2), T(0.2), T(0.2)}});
    observer.step(x.omega, x.i_alpha, x.i_beta);
    motor.step(b.u[0], b.u[1], T(0.5));
    const auto f = foc.step(T(1), x.omega);
    const auto dq = park(Vec2<T>{x.i_alpha, x.i_beta}, f.theta_s);
    sink += d.u + c.u + b.u[0] + f.iqs_ref + dq[0] + clarke(T(1), T(2), T(-3))[1];
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "allocations during " << kSteps << " steps of every core";
  volatile T observed = sink;  // keeps the loop's results observable to the optimiser
  (void)observed;
}
TEST(ZeroAllocation, EveryCoreFloat) { run_all_cores<float>(); }
TEST(ZeroAllocation, EveryCoreDouble) { run_all_cores<double>(); }

}  // namespace
}  // namespace imsmc::production
