# Motor models, discretisations, integrators and event location.
imsmc_add_test(NAME models_tests
  SOURCES reference_vectors_test.cc paper2_test.cc paper1_test.cc integrate_events_test.cc
  LABELS unit)
