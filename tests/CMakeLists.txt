# Test suite: GoogleTest + RapidCheck. Labels: unit, property, differential, proof, slow.
# Each area lives in tests/<area>/ with its own CMakeLists.txt (added automatically).
include(GoogleTest)

# Default RapidCheck parameters for CTest runs: a fixed seed, so CI is reproducible. Override
# with -DIMSMC_RC_PARAMS="seed=N max_success=M", or run a test binary with RC_PARAMS set.
set(IMSMC_RC_PARAMS "seed=20261212" CACHE STRING "RC_PARAMS default for RapidCheck tests")

add_library(test_support STATIC
  support/main.cc
  support/compare.cc
  support/run_command.cc
  support/test_data.cc)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC imsmc_oracle GTest::gtest rapidcheck rapidcheck_gtest)
target_compile_definitions(test_support PUBLIC
  IMSMC_EXE="$<TARGET_FILE:imsmc>"
  IMSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMSMC_DEFAULT_RC_PARAMS="${IMSMC_RC_PARAMS}")
add_dependencies(test_support imsmc)
# The data directory is known to one translation unit only (support/test_data.cc).
set_source_files_properties(support/test_data.cc PROPERTIES
  COMPILE_DEFINITIONS IMSMC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
imsmc_project_warnings(test_support)

file(GLOB _test_areas CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(area_cmake IN LISTS _test_areas)
  get_filename_component(area_dir ${area_cmake} DIRECTORY)
  add_subdirectory(${area_dir})
endforeach()
