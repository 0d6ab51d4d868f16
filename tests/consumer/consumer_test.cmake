# consumer_test.cmake — cmake -P script (tests "consumer_package" and "consumer_snippets_only",
# label "unit": no GPU):
#   cmake -DBUILD_DIR=<texfilter build> -DCONSUMER_DIR=<tests/consumer> -DWORK_DIR=<scratch>
#         [-DCOMPONENT=snippets] [-DSNIPPET_DIR=<shaders/include/texfilter>] [-DGENERATOR=Ninja]
#         -P consumer_test.cmake
# 1. cmake --install the texfilter build into the empty folder WORK_DIR/prefix: everything, or
#    with COMPONENT=snippets only that component, which must be exactly the snippets of
#    SNIPPET_DIR, the CMake package and the licence (no binary, no harness SPIR-V);
# 2. configure and build tests/consumer against it (find_package(texfilter), CMAKE_PREFIX_PATH):
#    fragment shaders and a compute shader;
# 3. check every .spv exists; a second build does nothing; touching the *installed*
#    texfilter/ewa.glsl rebuilds exactly the shaders that include it (the depfiles work).
foreach(var BUILD_DIR CONSUMER_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT GENERATOR)
  set(GENERATOR Ninja)
endif()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

set(package_files share/texfilter/cmake/texfilter-config.cmake
                  share/texfilter/cmake/texfilter-config-version.cmake share/doc/texfilter/LICENSE)
if(COMPONENT)
  run("install --component ${COMPONENT}" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
      --component ${COMPONENT})
  if(NOT COMPONENT STREQUAL "snippets" OR NOT SNIPPET_DIR)
    message(FATAL_ERROR "consumer_test.cmake: COMPONENT=snippets needs -DSNIPPET_DIR=")
  endif()
  # Exactly the snippets, the package and the licence: what was installed minus what is expected
  # must be empty, and every expected file must be there.
  file(GLOB snippets RELATIVE ${SNIPPET_DIR} ${SNIPPET_DIR}/*.glsl)
  set(expected ${package_files})
  foreach(s ${snippets})
    list(APPEND expected include/texfilter/${s})
  endforeach()
  file(GLOB_RECURSE installed RELATIVE ${prefix} LIST_DIRECTORIES false ${prefix}/*)
  set(extra ${installed})
  list(REMOVE_ITEM extra ${expected})
  if(extra)
    message(FATAL_ERROR "install --component snippets installed more than the snippets and the package: ${extra}")
  endif()
  set(runtime FALSE)
else()
  run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  set(expected include/texfilter/ewa.glsl include/texfilter/trilinear.glsl include/texfilter/lod.glsl
               ${package_files} share/texfilter/shaders/scene.vert.spv share/texfilter/plot.py
               bin/texfilter)
  set(runtime TRUE)
endif()
foreach(file ${expected})
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install: ${prefix}/${file} is missing")
  endif()
endforeach()

run("configure" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${build} -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix}
    -DEXPECT_RUNTIME=${runtime})
message(STATUS "configure:\n${output}")
run("build" ${CMAKE_COMMAND} --build ${build})
message(STATUS "build:\n${output}")
foreach(spv spirv/user.frag.spv spirv/example_lod_atlas.frag.spv spirv/example_trilinear.frag.spv
            spirv/example_ewa.frag.spv spirv/example_compute.comp.spv spirv-options/user.frag.spv)
  if(NOT EXISTS ${build}/${spv})
    message(FATAL_ERROR "build: ${build}/${spv} was not written")
  endif()
endforeach()

if(GENERATOR STREQUAL "Ninja")
  run("rebuild" ${CMAKE_COMMAND} --build ${build})
  if(NOT output MATCHES "no work to do")
    message(FATAL_ERROR "an unchanged rebuild did work:\n${output}")
  endif()
  file(TOUCH ${prefix}/include/texfilter/ewa.glsl)
  run("rebuild after touching ewa.glsl" ${CMAKE_COMMAND} --build ${build})
  message(STATUS "rebuild after touching the installed texfilter/ewa.glsl:\n${output}")
  if(NOT output MATCHES "user\\.frag" OR NOT output MATCHES "example_ewa\\.frag")
    message(FATAL_ERROR "the shaders including texfilter/ewa.glsl were not rebuilt (depfiles?)")
  endif()
  if(output MATCHES "example_trilinear\\.frag|example_lod_atlas\\.frag")
    message(FATAL_ERROR "shaders that do not include texfilter/ewa.glsl were rebuilt")
  endif()
endif()
message(STATUS "consumer project built against ${prefix}")
