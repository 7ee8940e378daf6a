# The evidence bundle that the tests registered with SHARED_EVIDENCE_BUNDLE read (the fixture
# test evidence.shared_bundle, tests/CMakeLists.txt, which also gives CASES and SEED): written
# afresh by `imsmc evidence --cases CASES --seed SEED`.
#   cmake -DIMSMC=path/to/imsmc -DBUNDLE=dir/b -DCASES=300 -DSEED=5 -P make_shared_evidence_bundle.cmake
get_filename_component(parent "${BUNDLE}" DIRECTORY)
file(REMOVE_RECURSE "${parent}")
file(MAKE_DIRECTORY "${parent}")
execute_process(COMMAND "${IMSMC}" evidence --out "${BUNDLE}" --cases ${CASES} --seed ${SEED} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "imsmc evidence exited with ${rc}")
endif()
