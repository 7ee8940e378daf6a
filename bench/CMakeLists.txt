# Benchmarks (Google Benchmark): per-step timing, per-sample latency, design-core speed.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(_bench_sources)
  add_executable(imsmc_bench ${_bench_sources})
  # benchmark_main is a static archive: it supplies main() only if no bench source defines one.
  target_link_libraries(imsmc_bench PRIVATE imsmc_oracle benchmark::benchmark benchmark::benchmark_main)
  imsmc_project_warnings(imsmc_bench)
endif()
