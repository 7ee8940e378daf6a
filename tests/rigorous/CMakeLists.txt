# Rigorous enclosures of the deployed laws (docs/rigorous.md): containment of independent
# 100-digit MPFR values and the width bound on generated inputs (property), through the real
# binary with hostile requests (unit); proved verdicts of traces (check --rigorous). Every test
# of this folder is one executable, `rigorous_tests`, compiled as one translation unit (GROUP,
# docs/building.md); each call labels its own tests.
imsmc_add_test(NAME rigorous_property_tests GROUP rigorous_tests
  SOURCES enclosure_property_test.cc laws_at_100_digits.cc
  LABELS property)
imsmc_add_test(NAME rigorous_cli_tests GROUP rigorous_tests
  SOURCES enclosure_cli_test.cc laws_at_100_digits.cc
  LABELS unit)
imsmc_add_test(NAME rigorous_proof_tests GROUP rigorous_tests
  SOURCES proof_test.cc
  LABELS unit)
# `imsmc check --rigorous` through the real binary (docs/rigorous.md, "Proved verdicts: check
# --rigorous"): clean simulated traces of every core proved, one corrupted cell proved wrong.
imsmc_add_test(NAME rigorous_check_tests GROUP rigorous_tests
  SOURCES check_rigorous_test.cc
  LABELS unit)
# diff --rigorous and the budget campaign (docs/rigorous.md): in process (the enclosures' gains,
# moved outputs, shrunk budgets, injected faults) and through the real binary.
imsmc_add_test(NAME diff_rigorous_tests GROUP rigorous_tests
  SOURCES diff_rigorous_test.cc
  LABELS differential PRIVATE_ORACLE)
imsmc_add_test(NAME diff_rigorous_cli_tests GROUP rigorous_tests
  SOURCES diff_rigorous_cli_test.cc
  LABELS differential)
# The budget campaign at its target, 10^6 cases per core and scalar (docs/rigorous.md, "The
# budget campaign": about 13 CPU-minutes), exit 0 only when every error is within its budget.
add_test(NAME diff_budget_campaign.full
  COMMAND imsmc diff --rigorous --budgets --cases 1000000 --seed 1 --threads 2)
set_tests_properties(diff_budget_campaign.full PROPERTIES LABELS "differential;slow" TIMEOUT 14400)
