# Laws and observers of both papers: reference vectors, examples, properties.
# Every test of this folder is one executable, `laws_tests`, compiled as one translation unit
# (GROUP, docs/building.md); each call labels its own tests.
imsmc_add_test(NAME laws_unit_tests GROUP laws_tests
  SOURCES sector_laws_vectors_test.cc paper2_vectors_test.cc ops_laws_test.cc precision_test.cc
          observer_true_plant_test.cc
  LABELS unit)
imsmc_add_test(NAME laws_property_tests GROUP laws_tests
  SOURCES sector_properties_test.cc paper2_properties_test.cc sector_generated_properties_test.cc
          paper2_reaching_test.cc
  LABELS property)
# The general PR-sliding sector [P1 (11)-(24)]: closed form, errors, CLI (unit); the split's
# identities and the Riccati special case on generated inputs (property).
imsmc_add_test(NAME general_sector_tests GROUP laws_tests SOURCES general_sector_test.cc LABELS unit)
imsmc_add_test(NAME general_sector_property_tests GROUP laws_tests SOURCES general_sector_properties_test.cc LABELS property)
# Paper 1 sec. 5.1: the discrete sector against the continuous one as Ts -> 0 (containment and
# rate), on the paper's design, a sequence of Ts and generated designs.
imsmc_add_test(NAME sector_sampling_tests GROUP laws_tests SOURCES sector_sampling_test.cc LABELS property)
# The production hysteresis of both PR-sector cores against the reference laws as the model
# (stateful RapidCheck); it needs the oracle's deployment, so it lives with the laws.
imsmc_add_test(NAME production_hysteresis_stateful_tests GROUP laws_tests SOURCES hysteresis_stateful_test.cc
               LABELS property)
