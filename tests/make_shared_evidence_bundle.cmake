# The evidence bundle the EvidenceReport tests share (tests/oracle/CMakeLists.txt): written
# afresh by `imsmc evidence --cases 300 --seed 5`, the run evidence_report_test.cc makes for
# itself when it is run without it.
#   cmake -DIMSMC=path/to/imsmc -DBUNDLE=dir/b -P make_report_bundle.cmake
get_filename_component(parent "${BUNDLE}" DIRECTORY)
file(REMOVE_RECURSE "${parent}")
file(MAKE_DIRECTORY "${parent}")
execute_process(COMMAND "${IMSMC}" evidence --out "${BUNDLE}" --cases 300 --seed 5 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "imsmc evidence exited with ${rc}")
endif()
