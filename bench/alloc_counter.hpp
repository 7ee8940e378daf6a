// Allocation counting shared by the benchmark files. The counting allocator itself (global
// operator new plus glibc malloc/calloc/realloc interposers) is defined once, in
// bench_production.cc: one program has one malloc.
#ifndef IMSMC_BENCH_ALLOC_COUNTER_HPP
#define IMSMC_BENCH_ALLOC_COUNTER_HPP

namespace imsmc::bench {

/// Allocations counted so far while counting was on.
long allocations_counted() noexcept;
/// Turns counting on or off (counting is off outside measured regions).
void count_allocations(bool on) noexcept;

/// Counts the allocations of a measured region: construct before the timed loop, read
/// per_step(iterations) after it.
class AllocationScope {
 public:
  AllocationScope() noexcept : before_(allocations_counted()) { count_allocations(true); }
  ~AllocationScope() { count_allocations(false); }
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  /// Allocations per step over `steps` steps (stops counting).
  double per_step(long long steps) noexcept {
    count_allocations(false);
    return steps > 0 ? static_cast<double>(allocations_counted() - before_) / static_cast<double>(steps) : 0.0;
  }

 private:
  long before_;
};

}  // namespace imsmc::bench

#endif  // IMSMC_BENCH_ALLOC_COUNTER_HPP
