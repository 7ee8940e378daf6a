# imsmc::oracle (differential engine, contract plumbing, eval service, reports) + `imsmc`.
file(GLOB _oracle_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cc)
add_library(imsmc_oracle STATIC ${_oracle_sources})
add_library(imsmc::oracle ALIAS imsmc_oracle)
# The documents the evidence bundle carries (docs/requirements.json, docs/tool-qualification.md),
# compiled in as byte arrays so `imsmc evidence` works from any directory.
set(_embedded_docs ${PROJECT_SOURCE_DIR}/docs/requirements.json ${PROJECT_SOURCE_DIR}/docs/tool-qualification.md)
set(_embedded_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_docs.cc)
add_custom_command(OUTPUT ${_embedded_cc}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_embedded_cc} -DNAMESPACE=imsmc::oracle
          "-DNAMES=embedded_requirements_json$<SEMICOLON>embedded_tool_qualification_md"
          "-DFILES=${PROJECT_SOURCE_DIR}/docs/requirements.json$<SEMICOLON>${PROJECT_SOURCE_DIR}/docs/tool-qualification.md"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${_embedded_docs} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding docs/requirements.json and docs/tool-qualification.md" VERBATIM)
target_sources(imsmc_oracle PRIVATE ${_embedded_cc})
set_target_properties(imsmc_oracle PROPERTIES EXPORT_NAME oracle POSITION_INDEPENDENT_CODE ON)
target_include_directories(imsmc_oracle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Non-installed headers inside the rooms (oracle/src/<room>/*.hpp: test-only hooks).
target_include_directories(imsmc_oracle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(imsmc_oracle PUBLIC imsmc_reference imsmc_production imsmc_proofs
                      nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE OpenSSL::Crypto)
target_compile_definitions(imsmc_oracle PRIVATE IMSMC_VERSION_STRING="${PROJECT_VERSION}")
imsmc_project_warnings(imsmc_oracle)
imsmc_precompile_headers(imsmc_oracle ${IMSMC_ORACLE_PCH_HEADERS})

add_executable(imsmc app/main.cc)
target_link_libraries(imsmc PRIVATE imsmc_oracle CLI11::CLI11)
imsmc_project_warnings(imsmc)

install(TARGETS imsmc_oracle EXPORT imsmc-oracle-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT imsmc-oracle-targets NAMESPACE imsmc:: DESTINATION ${IMSMC_INSTALL_CMAKEDIR})
install(TARGETS imsmc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
