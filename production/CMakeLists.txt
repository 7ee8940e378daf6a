# imsmc::production — header-only float/double per-step cores (C++17, no heap, no exceptions).
add_library(imsmc_production INTERFACE)
add_library(imsmc::production ALIAS imsmc_production)
set_target_properties(imsmc_production PROPERTIES EXPORT_NAME production)
target_include_directories(imsmc_production INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(imsmc_production INTERFACE cxx_std_17)
# The C interface (imsmc/production_c.h): one C++17 translation unit that a consumer compiles
# with its own (cross) compiler and flags, so it stays a source, not a library built here.
add_library(imsmc_production_c INTERFACE)
add_library(imsmc::production_c ALIAS imsmc_production_c)
set_target_properties(imsmc_production_c PROPERTIES EXPORT_NAME production_c)
target_sources(imsmc_production_c INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/production_c.cc>
  $<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/imsmc/production_c.cc>)
target_link_libraries(imsmc_production_c INTERFACE imsmc_production)
install(TARGETS imsmc_production imsmc_production_c EXPORT imsmc-production-targets)
install(FILES src/production_c.cc DESTINATION ${CMAKE_INSTALL_DATADIR}/imsmc)
install(EXPORT imsmc-production-targets NAMESPACE imsmc:: DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Firmware toolchains lag: every production header must compile on its own as C++17 with
# exceptions and RTTI off. One object file per header proves it (built with the tests).
if(IMSMC_BUILD_TESTS)
  file(GLOB_RECURSE _prod_headers CONFIGURE_DEPENDS
       RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp)
  set(_srcs)
  foreach(h IN LISTS _prod_headers)
    string(MAKE_C_IDENTIFIER "${h}" id)
    set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cc)
    file(CONFIGURE OUTPUT ${src} CONTENT "#include <${h}>\n#include <${h}> // include guard\n")
    list(APPEND _srcs ${src})
  endforeach()
  add_library(production_header_check OBJECT ${_srcs})
  target_link_libraries(production_header_check PRIVATE imsmc_production)
  set_target_properties(production_header_check PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(production_header_check PRIVATE -fno-exceptions -fno-rtti)
  imsmc_project_warnings(production_header_check)
endif()
