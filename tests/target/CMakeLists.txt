# Target-in-the-loop tests (label `target`, docs/target.md): the production cores built for the
# Cortex-M4 (float) and Cortex-M7 (double), run under qemu-system-arm with -icount, their traces
# judged by `imsmc check` (the motor model by pil_motor_check), every fault injection caught.
add_executable(pil_motor_check ${PROJECT_SOURCE_DIR}/pil/host/pil_motor_check.cc)
target_link_libraries(pil_motor_check PRIVATE imsmc_oracle)
imsmc_project_warnings(pil_motor_check)

set(_pil ${PROJECT_SOURCE_DIR}/scripts/pil)
add_test(NAME target.pil_all_cores
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_pil_report.sh ${_pil} ${CMAKE_CURRENT_BINARY_DIR}/pil
          $<TARGET_FILE:imsmc> $<TARGET_FILE:pil_motor_check>)
add_test(NAME target.pil_refuses_foreign_output
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pil_output_rules.sh ${_pil} ${CMAKE_CURRENT_BINARY_DIR}/pil-out-rules
          $<TARGET_FILE:imsmc> $<TARGET_FILE:pil_motor_check>)
set_tests_properties(target.pil_all_cores PROPERTIES LABELS target TIMEOUT 600)
set_tests_properties(target.pil_refuses_foreign_output PROPERTIES LABELS target TIMEOUT 60)

# The example firmware projects, built against the installed package and judged.
add_test(NAME target.examples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/examples
          $<TARGET_FILE:imsmc> ${PROJECT_SOURCE_DIR})
set_tests_properties(target.examples PROPERTIES LABELS target TIMEOUT 300)
