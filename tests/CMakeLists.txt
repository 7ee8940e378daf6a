# Test suite: GoogleTest + RapidCheck. Labels: unit, property, differential, proof, slow.
# Each area lives in tests/<area>/ with its own CMakeLists.txt (added automatically).
include(GoogleTest)

# The core half (imsmc_test_core: main, comparators, data reader; the production tests link it
# and imsmc::production only) and the oracle half below, which every other test links.
include(support/test_core.cmake)
add_library(test_support STATIC support/run_command.cc)
target_link_libraries(test_support PUBLIC imsmc_test_core imsmc_oracle)
target_compile_definitions(test_support PUBLIC IMSMC_EXE="$<TARGET_FILE:imsmc>")
add_dependencies(test_support imsmc)
imsmc_project_warnings(test_support)
imsmc_test_driver_options(test_support)  # the flags its precompiled header is reused with
imsmc_precompile_headers(test_support ${IMSMC_TEST_PCH_HEADERS})

file(GLOB _test_areas CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(area_cmake IN LISTS _test_areas)
  get_filename_component(area_dir ${area_cmake} DIRECTORY)
  add_subdirectory(${area_dir})
endforeach()
