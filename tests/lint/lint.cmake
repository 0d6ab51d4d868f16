# lint.cmake — checks of the tree itself (label "unit": no GPU). Included by tests/CMakeLists.txt.
#   lint_layers  the host's layers depend one way; no host .cpp over 500 lines (check_layers.cmake)
add_test(NAME lint_layers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/check_layers.cmake)
set_tests_properties(lint_layers PROPERTIES LABELS "unit;lint")
