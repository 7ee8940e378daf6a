# The repository explains itself: no pointers at documents outside it (the outside spec, tracker
# issue numbers), and every equation tag cited has a heading in docs/equations.md.
add_test(NAME repo.self_contained
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.self_contained PROPERTIES LABELS unit TIMEOUT 60)
