# Rigorous enclosures of the deployed laws (docs/rigorous.md): containment of independent
# 100-digit MPFR values and the width bound on generated inputs (property), through the real
# binary with hostile requests (unit); proved verdicts of traces (check --rigorous).
imsmc_add_test(NAME rigorous_property_tests
  SOURCES enclosure_property_test.cc laws_at_100_digits.cc
  LABELS property)
imsmc_add_test(NAME rigorous_cli_tests
  SOURCES enclosure_cli_test.cc laws_at_100_digits.cc
  LABELS unit)
imsmc_add_test(NAME rigorous_proof_tests
  SOURCES proof_test.cc
  LABELS unit)
# `imsmc check --rigorous` through the real binary (docs/rigorous.md, "Proved verdicts: check
# --rigorous"): clean simulated traces of every core proved, one corrupted cell proved wrong.
imsmc_add_test(NAME rigorous_check_tests
  SOURCES check_rigorous_test.cc
  LABELS unit)
