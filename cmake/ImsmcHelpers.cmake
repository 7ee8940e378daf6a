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

# imsmc_uses_std_regex(target): g++ 12 with -fsanitize=address,undefined (the asan-ubsan preset,
# at -O1 and -O2 alike) reports a false -Wmaybe-uninitialized inside libstdc++'s std::function
# where std::regex builds its automaton: not in the target's code. Off for such targets there.
function(imsmc_uses_std_regex target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# --- Precompiled headers (docs/building.md) ---
# Parsing Eigen, Boost.Multiprecision, nlohmann::json, GoogleTest and RapidCheck costs several
# seconds of g++ per translation unit; a precompiled header parses them once per flag set (g++
# falls back to the real headers when a user's flags differ, so it can cost time, never change a
# result). Opt-in for now: with g++ 12, tests/oracle/prove_test.cc compiled through the test
# support's precompiled header reports a false -Warray-bounds inside libstdc++'s std::string
# operator+ (an error under -Werror) that the same compile without it does not, and the whole
# tree has not yet been built with it. Not for clang (which refuses a precompiled header whose
# command-line macros differ) or under ccache (which does not cache such a compile).
option(IMSMC_PCH "Precompiled headers for the heavy third-party headers (g++, no ccache)" OFF)

# The header sets, one per flag set: the libraries (-fPIC) and the test executables.
set(IMSMC_LIBRARY_PCH_HEADERS
  <Eigen/Core> <Eigen/Cholesky> <Eigen/Eigenvalues> <Eigen/LU> <Eigen/QR>
  <boost/multiprecision/cpp_bin_float.hpp> <boost/multiprecision/float128.hpp>
  <boost/multiprecision/mpfr.hpp>
  <algorithm> <cmath> <functional> <map> <sstream> <stdexcept> <string> <vector>)
set(IMSMC_ORACLE_PCH_HEADERS ${IMSMC_LIBRARY_PCH_HEADERS} <nlohmann/json.hpp> <filesystem>)
set(IMSMC_TEST_CORE_PCH_HEADERS
  <gtest/gtest.h> <rapidcheck.h> <rapidcheck/gtest.h> <nlohmann/json.hpp> <Eigen/Core>
  <algorithm> <cmath> <functional> <map> <sstream> <stdexcept> <string> <vector>)
set(IMSMC_TEST_PCH_HEADERS ${IMSMC_TEST_CORE_PCH_HEADERS} ${IMSMC_ORACLE_PCH_HEADERS})
list(REMOVE_DUPLICATES IMSMC_TEST_PCH_HEADERS)

# imsmc_precompile_headers(target header...): target builds a precompiled header of these.
function(imsmc_precompile_headers target)
  if(IMSMC_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# imsmc_reuse_precompiled_headers(target from): target (same compile flags as `from`) uses the
# precompiled header of `from` instead of building its own.
function(imsmc_reuse_precompiled_headers target from)
  if(IMSMC_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()

# Unity builds (docs/building.md): the sources of one folder are compiled as one translation
# unit, so the heavy headers are parsed, and the templates they share (Eigen and
# Boost.Multiprecision arithmetic, nlohmann::json, GoogleTest) instantiated and optimised, once
# per folder instead of once per file. Nothing else changes: every source still stands alone
# (IMSMC_UNITY_BUILD=OFF builds them one by one; the clang-release preset does, so a source that
# leans on a header another file of its folder included is caught there).
option(IMSMC_UNITY_BUILD "Compile each source folder of a library or test as one translation unit" ON)

# imsmc_unity_by_folder(target [MERGE a+b ...]): one unity translation unit per folder of the
# target's sources (generated sources, outside the source tree, stay separate); MERGE puts the
# folders named a, b, ... (last path component) in one unit.
function(imsmc_unity_by_folder target)
  if(NOT IMSMC_UNITY_BUILD)
    return()
  endif()
  cmake_parse_arguments(U "" "" "MERGE" ${ARGN})
  get_target_property(sources ${target} SOURCES)
  get_target_property(source_dir ${target} SOURCE_DIR)
  foreach(source IN LISTS sources)
    get_filename_component(path "${source}" ABSOLUTE BASE_DIR "${source_dir}")
    cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${path}" NORMALIZE inside)
    cmake_path(IS_PREFIX PROJECT_BINARY_DIR "${path}" NORMALIZE generated)
    if(NOT inside OR generated OR NOT path MATCHES "\\.(cc|cpp)$")
      continue()
    endif()
    get_filename_component(folder "${path}" DIRECTORY)
    file(RELATIVE_PATH group "${PROJECT_SOURCE_DIR}" "${folder}")
    get_filename_component(folder_name "${folder}" NAME)
    foreach(merged IN LISTS U_MERGE)
      string(REPLACE "+" ";" members "${merged}")
      if(folder_name IN_LIST members)
        set(group "${merged}")
      endif()
    endforeach()
    set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP "${group}")
  endforeach()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endfunction()

# imsmc_unity_groups(target regex in out): two units of the target's sources, those whose file
# name matches `regex` (the group `in`) and the others (the group `out`).
function(imsmc_unity_groups target regex in out)
  if(NOT IMSMC_UNITY_BUILD)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    get_filename_component(name "${source}" NAME)
    set(group ${out})
    if(name MATCHES "${regex}")
      set(group ${in})
    endif()
    set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP ${group})
  endforeach()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endfunction()

# imsmc_optimization_option(VAR DOC): the cache variable VAR, an optimisation flag a target
# applies after the build type's flags (docs/building.md: the test drivers and the reference).
# Default -O1 in a Release build with g++ or clang; empty (the build type's level) otherwise, so
# the sanitizer and fuzzing presets (RelWithDebInfo) keep the flags they were checked with.
function(imsmc_optimization_option var doc)
  set(default "")
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(default -O1)
  endif()
  set(${var} "${default}" CACHE STRING "${doc}")
endfunction()

# Test registration (imsmc_add_test): cmake/ImsmcTests.cmake.
include(${CMAKE_CURRENT_LIST_DIR}/ImsmcTests.cmake)
