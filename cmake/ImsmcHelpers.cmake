# Small helpers shared by the layers: warning flags and test/benchmark registration.

# The extra options of the benchmark's timed production translation unit (bench/CMakeLists.txt).
# GCC's basic-block (SLP) vectoriser packs the (alpha, beta) component pairs of the paper-2
# cores into SSE2 registers with more shuffles than it saves (block control: +10% time per step
# at -O3). tests/production checks that these options change no output bit.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(IMSMC_TIMED_PRODUCTION_OPTIONS -fno-tree-slp-vectorize)
else()
  set(IMSMC_TIMED_PRODUCTION_OPTIONS "")
endif()

# Warnings as errors on project code only (third-party headers come in as SYSTEM).
function(imsmc_project_warnings target)
  set(flags -Wall -Wextra -Wpedantic)
  if(IMSMC_WERROR)
    list(APPEND flags -Werror)
  endif()
  # g++ 12 reports a false -Wrestrict inside libstdc++'s std::string concatenation at -O2
  # (GCC PR 105329, fixed in 13); it fires on `"." + s`, not on project logic.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    list(APPEND flags -Wno-restrict)
  endif()
  target_compile_options(${target} PRIVATE ${flags})
endfunction()

# imsmc_add_test(NAME name SOURCES a.cc [b.cc] [LIBS ...] LABELS unit|property|... [TIMEOUT s]
#                [PRIVATE_ORACLE])
# One executable per call; every GoogleTest case becomes a CTest test carrying the labels.
# PRIVATE_ORACLE adds oracle/src to the include path, for the oracle's test-only hooks.
function(imsmc_add_test)
  cmake_parse_arguments(T "PRIVATE_ORACLE" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE test_support ${T_LIBS})
  if(T_PRIVATE_ORACLE)  # the oracle's non-installed test hooks (oracle/src/diff/fault_injection.hpp)
    target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/oracle/src)
  endif()
  imsmc_project_warnings(${T_NAME})
  # gtest_discover_tests writes PROPERTIES unquoted into its generated script, so a list of
  # labels would be split ("LABELS proof unit" makes "unit" a property name). Labels are set by a
  # second include file that runs after discovery, on the discovered test list.
  gtest_discover_tests(${T_NAME}
    TEST_LIST ${T_NAME}_TESTS
    PROPERTIES TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 120)
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake)
  file(WRITE ${label_script}
       "if(${T_NAME}_TESTS)\n  set_tests_properties(\${${T_NAME}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()
