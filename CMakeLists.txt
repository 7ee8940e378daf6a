# imsmc: verification-grade reference, production cores, proofs and oracle for
# sliding-mode control of induction motors. One top-level folder per layer.
cmake_minimum_required(VERSION 3.25)
project(imsmc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Reference oracle and production cores for sliding-mode induction-motor control")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# float128 (libquadmath) needs the GNU dialect (-std=gnu++20).
set(CMAKE_CXX_EXTENSIONS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(IMSMC_TOP_LEVEL ON)
else()
  set(IMSMC_TOP_LEVEL OFF)
endif()
option(IMSMC_BUILD_TESTS "Build the test suite" ${IMSMC_TOP_LEVEL})
option(IMSMC_BUILD_BENCH "Build the benchmarks" ${IMSMC_TOP_LEVEL})
option(IMSMC_WERROR "Treat warnings on project code as errors" ON)
# libFuzzer harnesses (tests/fuzz); the `fuzz` preset turns this on with clang 19. In the default
# build the same harnesses are compiled as corpus-replay tests under tests/.
option(IMSMC_BUILD_FUZZ "Build the libFuzzer harnesses (clang, -fsanitize=fuzzer)" OFF)
option(IMSMC_SLOW_TESTS "Register the long campaigns (CTest label 'slow')" OFF)

include(GNUInstallDirs)
# find_package(imsmc CONFIG): imsmcConfig.cmake and one export file per component
# (imsmc-<component>-targets.cmake, installed by each layer), see cmake/imsmcConfig.cmake.in.
set(IMSMC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/imsmc)
include(cmake/ImsmcHelpers.cmake)

# --- Dependencies: Debian packages only (scripts/install-deps installs them) ---
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED)  # SHA-256 of specs and evidence files (libcrypto)
# Arb (ball arithmetic; Debian libflint-arb-dev, on top of FLINT): the oracle's rigorous room
# encloses the deployed laws with it (docs/rigorous.md).
find_path(IMSMC_ARB_INCLUDE_DIR arb.h)
find_library(IMSMC_ARB_LIBRARY NAMES flint-arb arb)
find_library(IMSMC_FLINT_LIBRARY NAMES flint)
if(NOT IMSMC_ARB_INCLUDE_DIR OR NOT IMSMC_ARB_LIBRARY OR NOT IMSMC_FLINT_LIBRARY)
  message(FATAL_ERROR "Arb not found (arb.h: ${IMSMC_ARB_INCLUDE_DIR}, library flint-arb or arb: "
                      "${IMSMC_ARB_LIBRARY}, flint: ${IMSMC_FLINT_LIBRARY}). On Debian 12 install "
                      "libflint-arb-dev (scripts/install-deps does).")
endif()

# Production coverage (scripts/coverage, docs/coverage.md): IMSMC_COVERAGE=gcov (g++ --coverage)
# or mcdc (clang -fcoverage-mcdc) builds the production cores' unit tests instrumented, and
# nothing else of the tree (no reference, proofs or oracle library: a small build).
set(IMSMC_COVERAGE "" CACHE STRING "Instrumented production-only build: gcov (g++) or mcdc (clang)")
if(IMSMC_COVERAGE)
  add_subdirectory(production)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(tests/coverage/suite)
  return()
endif()

# Layers (dependencies point one way: production <- nothing; reference <- nothing of ours).
add_subdirectory(production)
add_subdirectory(reference)
add_subdirectory(proofs)
add_subdirectory(oracle)

if(IMSMC_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(tests)
endif()
if(IMSMC_BUILD_FUZZ AND NOT IMSMC_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
if(IMSMC_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(bench)
endif()

# --- Packaging: find_package(imsmc CONFIG [COMPONENTS ...]) for downstream projects ---
# The component export sets are installed by the layers; a production-only consumer needs none
# of the libraries found above.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/imsmcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/imsmcConfig.cmake
  INSTALL_DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
# ARCH_INDEPENDENT: a firmware build (32-bit Arm, tests/target) must find the header-only
# production component of a 64-bit host install; the compiled components are only usable where
# they were built, as for any static library.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/imsmcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/imsmcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/imsmcConfigVersion.cmake
        DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
