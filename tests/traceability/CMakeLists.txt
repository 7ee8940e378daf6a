# Requirements and traceability (docs/requirements.json, docs/tool-qualification.md): the link
# checker of the requirements (CTest names of this build, declared symbols, obligations of the
# shipped specs' certificates, diff cores) with its self-test, and `imsmc evidence --junit`: one
# executable, `traceability_tests`, compiled as one translation unit (GROUP, docs/building.md).
imsmc_add_test(NAME traceability_tests GROUP traceability_tests
  SOURCES requirements_check.cc traceability_test.cc
  LABELS unit)
target_compile_definitions(traceability_tests PRIVATE
  IMSMC_CTEST_COMMAND="${CMAKE_CTEST_COMMAND}"
  IMSMC_BINARY_DIR="${PROJECT_BINARY_DIR}")
imsmc_uses_std_regex(traceability_tests)  # requirements_check.cc
imsmc_add_test(NAME evidence_junit_tests GROUP traceability_tests
  SOURCES evidence_junit_test.cc
  LABELS unit)
