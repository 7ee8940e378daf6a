# The core half of the test support (included by tests/CMakeLists.txt and by the instrumented
# coverage suite, tests/coverage/suite): the test main with its fixed RapidCheck seed, the ulp
# comparators' compiled half and the tests/data reader. It links GoogleTest, RapidCheck and
# header-only libraries, no project library: the production cores' tests link this and
# imsmc::production only. The oracle half (`test_support`, tests/CMakeLists.txt) adds the
# running of the `imsmc` binary and the project libraries.
# Default RapidCheck parameters for CTest runs: a fixed seed, so CI is reproducible. Override
# with -DIMSMC_RC_PARAMS="seed=N max_success=M", or run a test binary with RC_PARAMS set.
set(IMSMC_RC_PARAMS "seed=20261212" CACHE STRING "RC_PARAMS default for RapidCheck tests")

get_filename_component(_imsmc_tests_dir ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
add_library(imsmc_test_core STATIC
  ${_imsmc_tests_dir}/support/main.cc
  ${_imsmc_tests_dir}/support/compare.cc
  ${_imsmc_tests_dir}/support/test_data.cc)
target_include_directories(imsmc_test_core PUBLIC ${_imsmc_tests_dir})
target_link_libraries(imsmc_test_core PUBLIC GTest::gtest rapidcheck rapidcheck_gtest
                      nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(imsmc_test_core PUBLIC
  IMSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMSMC_DEFAULT_RC_PARAMS="${IMSMC_RC_PARAMS}")
# The data directory is known to one translation unit only (support/test_data.cc).
set_source_files_properties(${_imsmc_tests_dir}/support/test_data.cc PROPERTIES
  COMPILE_DEFINITIONS IMSMC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
imsmc_project_warnings(imsmc_test_core)
imsmc_precompile_headers(imsmc_test_core ${IMSMC_TEST_CORE_PCH_HEADERS})

# The production tests' header-only view of the paper-2 budget evaluators
# (imsmc/oracle/compare/paper2_budget.hpp, templated on the working scalar; its default scalar
# names the reference's Float128): include paths only, nothing of the oracle or the reference is
# compiled or linked.
add_library(imsmc_test_budget_headers INTERFACE)
target_include_directories(imsmc_test_budget_headers INTERFACE
  ${PROJECT_SOURCE_DIR}/reference/include ${PROJECT_SOURCE_DIR}/oracle/include)
target_link_libraries(imsmc_test_budget_headers INTERFACE Boost::headers PkgConfig::MPFR PkgConfig::GMP)
# clang does not search gcc's private include directory, where Debian ships quadmath.h (the
# reference scalar header includes it): copy the two headers, as reference/CMakeLists.txt does.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB _gcc_quadmath_h /usr/lib/gcc/*/*/include/quadmath.h)
  list(SORT _gcc_quadmath_h COMPARE NATURAL ORDER DESCENDING)
  list(GET _gcc_quadmath_h 0 _quadmath_h)
  get_filename_component(_quadmath_dir "${_quadmath_h}" DIRECTORY)
  file(COPY "${_quadmath_dir}/quadmath.h" "${_quadmath_dir}/quadmath_weak.h"
       DESTINATION "${CMAKE_BINARY_DIR}/quadmath-include")
  target_include_directories(imsmc_test_budget_headers SYSTEM INTERFACE ${CMAKE_BINARY_DIR}/quadmath-include)
endif()
