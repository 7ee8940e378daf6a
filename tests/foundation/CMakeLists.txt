imsmc_add_test(NAME foundation_tests
  SOURCES numeric_io_test.cc
  LABELS unit)
