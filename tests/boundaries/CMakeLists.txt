# The rooms' boundaries (docs/conventions.md): every #include of the tree against the rules in
# check_boundaries.cmake, and the same check on a fixture tree with violations of each rule,
# which it must find (all eleven, a public header re-exporting a private one and the SDL-free
# cockpit model reaching SDL through a header among them), so that the check itself cannot pass
# by checking nothing.
add_test(NAME test_boundaries
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.cmake)
add_test(NAME test_boundaries_fixture
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.cmake)
set_tests_properties(test_boundaries_fixture PROPERTIES PASS_REGULAR_EXPRESSION
  "11 boundary violation\\(s\\) in 15 includes")
