# The instrumented production coverage suite (top-level IMSMC_COVERAGE=gcov|mcdc; presets
# `coverage` and `coverage-mcdc`; run by scripts/coverage, docs/coverage.md). It builds the
# production unit tests of tests/production (the same source list as the default build, see
# tests/production/unit_sources.cmake) against a minimal test main, without the reference,
# proofs or oracle libraries: the budget evaluators the tests use are header-only templates.
# Not measured here: production_hysteresis_stateful_tests (it needs the oracle library) and the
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

# test main + data reader only (tests/support/run_command needs the imsmc binary: not built here).
add_library(coverage_test_support STATIC ${_repo}/tests/support/main.cc ${_repo}/tests/support/test_data.cc)
target_include_directories(coverage_test_support PUBLIC
  ${_repo}/tests ${_repo}/reference/include ${_repo}/oracle/include)
target_link_libraries(coverage_test_support PUBLIC
  imsmc_production GTest::gtest rapidcheck rapidcheck_gtest
  Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json PkgConfig::MPFR PkgConfig::GMP)
# clang does not search gcc's private include directory, where Debian ships quadmath.h (the
# reference scalar header includes it): copy the two headers, as reference/CMakeLists.txt does.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB _gcc_quadmath_h /usr/lib/gcc/*/*/include/quadmath.h)
  list(SORT _gcc_quadmath_h COMPARE NATURAL ORDER DESCENDING)
  list(GET _gcc_quadmath_h 0 _quadmath_h)
  get_filename_component(_quadmath_dir "${_quadmath_h}" DIRECTORY)
  file(COPY "${_quadmath_dir}/quadmath.h" "${_quadmath_dir}/quadmath_weak.h"
       DESTINATION "${CMAKE_BINARY_DIR}/quadmath-include")
  target_include_directories(coverage_test_support SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/quadmath-include)
endif()
target_compile_definitions(coverage_test_support PUBLIC IMSMC_DEFAULT_RC_PARAMS="seed=20261212")
set_source_files_properties(${_repo}/tests/support/test_data.cc PROPERTIES
  COMPILE_DEFINITIONS IMSMC_TEST_DATA_DIR="${_repo}/tests/data")

foreach(suite IN ITEMS unit no_heap)
  if(suite STREQUAL "unit")
    set(_srcs ${IMSMC_PRODUCTION_UNIT_TEST_SOURCES})
  else()
    set(_srcs ${IMSMC_PRODUCTION_NO_HEAP_TEST_SOURCES})
  endif()
  add_executable(coverage_production_${suite} ${_srcs})
  target_link_libraries(coverage_production_${suite} PRIVATE coverage_test_support)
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
