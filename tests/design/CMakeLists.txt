# Design core tests: closed forms, residuals, failure paths, reference vectors, CLI
# (unit) and 50-vs-100-digit agreement and Lyapunov identities on generated systems (property).
# Every test of this folder is one executable, `design_tests`, compiled as one translation unit
# (GROUP, docs/building.md); each call labels its own tests.
imsmc_add_test(NAME design_unit_tests GROUP design_tests
  SOURCES design_unit_test.cc design_cli_test.cc
  LABELS unit)
imsmc_add_test(NAME design_property_tests GROUP design_tests
  SOURCES design_property_test.cc
  LABELS property
  TIMEOUT 600)
