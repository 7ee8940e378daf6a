# Production cores: closed-form, property and bad-input tests (self-standing; the differential
# tests against the reference come with the reference laws).
imsmc_add_test(NAME production_unit_tests
  SOURCES pr_sector_discrete_test.cc
  LABELS unit property)
