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
imsmc_project_warnings(imsmc_reference)
install(TARGETS imsmc_reference EXPORT imsmcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
