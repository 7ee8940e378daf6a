# Sources of production_unit_tests, shared with the instrumented coverage suite
# (tests/coverage/suite): a test added here is measured by scripts/coverage too.
set(IMSMC_PRODUCTION_UNIT_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/pr_sector_discrete_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/pr_sector_continuous_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/block_control_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/motor_observer_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/transforms_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/instantiate_all_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/production_c_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/decision_coverage_test.cc)
# production_c_test.cc needs the C interface's translation unit (target imsmc_production_c).
# The own-binary tests the coverage suite runs as well (each replaces or needs something global).
set(IMSMC_PRODUCTION_NO_HEAP_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/zero_allocation_test.cc)
