# imsmc::reference — scalar-templated transcription of the two papers at selectable precision.
# Templates are explicitly instantiated once per scalar in the .cc files
# (IMSMC_FOR_EACH_REFERENCE_SCALAR); heavy modules keep one scalar per translation unit
# (src/<module>_<scalar>.cc) because each multiprecision instantiation costs ~20-100 s of g++.
file(GLOB _reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(imsmc_reference STATIC ${_reference_sources})
add_library(imsmc::reference ALIAS imsmc_reference)
set_target_properties(imsmc_reference PROPERTIES EXPORT_NAME reference OUTPUT_NAME imsmc_reference
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(imsmc_reference PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imsmc_reference PUBLIC Eigen3::Eigen Boost::headers PkgConfig::MPFR
                      PkgConfig::GMP quadmath)
target_compile_features(imsmc_reference PUBLIC cxx_std_20)

# clang does not search gcc's private include directory, where Debian ships quadmath.h (the
# float128 scalar needs it). Adding that whole directory would shadow clang's own intrinsics
# headers, so only the two quadmath headers are copied into the build tree.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  include(CheckIncludeFileCXX)
  check_include_file_cxx(quadmath.h IMSMC_CLANG_FINDS_QUADMATH_H)
  if(NOT IMSMC_CLANG_FINDS_QUADMATH_H)
    file(GLOB _gcc_quadmath_h /usr/lib/gcc/*/*/include/quadmath.h)
    list(SORT _gcc_quadmath_h COMPARE NATURAL ORDER DESCENDING)
    list(GET _gcc_quadmath_h 0 _quadmath_h)
    if(NOT _quadmath_h)
      message(FATAL_ERROR "quadmath.h not found (install gcc's libquadmath headers: package libgcc-12-dev)")
    endif()
    get_filename_component(_quadmath_dir "${_quadmath_h}" DIRECTORY)
    file(COPY "${_quadmath_dir}/quadmath.h" "${_quadmath_dir}/quadmath_weak.h"
         DESTINATION "${CMAKE_BINARY_DIR}/quadmath-include")
    target_include_directories(imsmc_reference SYSTEM PUBLIC
      $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/quadmath-include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/imsmc/quadmath-include>)
    # A clang consumer of the installed tree needs them as much as this build does.
    install(FILES "${CMAKE_BINARY_DIR}/quadmath-include/quadmath.h" "${CMAKE_BINARY_DIR}/quadmath-include/quadmath_weak.h"
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/imsmc/quadmath-include)
    message(STATUS "clang: quadmath.h taken from ${_quadmath_dir}")
  endif()
endif()
imsmc_project_warnings(imsmc_reference)
# The reference's optimisation (docs/building.md, "The reference at -O1"): its arithmetic at
# Float128, Mp50 and MpDyn is calls into libquadmath and MPFR, which no optimisation level
# speeds up, and -O1 costs g++ about 40 CPU-seconds less than -O3 for the two units. Measured
# with imsmc_bench: the same time per step, design and check within 3%; the same values (no
# level reorders or contracts floating-point operations without -ffast-math, and x86-64's
# baseline has no FMA), so the evidence bundle is byte-identical. Empty: the build type's
# level (the default outside Release).
imsmc_optimization_option(IMSMC_REFERENCE_OPTIMIZATION "Optimisation flag of the reference library ('' = the build type's)")
if(IMSMC_REFERENCE_OPTIMIZATION)
  target_compile_options(imsmc_reference PRIVATE ${IMSMC_REFERENCE_OPTIMIZATION})
endif()
imsmc_precompile_headers(imsmc_reference ${IMSMC_LIBRARY_PCH_HEADERS})
# Two unity units (docs/building.md): the modules that instantiate Eigen's decompositions at
# every scalar (general sector, Riccati, PR-sector designs) in one, so that each decomposition
# is instantiated once per scalar, and the other modules in the other.
imsmc_unity_groups(imsmc_reference "^(general_sector|riccati|sector_design)" decompositions modules)
install(TARGETS imsmc_reference EXPORT imsmc-reference-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT imsmc-reference-targets NAMESPACE imsmc:: DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
