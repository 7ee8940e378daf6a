# scripts/coverage (docs/coverage.md). The instrumented suite it builds is suite/ (top-level
# IMSMC_COVERAGE, not part of this build).
#   coverage.script_usage  usage and --out errors (exit 2, nothing touched), before any build: fast,
#                          in the default run
#   coverage.script_run    a whole run into a scratch build (both instrumented builds from
#                          scratch, then only the no-heap test binary runs; measured 4 min 54 s on
#                          2 shared cores): label slow, so not in the default run
add_test(NAME coverage.script_usage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_coverage_script.sh usage ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/usage-work)
set_tests_properties(coverage.script_usage PROPERTIES LABELS coverage TIMEOUT 120)
add_test(NAME coverage.script_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_coverage_script.sh run ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/run-work)
set_tests_properties(coverage.script_run PROPERTIES LABELS "coverage;slow" TIMEOUT 3600)
