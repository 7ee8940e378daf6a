# Proof kernel, obligations and the deployed-gains glue: every test here is a `proof` test, in
# one executable of examples and regressions and one of properties, each compiled as one unity
# translation unit (docs/building.md).
imsmc_add_test(NAME proofs_unit_tests
  SOURCES kernel_test.cc obligations_test.cc deployed_test.cc matrix_exp_test.cc
  LIBS imsmc_proofs
  LABELS proof unit
  UNITY)
imsmc_add_test(NAME proofs_property_tests
  SOURCES kernel_property_test.cc obligations_property_test.cc certificate_soundness_property_test.cc
          active_decrease_property_test.cc
  LIBS imsmc_oracle imsmc_proofs
  LABELS proof property
  UNITY)
