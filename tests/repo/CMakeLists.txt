# The repository explains itself: no pointers at documents outside it (the outside spec, tracker
# issue numbers), and every equation tag cited has a heading in docs/equations.md.
add_test(NAME repo.self_contained
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.self_contained PROPERTIES LABELS unit TIMEOUT 60)

# The layers and the oracle's rooms include one way (docs/architecture.md).
add_test(NAME repo.layers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.layers PROPERTIES LABELS unit TIMEOUT 60)
add_test(NAME repo.layers_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_selftest.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.layers_selftest PROPERTIES LABELS unit TIMEOUT 60)

# Sizes a reader can hold: no source file over 600 lines, no function over 100 (docs/architecture.md).
add_test(NAME repo.sizes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.sizes PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME repo.sizes_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sizes_selftest.sh)
set_tests_properties(repo.sizes_selftest PROPERTIES LABELS unit TIMEOUT 60)
