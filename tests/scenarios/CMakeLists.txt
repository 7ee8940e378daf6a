# The papers' scenarios: closed-loop properties and the `imsmc simulate` CLI, one executable,
# `scenario_tests`, compiled as one translation unit (GROUP, docs/building.md); each call labels
# its own tests.
imsmc_add_test(NAME scenario_property_tests GROUP scenario_tests SOURCES scenario_properties_test.cc LABELS property)
imsmc_add_test(NAME scenario_extension_tests GROUP scenario_tests SOURCES scenario_extensions_test.cc LABELS property)
imsmc_add_test(NAME scenario_field_weakening_tests GROUP scenario_tests SOURCES field_weakening_scenario_test.cc LABELS property)
# `imsmc simulate` through the binary and the simulate -> check round trip on shortened scenarios.
imsmc_add_test(NAME scenario_unit_tests GROUP scenario_tests
  SOURCES simulate_cli_test.cc simulate_check_roundtrip_test.cc LABELS unit)
# The evidence bundle's production-against-reference overlays, read from the shared bundle.
imsmc_add_test(NAME overlay_evidence_tests GROUP scenario_tests SOURCES overlay_evidence_test.cc LABELS unit
               SHARED_EVIDENCE_BUNDLE)
# The round trip at full length, under `slow`.
imsmc_add_test(NAME scenario_check_roundtrip_slow_tests GROUP scenario_tests
               SOURCES simulate_check_roundtrip_slow_test.cc LABELS slow)
