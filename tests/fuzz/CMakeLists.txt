# Fuzz harnesses, one per input parser (docs/testing.md, "Fuzzing").
#  - IMSMC_BUILD_FUZZ (the `fuzz` preset, clang 19): libFuzzer binaries fuzz_<target>, run by
#    scripts/fuzz.
#  - the default test build: the same sources with replay_main.cc, one CTest test per target
#    that feeds every file of corpus/<target>/ to the harness (label unit), so committed
#    reproducers stay fixed. findings/<target>/ holds reproducers of open findings (not replayed).
set(IMSMC_FUZZ_TARGETS spec number trace eval_line certificate diff_summary)

if(IMSMC_BUILD_FUZZ)
  # The parsers alone, instrumented: the sanitized clang build of the whole reference takes
  # hours on a busy 2-core machine, the parsers minutes. `eval_line` needs every op (the full
  # imsmc_oracle); the other targets link only this library, and `spec` stops at read_spec
  # (the design of a valid spec is fuzzed through the eval op "design").
  add_library(imsmc_fuzz_parsers STATIC
    ${PROJECT_SOURCE_DIR}/reference/src/numeric_io.cc
    ${PROJECT_SOURCE_DIR}/reference/src/validate.cc
    ${PROJECT_SOURCE_DIR}/oracle/src/json_io.cc
    ${PROJECT_SOURCE_DIR}/oracle/src/contract.cc
    ${PROJECT_SOURCE_DIR}/oracle/src/spec_io.cc
    ${PROJECT_SOURCE_DIR}/oracle/src/trace_csv.cc
    ${PROJECT_SOURCE_DIR}/oracle/src/diff.cc
    ${PROJECT_SOURCE_DIR}/proofs/src/certificate_json.cc
    ${PROJECT_SOURCE_DIR}/proofs/src/kernel.cc
    ${PROJECT_SOURCE_DIR}/proofs/src/rational.cc)
  target_include_directories(imsmc_fuzz_parsers PUBLIC
    ${PROJECT_SOURCE_DIR}/reference/include ${PROJECT_SOURCE_DIR}/oracle/include
    ${PROJECT_SOURCE_DIR}/proofs/include)
  target_link_libraries(imsmc_fuzz_parsers PUBLIC imsmc_production Eigen3::Eigen Boost::headers
                        PkgConfig::MPFR PkgConfig::GMP quadmath nlohmann_json::nlohmann_json Threads::Threads)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_include_directories(imsmc_fuzz_parsers SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/quadmath-include)
  endif()
  target_compile_definitions(imsmc_fuzz_parsers PUBLIC IMSMC_FUZZ_PARSERS_ONLY)
  foreach(target IN LISTS IMSMC_FUZZ_TARGETS)
    add_executable(fuzz_${target} fuzz_${target}.cc)
    if(target STREQUAL "eval_line")
      target_link_libraries(fuzz_${target} PRIVATE imsmc_oracle)
    else()
      target_link_libraries(fuzz_${target} PRIVATE imsmc_fuzz_parsers)
    endif()
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    imsmc_project_warnings(fuzz_${target})
  endforeach()
endif()

if(IMSMC_BUILD_TESTS)
  foreach(target IN LISTS IMSMC_FUZZ_TARGETS)
    add_executable(fuzz_replay_${target} fuzz_${target}.cc replay_main.cc)
    target_link_libraries(fuzz_replay_${target} PRIVATE imsmc_oracle)
    imsmc_project_warnings(fuzz_replay_${target})
    add_test(NAME fuzz_replay.${target}
             COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS unit TIMEOUT 120)
  endforeach()

  # The seeded mutation campaign through the real binary (scripts/mutation-campaign).
  add_test(NAME mutation_campaign.small
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutation-campaign --runs 300 --seed 20261217 --jobs 2
                   --imsmc $<TARGET_FILE:imsmc>)
  set_tests_properties(mutation_campaign.small PROPERTIES LABELS unit TIMEOUT 300)
  if(IMSMC_SLOW_TESTS)
    add_test(NAME mutation_campaign.full
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutation-campaign --runs 100000 --seed 20261217 --jobs 2
                     --imsmc $<TARGET_FILE:imsmc>)
    set_tests_properties(mutation_campaign.full PROPERTIES LABELS slow TIMEOUT 36000)
  endif()
endif()
