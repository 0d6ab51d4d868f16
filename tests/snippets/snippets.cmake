# snippets.cmake — snippet-consumer tests (label "unit": no GPU, no Vulkan device needed).
# Included by tests/CMakeLists.txt. What is tested:
#   snippet_consumer_<name>    tests/snippets/consumer_<name>.frag: a minimal user shader that
#                              includes only that snippet and calls its entry points, compiled
#                              by glslangValidator -V with -I shaders/include (globbed: a new
#                              consumer_*.frag is picked up at the next configure)
#   snippet_*_options          the same with the snippets' options defined
#   snippet_consumer_compute   tests/snippets/consumer_compute.comp: a compute shader (no
#                              derivatives in that stage) using lod, trilinear, ewa, ewa_approx,
#                              ripmap and barycentric with -DTF_NO_DERIVATIVES (and _options: with
#                              the ewa / lod / ripmap options too)
#   snippet_all_twice          every shaders/include/texfilter/*.glsl (globbed when the test runs,
#                              so snippets added later are covered) included twice in one shader:
#                              include guards, no clashing names (all_snippets.cmake)
#   snippet_lint               every snippet has a `use:` line, an include guard, no #version,
#                              and tf_/TF_ global names (check_snippets.cmake)
find_program(GLSLANG_VALIDATOR glslangValidator)
if(NOT GLSLANG_VALIDATOR)
  message(WARNING "glslangValidator not found: snippet-consumer tests are not added")
  return()
endif()

set(TEXFILTER_SNIPPET_INCLUDE_DIR ${CMAKE_SOURCE_DIR}/shaders/include)
set(TEXFILTER_SNIPPET_DIR ${TEXFILTER_SNIPPET_INCLUDE_DIR}/texfilter)
set(TEXFILTER_SNIPPET_OUT ${CMAKE_BINARY_DIR}/tests/snippets)
file(MAKE_DIRECTORY ${TEXFILTER_SNIPPET_OUT})
set(TEXFILTER_SNIPPET_FLAGS -V --target-env vulkan1.2 -I${TEXFILTER_SNIPPET_INCLUDE_DIR})

file(GLOB TEXFILTER_SNIPPET_CONSUMERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/consumer_*.frag)
foreach(src ${TEXFILTER_SNIPPET_CONSUMERS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME snippet_${name}
    COMMAND ${GLSLANG_VALIDATOR} ${TEXFILTER_SNIPPET_FLAGS} -o ${TEXFILTER_SNIPPET_OUT}/${name}.spv ${src})
  set_tests_properties(snippet_${name} PROPERTIES LABELS "unit;snippets")
endforeach()

# Options: every documented #define of lod / bilinear / trilinear at a non-default value.
set(TEXFILTER_SNIPPET_OPTIONS
  -DTF_ENABLE_QUAD_DERIVS -DTF_LAVAPIPE_LOD -DTF_LOD_RANGE_MIN=-16.0 -DTF_LOD_RANGE_MAX=16.0
  -DTF_LOD_FOOTPRINT_MAX=65536.0 -DTF_MIP_FRACTION_BITS=4 -DTF_DEFAULT_WRAP=TF_WRAP_CLAMP
  -DTF_BARY_EPSILON=1e-6)
foreach(name consumer_lod consumer_trilinear consumer_barycentric)
  set(src ${CMAKE_CURRENT_LIST_DIR}/${name}.frag)
  if(EXISTS ${src})
    add_test(NAME snippet_${name}_options
      COMMAND ${GLSLANG_VALIDATOR} ${TEXFILTER_SNIPPET_FLAGS} ${TEXFILTER_SNIPPET_OPTIONS}
              -o ${TEXFILTER_SNIPPET_OUT}/${name}_options.spv ${src})
    set_tests_properties(snippet_${name}_options PROPERTIES LABELS "unit;snippets")
  endif()
endforeach()

# A compute-shader consumer: TF_NO_DERIVATIVES leaves out lod.glsl's dFdx helpers.
set(src ${CMAKE_CURRENT_LIST_DIR}/consumer_compute.comp)
add_test(NAME snippet_consumer_compute
  COMMAND ${GLSLANG_VALIDATOR} ${TEXFILTER_SNIPPET_FLAGS} -DTF_NO_DERIVATIVES
          -o ${TEXFILTER_SNIPPET_OUT}/consumer_compute.spv ${src})
add_test(NAME snippet_consumer_compute_options
  COMMAND ${GLSLANG_VALIDATOR} ${TEXFILTER_SNIPPET_FLAGS} -DTF_NO_DERIVATIVES -DTF_LAVAPIPE_LOD
          -DTF_EWA_USE_TABLE -DTF_EWA_APPROX_SUBGROUP_LOOP -DTF_RIPMAP_SRGB_BYTES=true
          -o ${TEXFILTER_SNIPPET_OUT}/consumer_compute_options.spv ${src})
set_tests_properties(snippet_consumer_compute snippet_consumer_compute_options PROPERTIES LABELS "unit;snippets")

add_test(NAME snippet_all_twice # GLSLC: the top-level CMakeLists.txt's (required)
  COMMAND ${CMAKE_COMMAND} -DGLSLANG_VALIDATOR=${GLSLANG_VALIDATOR} -DGLSLC=${GLSLC}
          -DINCLUDE_DIR=${TEXFILTER_SNIPPET_INCLUDE_DIR} -DOUT_DIR=${TEXFILTER_SNIPPET_OUT}
          -P ${CMAKE_CURRENT_LIST_DIR}/all_snippets.cmake)
set_tests_properties(snippet_all_twice PROPERTIES LABELS "unit;snippets")

add_test(NAME snippet_lint
  COMMAND ${CMAKE_COMMAND} -DSNIPPET_DIR=${TEXFILTER_SNIPPET_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_LIST_DIR}
          -P ${CMAKE_CURRENT_LIST_DIR}/check_snippets.cmake)
set_tests_properties(snippet_lint PROPERTIES LABELS "unit;snippets")
