# Proof kernel and obligations. Labels: every test here is a `proof` test, plus `unit`
# (examples) or `property` (RapidCheck).
imsmc_add_test(NAME proofs_kernel_tests
  SOURCES kernel_test.cc
  LIBS imsmc_proofs
  LABELS proof unit)
imsmc_add_test(NAME proofs_kernel_property_tests
  SOURCES kernel_property_test.cc
  LIBS imsmc_proofs
  LABELS proof property)
imsmc_add_test(NAME proofs_obligation_tests
  SOURCES obligations_test.cc
  LIBS imsmc_proofs
  LABELS proof unit)
imsmc_add_test(NAME proofs_obligation_property_tests
  SOURCES obligations_property_test.cc
  LIBS imsmc_proofs
  LABELS proof property)
imsmc_add_test(NAME proofs_deployed_tests
  SOURCES deployed_test.cc
  LIBS imsmc_proofs
  LABELS proof unit)
imsmc_add_test(NAME proofs_certificate_soundness_tests
  SOURCES certificate_soundness_property_test.cc
  LIBS imsmc_oracle imsmc_proofs
  LABELS proof property)
imsmc_add_test(NAME proofs_matrix_exp_tests
  SOURCES matrix_exp_test.cc
  LIBS imsmc_proofs
  LABELS proof unit)
imsmc_add_test(NAME proofs_active_decrease_property_tests
  SOURCES active_decrease_property_test.cc
  LIBS imsmc_proofs
  LABELS proof property)
