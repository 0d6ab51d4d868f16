# snippets.cmake — snippet-consumer tests (label "unit": no GPU, no Vulkan device needed).
# Included by tests/CMakeLists.txt. What is tested:
#   snippet_consumer_<name>    tests/snippets/consumer_<name>.frag: a minimal user shader that
#                              includes only that snippet and calls its entry points, compiled
#                              by glslangValidator -V with -I shaders/include (globbed: a new
#                              consumer_*.frag is picked up at the next configure)
#   snippet_*_options          the same with the snippets' options defined
#   snippet_consumer_compute   tests/snippets/consumer_compute.comp: a compute shader (no
#                              derivatives in that stage) using lod, trilinear, ewa, ewa_approx,
#                              ripmap and barycentric, with no option (and _options: with the
#                              ewa / lod / ripmap options)
#   snippet_all_twice          every shaders/include/texfilter/*.glsl (globbed when the test runs,
#                              so snippets added later are covered) included twice in one shader:
#                              include guards, no clashing names (all_snippets.cmake)
#   snippet_lint               every snippet has a `use:` line, an include guard, no #version,
#                              no #extension, and tf_/TF_ global names (check_snippets.cmake)
#   snippet_requirements       every snippet compiles at the #version and target its header's
#                              `requires:` lines give, and fails one step below them
#                              (requirements.py: globbed when it runs, needs python3)
#   snippet_option_order       every option of every header works before the first #include and
#                              is a compile error after it (requirements.py)
#   snippet_default_wrap       every overload without a wrap argument compiles to the SPIR-V of
#                              the call with TF_DEFAULT_WRAP's mode (requirements.py)
#   snippet_index              the snippet tables of README.md and docs/snippets.md are what
#                              tools/snippet-index.py makes of the headers, and every header
#                              follows the template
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
  -DTF_LAVAPIPE_LOD -DTF_LOD_RANGE_MIN=-16.0 -DTF_LOD_RANGE_MAX=16.0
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

# A compute-shader consumer: no option needed (lod.glsl's derivative helpers are macros).
set(src ${CMAKE_CURRENT_LIST_DIR}/consumer_compute.comp)
add_test(NAME snippet_consumer_compute
  COMMAND ${GLSLANG_VALIDATOR} ${TEXFILTER_SNIPPET_FLAGS}
          -o ${TEXFILTER_SNIPPET_OUT}/consumer_compute.spv ${src})
add_test(NAME snippet_consumer_compute_options
  COMMAND ${GLSLANG_VALIDATOR} ${TEXFILTER_SNIPPET_FLAGS} -DTF_LAVAPIPE_LOD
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

# The headers' promises (requirements.py, tools/snippet-index.py): python3 (Debian: python3).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: snippet_requirements, snippet_option_order, snippet_default_wrap and snippet_index are not added")
  return()
endif()
find_program(SPIRV_REMAP spirv-remap REQUIRED) # glslang-tools, with glslangValidator
foreach(mode requirements option-order default-wrap)
  string(REPLACE "-" "_" name ${mode})
  add_test(NAME snippet_${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/requirements.py ${mode}
            --include ${TEXFILTER_SNIPPET_INCLUDE_DIR} --out ${TEXFILTER_SNIPPET_OUT}/${name}
            --glslang ${GLSLANG_VALIDATOR} --glslc ${GLSLC} --spirv-remap ${SPIRV_REMAP})
  set_tests_properties(snippet_${name} PROPERTIES LABELS "unit;snippets" TIMEOUT 120)
endforeach()
add_test(NAME snippet_index COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/snippet-index.py --check)
set_tests_properties(snippet_index PROPERTIES LABELS "unit;snippets")
