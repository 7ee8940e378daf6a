# Production cores: closed-form, property and bad-input tests (self-standing; the differential
# tests against the reference come with the reference laws).
#
# One executable (set up like imsmc_add_test: test_support provides main and the RapidCheck
# seed); its RapidCheck suites are named *Prop and carry the label `property`, everything else
# `unit`. (imsmc_add_test gives one label list to the whole binary, and a two-item list does not
# survive gtest_discover_tests' PROPERTIES, so the binary registers its two halves itself.)
add_executable(production_unit_tests
  pr_sector_discrete_test.cc
  pr_sector_continuous_test.cc
  block_control_test.cc
  motor_observer_test.cc
  transforms_test.cc
  instantiate_all_test.cc)
target_link_libraries(production_unit_tests PRIVATE test_support)
imsmc_project_warnings(production_unit_tests)
gtest_discover_tests(production_unit_tests
  TEST_FILTER "-*Prop.*"
  PROPERTIES LABELS unit TIMEOUT 300
  DISCOVERY_TIMEOUT 120)
gtest_discover_tests(production_unit_tests
  TEST_FILTER "*Prop.*"
  PROPERTIES LABELS property TIMEOUT 300
  DISCOVERY_TIMEOUT 120)

# Own binary: it replaces the global operator new to count allocations.
imsmc_add_test(NAME production_no_heap_tests
  SOURCES zero_allocation_test.cc
  LABELS unit)
imsmc_add_test(NAME production_hysteresis_stateful_tests SOURCES hysteresis_stateful_test.cc LABELS property)
