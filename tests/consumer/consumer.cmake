# consumer.cmake — tests "consumer_package" and "consumer_snippets_only" (label "unit": no GPU):
# install this build (all of it, or --component snippets) to a temporary prefix and build
# tests/consumer/ against it with find_package(texfilter) (consumer_test.cmake). Included by
# tests/CMakeLists.txt.
add_test(NAME consumer_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_LIST_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/tests/consumer -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_LIST_DIR}/consumer_test.cmake)
set_tests_properties(consumer_package PROPERTIES LABELS "unit;package" TIMEOUT 300)

# The same project against `cmake --install --component snippets` into an empty prefix: the
# snippets and the CMake package alone are enough to build a user's fragment and compute shaders.
add_test(NAME consumer_snippets_only
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_LIST_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/tests/consumer-snippets -DGENERATOR=${CMAKE_GENERATOR}
          -DCOMPONENT=snippets -DSNIPPET_DIR=${CMAKE_SOURCE_DIR}/shaders/include/texfilter
          -P ${CMAKE_CURRENT_LIST_DIR}/consumer_test.cmake)
set_tests_properties(consumer_snippets_only PROPERTIES LABELS "unit;package" TIMEOUT 300)

# The examples of docs/snippets.md are the files the test above compiles (check_docs.cmake).
if(EXISTS ${CMAKE_SOURCE_DIR}/docs/snippets.md)
  add_test(NAME consumer_docs
    COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_SOURCE_DIR}/docs/snippets.md -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -P ${CMAKE_CURRENT_LIST_DIR}/check_docs.cmake)
  set_tests_properties(consumer_docs PROPERTIES LABELS "unit;package")
endif()
