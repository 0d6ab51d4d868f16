# check_citations.cmake — cmake -P script (test "lint_citations", label "unit"):
#   cmake -DSOURCE_DIR=<source tree> -P check_citations.cmake
# The repository is its own design: no file may cite a design document that is not in it, or an
# issue tracker's numbers (an "issue" or "issues" followed by a number, or a hash and a number).
# Point at docs/ instead: docs/architecture.md, docs/cli.md, docs/scenes.md, docs/filters.md.
# Scene errors name meshes as "[[mesh]] #<n>": that form is not a citation.
#   cmake -DSELF_TEST_DIR=<empty dir> -P check_citations.cmake
# writes one sample of each kind of citation there and fails unless each one is caught and a
# clean file passes (test "lint_citations_catches").

# The patterns are assembled from pieces so that this file does not match them itself.
set(design_doc "DES")
string(APPEND design_doc "IGN")
set(patterns "${design_doc}" "[Ii]ssues? +#?[0-9]" "(^|[ \t(,;])#[0-9]+([^0-9A-Za-z]|$)")

# Appends "file:line: text" to the list named by out_var for every line of path that cites.
function(scan_file path rel out_var)
  set(hits ${${out_var}})
  file(READ ${path} text)
  string(REPLACE "]] #" "]] " text "${text}")
  # Characters that CMake lists treat specially, then one list element per line.
  foreach(special "[" "]" ";" "\\")
    string(REPLACE "${special}" "_" text "${text}")
  endforeach()
  string(REPLACE "\n" ";" lines "${text}")
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    foreach(pattern IN LISTS patterns)
      if(line MATCHES "${pattern}")
        list(APPEND hits "${rel}:${number}: ${line}")
        break()
      endif()
    endforeach()
  endforeach()
  set(${out_var} ${hits} PARENT_SCOPE)
endfunction()

# The text files of the tree (build outputs, images and .git are not searched).
function(tree_files root out_var)
  set(globs "")
  foreach(dir .ci cmake docs host scenes shaders tests tools)
    foreach(ext md txt cmake in json toml cpp h glsl frag vert comp sh py)
      list(APPEND globs ${root}/${dir}/*.${ext})
    endforeach()
  endforeach()
  file(GLOB_RECURSE found ${globs})
  file(GLOB top ${root}/*.md ${root}/*.txt ${root}/*.json ${root}/.gitignore ${root}/.ci/run)
  list(APPEND found ${top})
  list(REMOVE_DUPLICATES found)
  list(FILTER found EXCLUDE REGEX "/check_citations\\.cmake$")
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()

function(check_tree root out_var)
  tree_files(${root} files)
  set(hits "")
  foreach(path IN LISTS files)
    file(RELATIVE_PATH rel ${root} ${path})
    scan_file(${path} ${rel} hits)
  endforeach()
  set(${out_var} ${hits} PARENT_SCOPE)
endfunction()

if(SELF_TEST_DIR)
  # One file per kind of citation, each must be found; then a clean tree must pass.
  # Assembled like the patterns, so that this file cites nothing itself: "issue" + " 3", "#" + "12".
  set(word "iss")
  string(APPEND word "ue")
  set(capital "Iss")
  string(APPEND capital "ue")
  set(hash "#")
  set(samples "see ../shared/${design_doc}.md" "targets of ${word} 3" "${capital} 4: ewa" "${word}s 4 and 5"
              "fixed in ${hash}12." "(${hash}7)")
  set(index 0)
  foreach(sample IN LISTS samples)
    math(EXPR index "${index} + 1")
    set(dir ${SELF_TEST_DIR}/sample${index})
    file(REMOVE_RECURSE ${dir})
    file(WRITE ${dir}/docs/note.md "A line.\n${sample}\n")
    check_tree(${dir} hits)
    if(NOT hits)
      message(FATAL_ERROR "citation check missed: ${sample}")
    endif()
  endforeach()
  set(dir ${SELF_TEST_DIR}/clean)
  file(REMOVE_RECURSE ${dir})
  file(WRITE ${dir}/host/a.cpp "// [[mesh]] #2: missing key; colour #1a2b3c; see docs/cli.md\n#include <x>\n")
  check_tree(${dir} hits)
  if(hits)
    message(FATAL_ERROR "citation check flags a clean file: ${hits}")
  endif()
  message(STATUS "citation check: ${index} kinds of citation caught, the clean file passes")
  return()
endif()

check_tree(${SOURCE_DIR} hits)
if(hits)
  list(JOIN hits "\n  " text)
  message(FATAL_ERROR "citations of documents or issues outside the repository (point at docs/ instead):\n  ${text}")
endif()
message(STATUS "no citations of documents or issues outside the repository")
