# imsmc::proofs — exact-rational kernel and the proof obligations for deployed designs.
file(GLOB _proofs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
if(NOT _proofs_sources)
  set(_proofs_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/placeholder.cc)
endif()
set(_search ${CMAKE_CURRENT_SOURCE_DIR}/src/search.cc)
if(_search IN_LIST _proofs_sources)  # first in the unity unit (below)
  list(REMOVE_ITEM _proofs_sources ${_search})
  list(PREPEND _proofs_sources ${_search})
endif()
add_library(imsmc_proofs STATIC ${_proofs_sources})
add_library(imsmc::proofs ALIAS imsmc_proofs)
set_target_properties(imsmc_proofs PROPERTIES EXPORT_NAME proofs POSITION_INDEPENDENT_CODE ON)
target_include_directories(imsmc_proofs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imsmc_proofs PUBLIC imsmc_reference imsmc_production Boost::headers)
imsmc_project_warnings(imsmc_proofs)
imsmc_reuse_precompiled_headers(imsmc_proofs imsmc_reference)  # the same flags
# One translation unit (docs/building.md), search.cc first: the obligation files' `using
# namespace detail` holds for the rest of the unit and would put the exact Matrix operators
# beside search.cc's long double Eigen products, where Boost 1.74's convertibility test of an
# Eigen matrix to a rational is a hard error. A using-directive acts only below it, so search.cc
# is included before them.
imsmc_unity_by_folder(imsmc_proofs)
install(TARGETS imsmc_proofs EXPORT imsmc-proofs-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT imsmc-proofs-targets NAMESPACE imsmc:: DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
