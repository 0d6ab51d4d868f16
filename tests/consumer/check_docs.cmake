# check_docs.cmake — cmake -P script (test "consumer_docs", label "unit"):
#   cmake -DDOC=docs/snippets.md -DSOURCE_DIR=<source tree> -P check_docs.cmake
# Every code block of DOC that follows a marker line `<!-- tests/consumer/<file> -->` must be that
# file, verbatim: the examples users copy are the ones the consumer_package test compiles.
file(READ ${DOC} text)
string(REGEX MATCHALL "<!-- (tests/consumer/[A-Za-z0-9_.]+) -->\n```glsl\n" markers "${text}")
list(LENGTH markers count)
if(count EQUAL 0)
  message(FATAL_ERROR "${DOC}: no <!-- tests/consumer/... --> example markers")
endif()
foreach(marker IN LISTS markers)
  string(REGEX REPLACE "<!-- ([^ ]+) -->.*" "\\1" path "${marker}")
  string(FIND "${text}" "${marker}" start)
  string(LENGTH "${marker}" length)
  math(EXPR start "${start} + ${length}")
  string(SUBSTRING "${text}" ${start} -1 rest)
  string(FIND "${rest}" "```" end)
  string(SUBSTRING "${rest}" 0 ${end} block)
  file(READ ${SOURCE_DIR}/${path} expected)
  if(NOT block STREQUAL expected)
    message(FATAL_ERROR "${DOC}: the example marked ${path} differs from ${SOURCE_DIR}/${path}")
  endif()
  message(STATUS "${path}: shown verbatim")
endforeach()
