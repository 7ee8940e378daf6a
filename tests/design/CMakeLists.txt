# Design core tests: closed forms, residuals, failure paths, reference vectors, CLI
# (unit) and 50-vs-100-digit agreement and Lyapunov identities on generated systems (property).
imsmc_add_test(NAME design_unit_tests
  SOURCES design_unit_test.cc design_cli_test.cc
  LABELS unit)
imsmc_add_test(NAME design_property_tests
  SOURCES design_property_test.cc
  LABELS property
  TIMEOUT 600)
