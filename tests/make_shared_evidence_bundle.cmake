# The evidence bundle that the tests registered with SHARED_EVIDENCE_BUNDLE read (the fixture
# test evidence.shared_bundle, tests/CMakeLists.txt): written afresh by
# `imsmc evidence --cases 300 --seed 5`, the run tests/support/shared_evidence_bundle.cc makes
# for a test process started without it.
#   cmake -DIMSMC=path/to/imsmc -DBUNDLE=dir/b -P make_shared_evidence_bundle.cmake
get_filename_component(parent "${BUNDLE}" DIRECTORY)
file(REMOVE_RECURSE "${parent}")
file(MAKE_DIRECTORY "${parent}")
execute_process(COMMAND "${IMSMC}" evidence --out "${BUNDLE}" --cases 300 --seed 5 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "imsmc evidence exited with ${rc}")
endif()
