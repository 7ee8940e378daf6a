# Test suite: GoogleTest + RapidCheck. Labels: unit, property, differential, proof, slow.
# Each area lives in tests/<area>/ with its own CMakeLists.txt (added automatically).
include(GoogleTest)

# The core half (imsmc_test_core: main, comparators, data reader; the production tests link it
# and imsmc::production only) and the oracle half below, which every other test links.
include(support/test_core.cmake)
add_library(test_support STATIC support/run_command.cc support/shared_evidence_bundle.cc)
target_link_libraries(test_support PUBLIC imsmc_test_core imsmc_oracle)
target_compile_definitions(test_support PUBLIC IMSMC_EXE="$<TARGET_FILE:imsmc>")
add_dependencies(test_support imsmc)
imsmc_project_warnings(test_support)
imsmc_test_driver_options(test_support)  # the flags its precompiled header is reused with
imsmc_precompile_headers(test_support ${IMSMC_TEST_PCH_HEADERS})

# The evidence bundle that the tests of every imsmc_add_test(... SHARED_EVIDENCE_BUNDLE) call
# read: written once per CTest run by this fixture test instead of once per test process
# (docs/testing.md, "Shared evidence bundle").
# Its run, `imsmc evidence --cases 300 --seed 5`, is named here only: the fixture's script and
# tests/support/shared_evidence_bundle.cc take the numbers from these two.
set(IMSMC_SHARED_EVIDENCE_BUNDLE ${CMAKE_CURRENT_BINARY_DIR}/shared-evidence/b)
set(_shared_evidence_cases 300)
set(_shared_evidence_seed 5)
target_compile_definitions(test_support PRIVATE IMSMC_SHARED_EVIDENCE_CASES="${_shared_evidence_cases}"
                           IMSMC_SHARED_EVIDENCE_SEED="${_shared_evidence_seed}")
add_test(NAME evidence.shared_bundle
         COMMAND ${CMAKE_COMMAND} -DIMSMC=$<TARGET_FILE:imsmc> -DBUNDLE=${IMSMC_SHARED_EVIDENCE_BUNDLE}
                 -DCASES=${_shared_evidence_cases} -DSEED=${_shared_evidence_seed}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_shared_evidence_bundle.cmake)
set_tests_properties(evidence.shared_bundle PROPERTIES LABELS unit TIMEOUT 300
                     FIXTURES_SETUP shared_evidence_bundle)

file(GLOB _test_areas CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(area_cmake IN LISTS _test_areas)
  get_filename_component(area_dir ${area_cmake} DIRECTORY)
  add_subdirectory(${area_dir})
endforeach()
