# Packaging test: install this build into a scratch prefix, then configure, build and run a tiny
# downstream project that does find_package(imsmc CONFIG REQUIRED).
add_test(NAME packaging.consumer_project
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/consumer-work ${CMAKE_CXX_COMPILER})
set_tests_properties(packaging.consumer_project PROPERTIES LABELS unit TIMEOUT 600)
