# repo_check(NAME SCRIPT TIMEOUT [ARGS...]): the unit test repo.NAME, `bash SCRIPT ARGS...` of this folder.
function(repo_check name script timeout)
  add_test(NAME repo.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(repo.${name} PROPERTIES LABELS unit TIMEOUT ${timeout})
endfunction()

# The repository explains itself: no pointers at documents outside it (the outside spec, tracker
# issue numbers), and every equation tag cited has a heading in docs/equations.md.
repo_check(self_contained check_self_contained.sh 60 ${PROJECT_SOURCE_DIR})

# The layers and the oracle's rooms include one way (docs/architecture.md).
repo_check(layers check_layers.sh 60 ${PROJECT_SOURCE_DIR})
repo_check(layers_selftest layers_selftest.sh 60 ${PROJECT_SOURCE_DIR})

# Sizes a reader can hold: no source file over 600 lines, no function over 100 (docs/architecture.md).
repo_check(sizes check_sizes.sh 120 ${PROJECT_SOURCE_DIR})
repo_check(sizes_selftest sizes_selftest.sh 60)
