// "No heap" proof: a counting global operator new around many steps of
// every production core, for float and double. The counter counts every allocation made by
// this test binary while `counting` is set; the cores must add none.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "all_cores_loop.hpp"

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
  // Gains and cores are built outside the counted window (builders do not allocate either,
  // but the claim under test is about step()).
  test::AllCoresLoop<T> loop;
  g_allocations = 0;
  g_counting = true;
  const std::uint64_t hash = loop.run(kSteps);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "allocations during " << kSteps << " steps of every core";
  volatile std::uint64_t observed = hash;  // keeps the loop's results observable to the optimiser
  (void)observed;
}
TEST(ZeroAllocation, EveryCoreFloat) { run_all_cores<float>(); }
TEST(ZeroAllocation, EveryCoreDouble) { run_all_cores<double>(); }

}  // namespace
}  // namespace imsmc::production
