# The papers' scenarios: closed-loop properties and the `imsmc simulate` CLI.
imsmc_add_test(NAME scenario_property_tests SOURCES scenario_properties_test.cc LABELS property)
imsmc_add_test(NAME scenario_cli_tests SOURCES simulate_cli_test.cc LABELS unit)
imsmc_add_test(NAME scenario_extension_tests SOURCES scenario_extensions_test.cc LABELS property)
