# tests/render: the image-diff cases, one folder per case (tests/render/<case>/case.toml + ref/),
# one CTest test per case, found by globbing at configure time (re-globbed when a case folder is
# added: CONFIGURE_DEPENDS). Labels: "gpu", "render" and the case's class from its `label = "..."`
# line (image, probe, twin). See docs/testing.md. Included by tests/CMakeLists.txt after gpu.cmake.
add_executable(texfilter_render_case
  ${CMAKE_CURRENT_LIST_DIR}/runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/case_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reference_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/references.cpp
  ${CMAKE_CURRENT_LIST_DIR}/truth_check.cpp)
target_link_libraries(texfilter_render_case PRIVATE texfilter_testkit texfilter_gpu)
target_compile_definitions(texfilter_render_case PRIVATE TEXFILTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

file(GLOB texfilter_render_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*/case.toml)
foreach(case_file ${texfilter_render_cases})
  get_filename_component(case_dir ${case_file} DIRECTORY)
  get_filename_component(case_name ${case_dir} NAME)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_file})
  file(STRINGS ${case_file} label_line REGEX "^label *= *\"[a-z-]+\"")
  set(case_class image)
  if(label_line)
    string(REGEX REPLACE "^label *= *\"([a-z-]+)\".*" "\\1" case_class "${label_line}")
  endif()
  add_test(NAME render.${case_name}
           COMMAND texfilter_render_case ${case_dir} --out ${CMAKE_BINARY_DIR}/tests/render/${case_name})
  set_tests_properties(render.${case_name} PROPERTIES
    LABELS "gpu;render;${case_class}" SKIP_RETURN_CODE 77 TIMEOUT 240)
endforeach()
