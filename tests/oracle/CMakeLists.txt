imsmc_add_test(NAME oracle_engine_tests
  SOURCES diff_engine_test.cc trace_csv_test.cc
  LABELS unit)
