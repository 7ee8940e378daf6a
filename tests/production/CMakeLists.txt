# Production cores: closed-form, property and bad-input tests (self-standing; the differential
# tests against the reference come with the reference laws).
#
# They link the core test support and imsmc::production only (PRODUCTION): the budget
# evaluators they use are header-only templates (imsmc_test_budget_headers). The RapidCheck
# suites are named *Prop and carry the label `property`, everything else `unit`.
include(unit_sources.cmake)
imsmc_add_test(NAME production_unit_tests
  SOURCES ${IMSMC_PRODUCTION_UNIT_TEST_SOURCES}
  LIBS imsmc_production_c imsmc_test_budget_headers
  LABELS unit PROPERTY_LABELS property
  PRODUCTION UNITY)
# One unity unit of all eight sources (docs/building.md: 22.1 CPU-seconds against 55.3 one by
# one; the cores' templates at float and double are instantiated once for all of them).

# Own binary: it replaces the global operator new to count allocations.
imsmc_add_test(NAME production_no_heap_tests
  SOURCES ${IMSMC_PRODUCTION_NO_HEAP_TEST_SOURCES}
  LABELS unit
  PRODUCTION)

# The benchmark's timed production TU is built with IMSMC_TIMED_PRODUCTION_OPTIONS. The twin
# program is built three times: with the project's flags, with those options, and with
# -ffast-math (a control that must change bits); the test compares the programs' output hashes.
set(_twin_options_project_flags "")
set(_twin_options_bench_flags ${IMSMC_TIMED_PRODUCTION_OPTIONS})
set(_twin_options_fast_math -ffast-math)
foreach(variant project_flags bench_flags fast_math)
  add_executable(production_twin_${variant} vectoriser_twin.cc)
  target_link_libraries(production_twin_${variant} PRIVATE imsmc_production)
  target_include_directories(production_twin_${variant} PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # the timed samples
  target_compile_options(production_twin_${variant} PRIVATE ${_twin_options_${variant}})
  imsmc_project_warnings(production_twin_${variant})
endforeach()
imsmc_add_test(NAME production_vectoriser_bitwise_tests SOURCES vectoriser_bitwise_test.cc LABELS unit)
target_compile_definitions(production_vectoriser_bitwise_tests PRIVATE
  IMSMC_TWIN_PROJECT_FLAGS="$<TARGET_FILE:production_twin_project_flags>"
  IMSMC_TWIN_BENCH_FLAGS="$<TARGET_FILE:production_twin_bench_flags>"
  IMSMC_TWIN_FAST_MATH="$<TARGET_FILE:production_twin_fast_math>")
add_dependencies(production_vectoriser_bitwise_tests
  production_twin_project_flags production_twin_bench_flags production_twin_fast_math)
