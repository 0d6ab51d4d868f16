# lint.cmake — checks of the tree itself (label "unit": no GPU). Included by tests/CMakeLists.txt.
#   lint_layers             the host's layers depend one way; no host .cpp over 500 lines (check_layers.cmake)
#   lint_citations          nothing cites a design document outside the repository or issue numbers
#   lint_citations_catches  the citation check finds a sample of each kind and passes a clean file
add_test(NAME lint_layers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/check_layers.cmake)
set_tests_properties(lint_layers PROPERTIES LABELS "unit;lint")
add_test(NAME lint_citations
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/check_citations.cmake)
add_test(NAME lint_citations_catches
  COMMAND ${CMAKE_COMMAND} -DSELF_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/citation-samples
          -P ${CMAKE_CURRENT_LIST_DIR}/check_citations.cmake)
set_tests_properties(lint_citations lint_citations_catches PROPERTIES LABELS "unit;lint")
