# Fuzz harnesses, one per input parser (docs/testing.md, "Fuzzing").
#  - IMSMC_BUILD_FUZZ (the `fuzz` preset, clang 19): libFuzzer binaries fuzz_<target>, run by
#    scripts/fuzz.
#  - the default test build: the same sources with replay_main.cc in one executable
#    fuzz_replay, one CTest test per target that feeds every file of corpus/<target>/ to the
#    harness (label unit), so committed reproducers stay fixed. findings/<target>/ holds reproducers of open findings (not replayed).
set(IMSMC_FUZZ_TARGETS spec number trace eval_line certificate diff_summary junit)

if(IMSMC_BUILD_FUZZ)
  # The parsers alone, instrumented: the sanitized clang build of the whole reference takes
  # hours on a busy 2-core machine, the parsers minutes. `eval_line` needs every op (the full
  # imsmc_oracle); the other targets link only the object libraries of their own parsers, and
  # `spec` stops at read_spec (the design of a valid spec is fuzzed through the eval op "design").
  function(imsmc_fuzz_objects name)
    list(TRANSFORM ARGN PREPEND ${PROJECT_SOURCE_DIR}/)
    add_library(imsmc_fuzz_${name} OBJECT ${ARGN})
    target_include_directories(imsmc_fuzz_${name} PUBLIC
      ${PROJECT_SOURCE_DIR}/reference/include ${PROJECT_SOURCE_DIR}/oracle/include
      ${PROJECT_SOURCE_DIR}/proofs/include)
    target_link_libraries(imsmc_fuzz_${name} PUBLIC imsmc_production Eigen3::Eigen Boost::headers
                          PkgConfig::MPFR PkgConfig::GMP quadmath nlohmann_json::nlohmann_json Threads::Threads)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      target_include_directories(imsmc_fuzz_${name} SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/quadmath-include)
    endif()
    target_compile_definitions(imsmc_fuzz_${name} PUBLIC IMSMC_FUZZ_PARSERS_ONLY)
  endfunction()
  imsmc_fuzz_objects(numbers reference/src/numeric_io.cc)
  imsmc_fuzz_objects(json oracle/src/io/json_io.cc oracle/src/io/contract.cc oracle/src/io/text.cc)
  imsmc_fuzz_objects(specs oracle/src/io/spec_io.cc reference/src/validate.cc)
  imsmc_fuzz_objects(traces oracle/src/io/trace_csv.cc)
  imsmc_fuzz_objects(summaries oracle/src/diff/diff.cc oracle/src/diff/diff_summary.cc oracle/src/io/version_info.cc)
  target_compile_definitions(imsmc_fuzz_summaries PRIVATE IMSMC_VERSION_STRING="${PROJECT_VERSION}")  # tool_version()
  imsmc_fuzz_objects(certificates proofs/src/certificate_json.cc proofs/src/certificate_recheck.cc
                     proofs/src/obligations_paper1.cc proofs/src/obligations_paper2.cc
                     proofs/src/matrix_exp.cc proofs/src/kernel.cc proofs/src/rational.cc
                     proofs/src/obligations.cc proofs/src/obligations_discrete_active.cc proofs/src/search.cc
                     proofs/src/obligations_deployed.cc proofs/src/deployed_gains_json.cc)
  imsmc_fuzz_objects(junits oracle/src/evidence/junit_reader.cc oracle/src/io/sha256.cc)
  target_link_libraries(imsmc_fuzz_junits PUBLIC OpenSSL::Crypto)
  set(fuzz_objects_junit numbers json junits)
  set(fuzz_objects_number numbers json)
  set(fuzz_objects_trace numbers json traces)
  set(fuzz_objects_spec numbers json specs)
  set(fuzz_objects_diff_summary numbers json summaries)
  set(fuzz_objects_certificate numbers json certificates)
  foreach(target IN LISTS IMSMC_FUZZ_TARGETS)
    add_executable(fuzz_${target} fuzz_${target}.cc)
    if(target STREQUAL "eval_line")
      target_link_libraries(fuzz_${target} PRIVATE imsmc_oracle)
    else()
      foreach(objects IN LISTS fuzz_objects_${target})
        target_link_libraries(fuzz_${target} PRIVATE imsmc_fuzz_${objects})
      endforeach()
    endif()
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    imsmc_project_warnings(fuzz_${target})
  endforeach()
endif()

if(IMSMC_BUILD_TESTS)
  # The corpus replayer: every harness in one executable (IMSMC_FUZZ_REPLAY; one translation
  # unit, docs/building.md), `fuzz_replay TARGET DIR|FILE...`.
  add_executable(fuzz_replay replay_main.cc)
  target_compile_definitions(fuzz_replay PRIVATE IMSMC_FUZZ_REPLAY)
  target_link_libraries(fuzz_replay PRIVATE imsmc_oracle)
  imsmc_project_warnings(fuzz_replay)
  imsmc_test_driver_options(fuzz_replay)
  foreach(target IN LISTS IMSMC_FUZZ_TARGETS)
    target_sources(fuzz_replay PRIVATE fuzz_${target}.cc)
    add_test(NAME fuzz_replay.${target}
             COMMAND fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS unit TIMEOUT 120)
  endforeach()
  imsmc_unity_by_folder(fuzz_replay)

  # The seeded mutation campaign through the real binary (scripts/mutation-campaign runs the
  # driver; a run costs about as much as one imsmc process).
  add_executable(mutation_campaign mutation_campaign.cc ${PROJECT_SOURCE_DIR}/tests/support/run_command.cc)
  target_include_directories(mutation_campaign PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(mutation_campaign PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(mutation_campaign PRIVATE IMSMC_EXE="$<TARGET_FILE:imsmc>")
  imsmc_project_warnings(mutation_campaign)
  imsmc_uses_std_regex(mutation_campaign)  # its own std::regex and CLI11 validators
  imsmc_test_driver_options(mutation_campaign)
  set(campaign_args --imsmc $<TARGET_FILE:imsmc> --driver $<TARGET_FILE:mutation_campaign>
                    --seed 20261217 --jobs 2 --out ${CMAKE_CURRENT_BINARY_DIR}/mutation-campaign)
  add_test(NAME mutation_campaign.small
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutation-campaign --runs 1000 ${campaign_args})
  set_tests_properties(mutation_campaign.small PROPERTIES LABELS unit TIMEOUT 900)
  add_test(NAME mutation_campaign.selftest
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_selftest.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mutation_campaign>)
  set_tests_properties(mutation_campaign.selftest PROPERTIES LABELS unit TIMEOUT 120)
  if(IMSMC_SLOW_TESTS)
    add_test(NAME mutation_campaign.full
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutation-campaign --runs 100000 ${campaign_args})
    set_tests_properties(mutation_campaign.full PROPERTIES LABELS slow TIMEOUT 36000)
  endif()
endif()
