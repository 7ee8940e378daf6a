# Docs as tests: every ```sh block of README.md and docs/*.md runs (run_doc_blocks.sh, one CTest
# test per document, e.g. docs.README_md), the runner is checked on a fixture, and the name
# lists of the help equal those of docs/cli.md.
set(_runner ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_blocks.sh)
file(GLOB _docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(doc IN LISTS _docs)
  get_filename_component(doc_name ${doc} NAME)
  string(MAKE_C_IDENTIFIER "${doc_name}" test_id)
  add_test(NAME docs.${test_id} COMMAND ${_runner} ${doc} $<TARGET_FILE:imsmc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.${test_id} PROPERTIES LABELS unit TIMEOUT 900
                       ENVIRONMENT "IMSMC_DOC_CASES=64;IMSMC_DOC_TIMEOUT=600")
endforeach()
# docs/benchmarks.md runs build/release/bench/imsmc_bench, absent from builds without benchmarks
# (the asan-ubsan preset).
if(NOT IMSMC_BUILD_BENCH AND TEST docs.benchmarks_md)
  set_tests_properties(docs.benchmarks_md PROPERTIES DISABLED TRUE)
endif()

add_test(NAME docs.runner_selftest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runner_selftest.sh $<TARGET_FILE:imsmc> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.runner_selftest PROPERTIES LABELS unit TIMEOUT 60)

imsmc_add_test(NAME docs_tests SOURCES help_lists_test.cc LABELS unit)
