# Test registration: imsmc_add_test (docs/building.md, docs/testing.md).

# The optimisation of the tests' own code (docs/building.md). The libraries a test drives are
# built at the build type's level (-O3 in Release; the reference at IMSMC_REFERENCE_OPTIMIZATION,
# reference/CMakeLists.txt); the test drivers of the reference, proofs and
# oracle (everything but PRODUCTION tests, which compile the header-only cores they test and stay
# at the build type's level) at -O1, which costs g++ about a third less. No optimisation level
# reorders or contracts floating-point operations without -ffast-math (and x86-64's baseline has
# no FMA to contract into), so a driver computes the same values at -O1 as at -O3.
# Empty: the build type's level for every test (the default outside Release).
imsmc_optimization_option(IMSMC_TEST_OPTIMIZATION "Optimisation flag of the non-production test drivers ('' = the build type's)")

# imsmc_test_driver_options(target): IMSMC_TEST_OPTIMIZATION on target (after the build type's
# flags, so it is the one in force).
function(imsmc_test_driver_options target)
  if(IMSMC_TEST_OPTIMIZATION)
    target_compile_options(${target} PRIVATE ${IMSMC_TEST_OPTIMIZATION})
  endif()
endfunction()

# imsmc_add_test(NAME name SOURCES a.cc [b.cc] [LIBS ...] LABELS unit|property|... [TIMEOUT s]
#                [GROUP executable] [PRIVATE_ORACLE] [PRODUCTION] [UNITY] [SHARED_EVIDENCE_BUNDLE]
#                [PROPERTY_LABELS label...])
# Every GoogleTest case of SOURCES becomes a CTest test carrying LABELS and TIMEOUT.
# Without GROUP, one executable `name` per call. With GROUP, the sources join the executable
# `GROUP`, shared by every call naming it and compiled as one translation unit per folder (the
# heavy headers parsed, and the templates the files share instantiated, once instead of once
# per file: docs/building.md); each call still labels only its own tests, those its
# sources define (TEST, TEST_F, TEST_P, TYPED_TEST, RC_GTEST_PROP, RC_GTEST_FIXTURE_PROP).
# The executable links the test support's oracle half `test_support` (the imsmc binary, the
# project libraries), or with PRODUCTION its core half `imsmc_test_core` and imsmc::production
# only (tests/support/test_core.cmake); the calls of one group must agree on PRODUCTION.
# PRIVATE_ORACLE adds oracle/src to the include path, for the oracle's test-only hooks.
# PROPERTY_LABELS: the RapidCheck suites named *Prop carry these labels instead of LABELS.
# UNITY compiles an ungrouped executable's sources as one translation unit.
# SHARED_EVIDENCE_BUNDLE: the tests run after the fixture test evidence.shared_bundle and find
# its bundle in IMSMC_SHARED_EVIDENCE_BUNDLE (tests/support/shared_evidence_bundle.hpp).
function(imsmc_add_test)
  cmake_parse_arguments(T "PRIVATE_ORACLE;PRODUCTION;UNITY;SHARED_EVIDENCE_BUNDLE" "NAME;TIMEOUT;GROUP" "SOURCES;LIBS;LABELS;PROPERTY_LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(production_only OFF)
  if(T_PRODUCTION)
    set(production_only ON)
  endif()
  if(T_GROUP)
    set(target ${T_GROUP})
    if(NOT TARGET ${target})
      _imsmc_test_executable(${target} ${production_only})
      # After the folder's last call has added its sources and its tests' patterns.
      cmake_language(EVAL CODE "cmake_language(DEFER CALL imsmc_unity_by_folder [[${target}]])")
      cmake_language(EVAL CODE "cmake_language(DEFER CALL _imsmc_group_all_registered [[${target}]])")
    endif()
    get_target_property(group_production_only ${target} IMSMC_PRODUCTION_ONLY)
    if(NOT group_production_only STREQUAL production_only)
      message(FATAL_ERROR "imsmc_add_test(${T_NAME}): the tests of GROUP ${target} must all or none be PRODUCTION")
    endif()
    target_sources(${target} PRIVATE ${T_SOURCES})
    _imsmc_suite_filters(${T_SOURCES})  # sets plain_filter and prop_filter
    set_property(TARGET ${target} APPEND PROPERTY IMSMC_GROUP_PATTERNS ${plain_filter} ${prop_filter})
  else()
    set(target ${T_NAME})
    _imsmc_test_executable(${target} ${production_only})
    target_sources(${target} PRIVATE ${T_SOURCES})
    if(T_UNITY)
      imsmc_unity_by_folder(${target})
    endif()
    set(plain_filter "-*Prop.*")
    set(prop_filter "*Prop.*")
  endif()
  if(T_LIBS)
    target_link_libraries(${target} PRIVATE ${T_LIBS})
  endif()
  if(T_PRIVATE_ORACLE)  # the oracle's non-installed test hooks (oracle/src/diff/fault_injection.hpp)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/oracle/src)
  endif()
  if(T_PROPERTY_LABELS)
    _imsmc_discover_labelled(${target} ${T_NAME}_TESTS "${plain_filter}" "${T_LABELS}")
    _imsmc_discover_labelled(${target} ${T_NAME}_PROP_TESTS "${prop_filter}" "${T_PROPERTY_LABELS}")
  elseif(T_GROUP)
    set(all_filter "${plain_filter}")
    if(prop_filter)
      string(JOIN ":" all_filter ${plain_filter} ${prop_filter})
    endif()
    _imsmc_discover_labelled(${target} ${T_NAME}_TESTS "${all_filter}" "${T_LABELS}")
  else()
    _imsmc_discover_labelled(${target} ${T_NAME}_TESTS "" "${T_LABELS}")
  endif()
endfunction()

# The test executable `target` with no sources yet: its support library and warnings.
function(_imsmc_test_executable target production_only)
  add_executable(${target})
  set_target_properties(${target} PROPERTIES IMSMC_PRODUCTION_ONLY ${production_only})
  if(production_only)
    target_link_libraries(${target} PRIVATE imsmc_test_core imsmc_production)
    imsmc_reuse_precompiled_headers(${target} imsmc_test_core)
  else()
    target_link_libraries(${target} PRIVATE test_support)
    imsmc_reuse_precompiled_headers(${target} test_support)
    imsmc_test_driver_options(${target})
  endif()
  imsmc_project_warnings(${target})
endfunction()

# The GoogleTest filters of the tests `sources` define, in the caller's plain_filter (suites not
# named *Prop) and prop_filter (*Prop): one pattern per test, so that two files may share a
# suite under different labels. TEST, TEST_F and RC_GTEST_PROP tests are S.t; TEST_P instances
# Prefix/S.t/n; typed tests S/n.t or Prefix/S/n.t. A source that defines no test adds nothing;
# a test macro the scan cannot read (suite and name not on the macro's line) would lose its
# tests, which the comparison of the test lists (docs/building.md) shows.
function(_imsmc_suite_filters)
  set(plain)
  set(prop)
  set(macro "(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P|RC_GTEST_PROP|RC_GTEST_FIXTURE_PROP)")
  set(id "[A-Za-z_][A-Za-z0-9_]*")
  foreach(source IN LISTS ARGN)
    get_filename_component(path "${source}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    # A test added to the file re-runs the configuration, which re-reads it.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
    file(STRINGS "${path}" lines REGEX "^[ \t]*${macro}[ \t]*\\([ \t]*${id}[ \t]*,[ \t]*${id}")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*${macro}[ \t]*\\([ \t]*(${id})[ \t]*,[ \t]*(${id}).*$" "\\1;\\2;\\3" parts "${line}")
      list(GET parts 0 kind)
      list(GET parts 1 suite)
      list(GET parts 2 name)
      if(kind STREQUAL "TEST_P")
        set(pattern "*/${suite}.${name}/*")
      elseif(kind STREQUAL "TYPED_TEST")
        set(pattern "${suite}/*.${name}")
      elseif(kind STREQUAL "TYPED_TEST_P")
        set(pattern "*/${suite}/*.${name}")
      else()
        set(pattern "${suite}.${name}")
      endif()
      if(suite MATCHES "Prop$")
        list(APPEND prop "${pattern}")
      else()
        list(APPEND plain "${pattern}")
      endif()
    endforeach()
  endforeach()
  string(JOIN ":" joined ${plain})
  set(plain_filter "${joined}" PARENT_SCOPE)
  string(JOIN ":" joined ${prop})
  set(prop_filter "${joined}" PARENT_SCOPE)
endfunction()

# The test `<group>.every_test_registered`: the group's executable lists no test that no call's
# patterns match (a test the scan of _imsmc_suite_filters could not read would otherwise be
# silently left out of CTest).
function(_imsmc_group_all_registered target)
  get_target_property(patterns ${target} IMSMC_GROUP_PATTERNS)
  string(JOIN ":" registered ${patterns})
  add_test(NAME ${target}.every_test_registered
           COMMAND ${target} --gtest_list_tests "--gtest_filter=*-${registered}")
  # --gtest_list_tests prints each suite left (`Suite.`) and its tests indented under it.
  set_tests_properties(${target}.every_test_registered PROPERTIES LABELS unit TIMEOUT 60
                       FAIL_REGULAR_EXPRESSION "\n  [A-Za-z_]")
endfunction()

# gtest_discover_tests writes PROPERTIES unquoted into its generated script, so a list of
# labels would be split ("LABELS proof unit" makes "unit" a property name). Labels are set by a
# second include file that runs after discovery, on the discovered test list. An empty filter
# of a grouped call (no suite of that kind) discovers nothing.
function(_imsmc_discover_labelled target list filter labels)
  set(filter_args)
  if(filter)
    set(filter_args TEST_FILTER "${filter}")
  elseif(T_GROUP)
    return()
  endif()
  gtest_discover_tests(${target}
    ${filter_args}
    TEST_LIST ${list}
    PROPERTIES TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 120)
  set(properties "LABELS \"${labels}\"")
  if(T_SHARED_EVIDENCE_BUNDLE)
    string(APPEND properties " FIXTURES_REQUIRED shared_evidence_bundle"
           " ENVIRONMENT \"IMSMC_SHARED_EVIDENCE_BUNDLE=${IMSMC_SHARED_EVIDENCE_BUNDLE}\"")
  endif()
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${list}_labels.cmake)
  file(WRITE ${label_script}
       "if(${list})\n  set_tests_properties(\${${list}} PROPERTIES ${properties})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()
