# The foundation: numbers, JSON, the CLI contract and hostile input, one executable compiled as
# one translation unit (UNITY, docs/building.md).
imsmc_add_test(NAME foundation_tests
  SOURCES numeric_io_test.cc json_io_test.cc cli_test.cc contract_test.cc hostile_input_test.cc
  LABELS unit
  UNITY)
