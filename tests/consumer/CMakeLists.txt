# Packaging test: install this build into a scratch prefix, then configure, build and run a tiny
# downstream project that does find_package(imsmc CONFIG REQUIRED). The consumer is compiled
# with this build's flags: an installed sanitizer (or coverage) build is instrumented, and its
# consumers must link the same runtime.
add_test(NAME packaging.consumer_project
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/consumer-work ${CMAKE_CXX_COMPILER}
          "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(packaging.consumer_project PROPERTIES LABELS unit TIMEOUT 600)
