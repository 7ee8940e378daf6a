# Benchmarks (Google Benchmark): per-step timing, per-sample latency, design-core speed.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(_bench_sources)
  add_executable(imsmc_bench ${_bench_sources})
  # benchmark_main is a static archive: it supplies main() only if no bench source defines one.
  target_link_libraries(imsmc_bench PRIVATE imsmc_oracle benchmark::benchmark benchmark::benchmark_main)
  imsmc_project_warnings(imsmc_bench)
  # Opt-in target tuning of the benchmark alone (e.g. -DIMSMC_BENCH_MARCH=native): the tested
  # binaries stay plain x86-64. With FMA available g++ contracts a*b+c by default, so a tuned
  # benchmark times arithmetic that differs in the last bits from what the tests judged.
  set(IMSMC_BENCH_MARCH "" CACHE STRING "-march= for imsmc_bench only (empty: the toolchain default)")
  if(IMSMC_BENCH_MARCH)
    target_compile_options(imsmc_bench PRIVATE -march=${IMSMC_BENCH_MARCH})
  endif()
endif()
