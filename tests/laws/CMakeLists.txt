# Laws and observers of both papers: reference vectors, examples, properties.
imsmc_add_test(NAME laws_unit_tests
  SOURCES sector_laws_vectors_test.cc paper2_vectors_test.cc ops_laws_test.cc precision_test.cc
  LABELS unit)
imsmc_add_test(NAME laws_property_tests
  SOURCES sector_properties_test.cc paper2_properties_test.cc sector_generated_properties_test.cc
  LABELS property)
# The general PR-sliding sector [P1 (11)-(24)]: closed form, errors, CLI (unit); the split's
# identities and the Riccati special case on generated inputs (property).
imsmc_add_test(NAME general_sector_tests SOURCES general_sector_test.cc LABELS unit)
imsmc_add_test(NAME general_sector_property_tests SOURCES general_sector_properties_test.cc LABELS property)
