# The papers' scenarios: closed-loop properties and the `imsmc simulate` CLI.
imsmc_add_test(NAME scenario_property_tests SOURCES scenario_properties_test.cc LABELS property)
imsmc_add_test(NAME scenario_cli_tests SOURCES simulate_cli_test.cc LABELS unit)
imsmc_add_test(NAME scenario_extension_tests SOURCES scenario_extensions_test.cc LABELS property)
# simulate -> check round trip: shortened scenarios by default, full length under `slow`.
imsmc_add_test(NAME scenario_check_roundtrip_tests SOURCES simulate_check_roundtrip_test.cc LABELS unit)
imsmc_add_test(NAME scenario_check_roundtrip_slow_tests SOURCES simulate_check_roundtrip_test.cc LABELS slow)
target_compile_definitions(scenario_check_roundtrip_slow_tests PRIVATE IMSMC_ROUNDTRIP_FULL_LENGTH)
imsmc_add_test(NAME scenario_field_weakening_tests SOURCES field_weakening_scenario_test.cc LABELS property)
# The evidence bundle's production-against-reference overlays, through `imsmc evidence`.
imsmc_add_test(NAME scenario_overlay_tests SOURCES overlay_evidence_test.cc LABELS unit)
