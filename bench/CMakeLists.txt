# Benchmarks (Google Benchmark): per-step timing, per-sample latency, design-core speed.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(_bench_sources)
  add_executable(imsmc_bench ${_bench_sources})
  # benchmark_main is a static archive: it supplies main() only if no bench source defines one.
  target_link_libraries(imsmc_bench PRIVATE imsmc_oracle benchmark::benchmark benchmark::benchmark_main)
  imsmc_project_warnings(imsmc_bench)
  # The papers' configurations written once (tests/support/paper_configs.hpp).
  target_include_directories(imsmc_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # The timed production cores get IMSMC_TIMED_PRODUCTION_OPTIONS (cmake/ImsmcHelpers.cmake:
  # why, and the test that they compute bit for bit what the tests built with the default flags
  # check).
  if(IMSMC_TIMED_PRODUCTION_OPTIONS)
    set_source_files_properties(bench_production.cc PROPERTIES COMPILE_OPTIONS "${IMSMC_TIMED_PRODUCTION_OPTIONS}")
  endif()
  # The benchmarks of library calls (design, models, check, oracle, rigorous) as one translation
  # unit (docs/building.md); the files that compile what they time (the production cores, the
  # reference implementations) and the report stay alone, so their code is what it was.
  imsmc_unity_by_folder(imsmc_bench)
  set_source_files_properties(bench_production.cc bench_reference_impls.cc goals_report.cc
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

  # Smoke test of the binary and its speed-goal summary (no assertion on speed: the row must
  # show the two production impls timed, the reference columns not run, and 0 allocations).
  add_test(NAME bench.SpeedGoalSummary
           COMMAND imsmc_bench "--benchmark_filter=^step/pr_sector_discrete/production_" --benchmark_min_time=0.01)
  set_tests_properties(bench.SpeedGoalSummary PROPERTIES LABELS unit TIMEOUT 60
    PASS_REGULAR_EXPRESSION "pr_sector_discrete +[0-9.]+ +[0-9.]+ +- +- +0 +(met so far|MISSED)")
  add_test(NAME bench.SpeedGoalSummaryAfterJson
           COMMAND imsmc_bench "--benchmark_filter=^step/pr_sector_discrete/production_" --benchmark_min_time=0.01
                   --benchmark_format=json)
  set_tests_properties(bench.SpeedGoalSummaryAfterJson PROPERTIES LABELS unit TIMEOUT 60
    PASS_REGULAR_EXPRESSION "\"benchmarks\": \\[.*pr_sector_discrete +[0-9.]+ +[0-9.]+ +- +- +0 ")
endif()
