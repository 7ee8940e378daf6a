# Packaging tests: install this build into a scratch prefix, then configure, build and run tiny
# downstream projects. The consumers are compiled with this build's flags: an installed sanitizer
# (or coverage) build is instrumented, and its consumers must link the same runtime.
set(_run ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh)

# find_package(imsmc CONFIG REQUIRED) with every component; links production and reference.
add_test(NAME packaging.consumer_project
  COMMAND ${_run} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/project
          ${CMAKE_CURRENT_BINARY_DIR}/consumer-work ${CMAKE_CXX_COMPILER}
          "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")

# COMPONENTS production on a machine without any of the other components' libraries.
add_test(NAME packaging.firmware_consumer
  COMMAND ${_run} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/firmware
          ${CMAKE_CURRENT_BINARY_DIR}/firmware-work ${CMAKE_CXX_COMPILER}
          "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}"
          -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_OpenSSL=ON -DCMAKE_DISABLE_FIND_PACKAGE_Threads=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON)

# Dependencies are found per component, and only when asked for.
add_test(NAME packaging.components
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_components.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/components-work)

set_tests_properties(packaging.consumer_project packaging.firmware_consumer packaging.components
                     PROPERTIES LABELS unit TIMEOUT 600)
