# Laws and observers of both papers: reference vectors, examples, properties.
imsmc_add_test(NAME laws_unit_tests
  SOURCES sector_laws_vectors_test.cc paper2_vectors_test.cc ops_laws_test.cc precision_test.cc
          observer_true_plant_test.cc
  LABELS unit)
imsmc_add_test(NAME laws_property_tests
  SOURCES sector_properties_test.cc paper2_properties_test.cc sector_generated_properties_test.cc
          paper2_reaching_test.cc
  LABELS property)
