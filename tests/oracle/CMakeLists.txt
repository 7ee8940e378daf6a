# Every test of this folder is one executable, `oracle_tests`, compiled as one translation unit
# (GROUP, docs/building.md); each call below labels its own tests.
imsmc_add_test(NAME oracle_engine_tests GROUP oracle_tests
  SOURCES diff_engine_test.cc trace_csv_test.cc
  LABELS unit)

# Deployment gains generated at build time by the tool itself (imsmc design --emit-header /
# --emit-gains), then compiled into the test: what firmware would embed is what is tested.
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_generated_headers)
foreach(spec paper1-discrete paper1-continuous-certified paper2-block-control)
  foreach(scalar double float)
    string(REPLACE "-" "_" id "${spec}_${scalar}")
    set(hdr ${_gen}/${id}_gains.hpp)
    add_custom_command(OUTPUT ${hdr} ${_gen}/${id}_gains.json
      COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
      COMMAND $<TARGET_FILE:imsmc> design ${PROJECT_SOURCE_DIR}/oracle/specs/${spec}.json
              --scalar ${scalar} --emit-header ${hdr} --emit-gains ${_gen}/${id}_gains.json > ${_gen}/${id}_design.json
      DEPENDS imsmc ${PROJECT_SOURCE_DIR}/oracle/specs/${spec}.json
      COMMENT "imsmc design ${spec} --scalar ${scalar} --emit-header")
    list(APPEND _generated_headers ${hdr})
  endforeach()
endforeach()
# Two headers of one spec in one translation unit, each in its own namespace.
foreach(pair "double;gains_a" "float;gains_b::inner")
  list(GET pair 0 scalar)
  list(GET pair 1 ns)
  set(hdr ${_gen}/paper1_discrete_${scalar}_namespaced_gains.hpp)
  add_custom_command(OUTPUT ${hdr}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
    COMMAND $<TARGET_FILE:imsmc> design ${PROJECT_SOURCE_DIR}/oracle/specs/paper1-discrete.json
            --scalar ${scalar} --emit-header ${hdr} --header-namespace ${ns} > ${_gen}/namespaced_${scalar}_design.json
    DEPENDS imsmc ${PROJECT_SOURCE_DIR}/oracle/specs/paper1-discrete.json
    COMMENT "imsmc design paper1-discrete --scalar ${scalar} --header-namespace ${ns}")
  list(APPEND _generated_headers ${hdr})
endforeach()
add_custom_target(generated_gains DEPENDS ${_generated_headers})
imsmc_add_test(NAME deployment_tests GROUP oracle_tests SOURCES deployment_test.cc LABELS unit)
imsmc_add_test(NAME deploy_tests GROUP oracle_tests SOURCES deploy_test.cc LABELS unit)
add_dependencies(oracle_tests generated_gains)
target_include_directories(oracle_tests PRIVATE ${_gen})
target_compile_definitions(oracle_tests PRIVATE IMSMC_GENERATED_DIR="${_gen}")

imsmc_add_test(NAME diff_campaign_tests GROUP oracle_tests SOURCES diff_pr_sector_test.cc LABELS differential PRIVATE_ORACLE)
imsmc_add_test(NAME check_tests GROUP oracle_tests SOURCES check_test.cc LABELS differential)
imsmc_add_test(NAME check_hysteresis_tests GROUP oracle_tests SOURCES check_hysteresis_test.cc LABELS differential)
# The evidence bundle through `imsmc evidence`: its contents, coverage and PIL sections and the
# report (the EvidenceReport and Evidence.Verify tests read the shared bundle).
imsmc_add_test(NAME evidence_tests GROUP oracle_tests
  SOURCES evidence_test.cc evidence_coverage_test.cc evidence_pil_test.cc evidence_report_test.cc
  LABELS unit
  PRIVATE_ORACLE SHARED_EVIDENCE_BUNDLE)
# report.html rendered in headless Chromium (/usr/bin/chromium, scripts/install-deps).
imsmc_add_test(NAME evidence_render_tests GROUP oracle_tests SOURCES evidence_render_test.cc LABELS unit TIMEOUT 120
               SHARED_EVIDENCE_BUNDLE)
imsmc_add_test(NAME diff_paper2_tests GROUP oracle_tests SOURCES diff_paper2_test.cc LABELS differential)
imsmc_add_test(NAME diff_closed_loop_tests GROUP oracle_tests SOURCES diff_closed_loop_test.cc LABELS differential PRIVATE_ORACLE)
imsmc_add_test(NAME prove_tests GROUP oracle_tests SOURCES prove_test.cc LABELS proof)
imsmc_add_test(NAME prove_gains_tests GROUP oracle_tests SOURCES prove_gains_test.cc LABELS proof)
imsmc_add_test(NAME prove_gains_property_tests GROUP oracle_tests SOURCES prove_gains_property_test.cc LABELS proof property)
imsmc_add_test(NAME check_paper2_tests GROUP oracle_tests SOURCES check_paper2_test.cc LABELS differential)
imsmc_add_test(NAME check_parts_tests GROUP oracle_tests SOURCES check_parts_test.cc LABELS differential)
imsmc_add_test(NAME diff_closed_loop_paper2_tests GROUP oracle_tests SOURCES diff_closed_loop_paper2_test.cc LABELS differential)
imsmc_add_test(NAME check_memory_tests GROUP oracle_tests SOURCES check_memory_test.cc LABELS slow)
imsmc_add_test(NAME diff_cli_tests GROUP oracle_tests SOURCES diff_cli_test.cc LABELS differential)
