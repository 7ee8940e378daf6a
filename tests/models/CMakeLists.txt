# Motor models, discretisations, integrators and event location.
# Every test of this folder is one executable, `models_tests`, compiled as one translation unit
# (GROUP, docs/building.md); each call labels its own tests.
imsmc_add_test(NAME models_tests GROUP models_tests
  SOURCES reference_vectors_test.cc paper2_test.cc paper1_test.cc integrate_events_test.cc
  LABELS unit)
# Field weakening [P1 field weakening]: closed forms, faults, CLI (unit); shape and
# production-vs-reference budget (property).
imsmc_add_test(NAME field_weakening_tests GROUP models_tests SOURCES field_weakening_test.cc LABELS unit)
imsmc_add_test(NAME field_weakening_property_tests GROUP models_tests SOURCES field_weakening_properties_test.cc LABELS property)
