# Production cores: closed-form, property and bad-input tests (self-standing; the differential
# tests against the reference come with the reference laws).
imsmc_add_test(NAME production_unit_tests
  SOURCES pr_sector_discrete_test.cc
          pr_sector_continuous_test.cc
          block_control_test.cc
          motor_observer_test.cc
          transforms_test.cc
          instantiate_all_test.cc
  LABELS unit property)

# Own binary: it replaces the global operator new to count allocations.
imsmc_add_test(NAME production_no_heap_tests
  SOURCES zero_allocation_test.cc
  LABELS unit)
