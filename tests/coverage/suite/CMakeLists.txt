# The instrumented production coverage suite (top-level IMSMC_COVERAGE=gcov|mcdc; presets
# `coverage` and `coverage-mcdc`; run by scripts/coverage, docs/coverage.md). It builds the
# production unit tests of tests/production (the same source list as the default build, see
# tests/production/unit_sources.cmake) against a minimal test main, without the reference,
# proofs or oracle libraries: the budget evaluators the tests use are header-only templates.
# Not measured here: tests/laws/hysteresis_stateful_test.cc (it needs the oracle library) and the
# vectoriser twin test (it compares optimised programs' output bits, no production decision).
set(_repo ${PROJECT_SOURCE_DIR})
include(${_repo}/tests/production/unit_sources.cmake)

if(IMSMC_COVERAGE STREQUAL "gcov")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(FATAL_ERROR "IMSMC_COVERAGE=gcov needs g++ (got ${CMAKE_CXX_COMPILER_ID})")
  endif()
  # -fprofile-abs-path: gcovr finds the headers whatever the build directory.
  set(_cov_compile --coverage -fprofile-abs-path -O0 -g)
  set(_cov_link --coverage)
elseif(IMSMC_COVERAGE STREQUAL "mcdc")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 19)
    message(FATAL_ERROR "IMSMC_COVERAGE=mcdc needs clang >= 19 (got ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION})")
  endif()
  set(_cov_compile -fprofile-instr-generate -fcoverage-mapping -fcoverage-mcdc -O0 -g)
  set(_cov_link -fprofile-instr-generate)
else()
  message(FATAL_ERROR "IMSMC_COVERAGE must be gcov or mcdc (got '${IMSMC_COVERAGE}')")
endif()

# The core test support (main, comparators, data reader) and the header-only budget view, as
# in the default build (tests/support/test_core.cmake); no project library.
include(${_repo}/tests/support/test_core.cmake)

foreach(suite IN ITEMS unit no_heap)
  if(suite STREQUAL "unit")
    set(_srcs ${IMSMC_PRODUCTION_UNIT_TEST_SOURCES})
  else()
    set(_srcs ${IMSMC_PRODUCTION_NO_HEAP_TEST_SOURCES})
  endif()
  add_executable(coverage_production_${suite} ${_srcs})
  target_link_libraries(coverage_production_${suite} PRIVATE imsmc_test_core imsmc_production
                        imsmc_test_budget_headers)
  if(suite STREQUAL "unit")  # compiles production/src/production_c.cc into the binary, instrumented
    target_link_libraries(coverage_production_${suite} PRIVATE imsmc_production_c)
  endif()
  target_compile_options(coverage_production_${suite} PRIVATE ${_cov_compile})
  target_link_options(coverage_production_${suite} PRIVATE ${_cov_link})
  imsmc_project_warnings(coverage_production_${suite})
  # One CTest test per binary: scripts/coverage runs them with the profile settings.
  add_test(NAME coverage_suite.production_${suite} COMMAND coverage_production_${suite})
  set_tests_properties(coverage_suite.production_${suite} PROPERTIES LABELS coverage TIMEOUT 1800)
endforeach()
