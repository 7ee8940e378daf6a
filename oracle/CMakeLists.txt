# imsmc::oracle (differential engine, contract plumbing, eval service, reports) + `imsmc`.
file(GLOB _oracle_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cc)
add_library(imsmc_oracle STATIC ${_oracle_sources})
add_library(imsmc::oracle ALIAS imsmc_oracle)
# The documents the evidence bundle carries (docs/requirements.json, docs/tool-qualification.md)
# and the report's prose (docs/report/report.md), compiled in as byte arrays so `imsmc evidence`
# works from any directory.
set(_embedded_names embedded_requirements_json embedded_tool_qualification_md embedded_report_template)
set(_embedded_docs ${PROJECT_SOURCE_DIR}/docs/requirements.json ${PROJECT_SOURCE_DIR}/docs/tool-qualification.md
                   ${PROJECT_SOURCE_DIR}/docs/report/report.md)
set(_embedded_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_docs.cc)
string(REPLACE ";" "$<SEMICOLON>" _embedded_names_arg "${_embedded_names}")
string(REPLACE ";" "$<SEMICOLON>" _embedded_docs_arg "${_embedded_docs}")
add_custom_command(OUTPUT ${_embedded_cc}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_embedded_cc} -DNAMESPACE=imsmc::oracle
          "-DNAMES=${_embedded_names_arg}" "-DFILES=${_embedded_docs_arg}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${_embedded_docs} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the documents of the evidence bundle" VERBATIM)
target_sources(imsmc_oracle PRIVATE ${_embedded_cc})
# The git commit of the source, for the evidence manifest: re-read at every build, the file
# rewritten (and the oracle relinked) only when the commit or the tree's state changes.
set(_build_info_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cc)
add_custom_target(imsmc_build_info
  COMMAND ${CMAKE_COMMAND} -DOUT=${_build_info_cc} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DBUILD_TYPE=$<CONFIG> -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${_build_info_cc} COMMENT "Recording the source's git commit" VERBATIM)
add_dependencies(imsmc_oracle imsmc_build_info)
target_sources(imsmc_oracle PRIVATE ${_build_info_cc})
set_target_properties(imsmc_oracle PROPERTIES EXPORT_NAME oracle POSITION_INDEPENDENT_CODE ON)
target_include_directories(imsmc_oracle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Non-installed headers inside the rooms (oracle/src/<room>/*.hpp: test-only hooks).
target_include_directories(imsmc_oracle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(imsmc_oracle PUBLIC imsmc_reference imsmc_production imsmc_proofs
                      nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE OpenSSL::Crypto ${IMSMC_ARB_LIBRARY} ${IMSMC_FLINT_LIBRARY})
# Arb's headers are private to the rigorous room's sources (its public headers do not include them).
target_include_directories(imsmc_oracle PRIVATE ${IMSMC_ARB_INCLUDE_DIR})
target_compile_definitions(imsmc_oracle PRIVATE IMSMC_VERSION_STRING="${PROJECT_VERSION}")
imsmc_project_warnings(imsmc_oracle)
imsmc_precompile_headers(imsmc_oracle ${IMSMC_ORACLE_PCH_HEADERS})
# Rooms compiled together share the parsing of the heavy headers and the instantiation of the
# templates they use (docs/building.md: io with deploy did not pay).
imsmc_unity_by_folder(imsmc_oracle MERGE prove+rigorous+eval diff+check scenarios+evidence+cli)

add_executable(imsmc app/main.cc)
target_link_libraries(imsmc PRIVATE imsmc_oracle CLI11::CLI11)
imsmc_project_warnings(imsmc)

install(TARGETS imsmc_oracle EXPORT imsmc-oracle-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT imsmc-oracle-targets NAMESPACE imsmc:: DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
install(TARGETS imsmc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
