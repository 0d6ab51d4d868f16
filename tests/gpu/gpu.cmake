# tests/gpu: GPU tests (label "gpu"; the spec-bounds test also "bounds", the rerun test also
# "determinism"). One GoogleTest executable with one Vulkan device per process; CTest runs it once
# per group of tests (a gtest filter), so that -j2 runs groups in parallel while each process
# creates its device once. Included by tests/CMakeLists.txt.

# Shared with the image-diff runner (tests/render): exact per-pixel uv, ray casting and the CPU
# truth (scene_rays.h), spec bounds, helpers.
add_library(texfilter_testkit STATIC ${CMAKE_CURRENT_LIST_DIR}/testkit.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_rays.cpp)
target_include_directories(texfilter_testkit PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(texfilter_testkit PUBLIC texfilter_core)

# The vertex shader and the aniso family compiled with TF_EWA_LAVAPIPE_MAX_TEXELS=8, for the
# hard-cap test (Gpu.EwaCapsBoundTexelsRead loads them through TEXFILTER_SHADER_DIR).
set(texfilter_cap_dir ${CMAKE_BINARY_DIR}/tests/shaders-ewa-lavapipe-cap8)
set(texfilter_cap_spirv)
foreach(name scene.vert aniso.frag sat_build.comp) # sat_build.comp: every renderer builds its tables
  set(spv ${texfilter_cap_dir}/${name}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${texfilter_cap_dir}
    COMMAND ${GLSLC} --target-env=vulkan1.2 -O -Werror -DTF_EWA_LAVAPIPE_MAX_TEXELS=8
            -I ${CMAKE_SOURCE_DIR}/shaders -I ${CMAKE_SOURCE_DIR}/shaders/include
            -MD -MF ${spv}.d -o ${spv} ${CMAKE_SOURCE_DIR}/shaders/${name}
    DEPENDS ${CMAKE_SOURCE_DIR}/shaders/${name}
    DEPFILE ${spv}.d
    COMMENT "glslc ${name} (TF_EWA_LAVAPIPE_MAX_TEXELS=8)"
    VERBATIM)
  list(APPEND texfilter_cap_spirv ${spv})
endforeach()
add_custom_target(texfilter_test_shaders_cap8 DEPENDS ${texfilter_cap_spirv})

# docs/snippets.md's compute example, compiled as a user would (glslc, the snippets on the include
# path), for Compute.ExampleMatchesCpuEwa (test_compute.cpp).
set(texfilter_compute_example_spv ${CMAKE_BINARY_DIR}/tests/shaders-consumer/example_compute.comp.spv)
add_custom_command(
  OUTPUT ${texfilter_compute_example_spv}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/tests/shaders-consumer
  COMMAND ${GLSLC} --target-env=vulkan1.2 -O -Werror -I ${CMAKE_SOURCE_DIR}/shaders/include
          -MD -MF ${texfilter_compute_example_spv}.d -o ${texfilter_compute_example_spv}
          ${CMAKE_SOURCE_DIR}/tests/consumer/example_compute.comp
  DEPENDS ${CMAKE_SOURCE_DIR}/tests/consumer/example_compute.comp
  DEPFILE ${texfilter_compute_example_spv}.d
  COMMENT "glslc tests/consumer/example_compute.comp"
  VERBATIM)
add_custom_target(texfilter_test_shaders_compute DEPENDS ${texfilter_compute_example_spv})

add_executable(texfilter_gpu_tests ${CMAKE_CURRENT_LIST_DIR}/test_gpu.cpp ${CMAKE_CURRENT_LIST_DIR}/test_sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_bicubic.cpp ${CMAKE_CURRENT_LIST_DIR}/test_stochastic.cpp ${CMAKE_CURRENT_LIST_DIR}/test_compute.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_sat.cpp)
target_link_libraries(texfilter_gpu_tests PRIVATE texfilter_testkit texfilter_gpu GTest::gtest)
target_compile_definitions(texfilter_gpu_tests PRIVATE
  TEXFILTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TEXFILTER_TEST_OUT_DIR="${CMAKE_BINARY_DIR}/tests/gpu"
  TEXFILTER_CAP8_SHADER_DIR="${texfilter_cap_dir}"
  TEXFILTER_COMPUTE_EXAMPLE_SPV="${texfilter_compute_example_spv}"
  TEXFILTER_EXE="$<TARGET_FILE:texfilter>")
add_dependencies(texfilter_gpu_tests texfilter texfilter_test_shaders_cap8 texfilter_test_shaders_compute)

# name | gtest filter | labels
set(texfilter_gpu_groups
  "gpu.hw-scenes|Gpu.HardwareFiltersRenderEveryScene|gpu"
  "gpu.all-scenes|Gpu.AllFiltersRenderEveryScene|gpu"
  "gpu.probes|Gpu.HwNearestMagnifyTexelCentres:Gpu.ProbeD2ShowsLevel2|gpu,probe"
  "gpu.degenerate|Gpu.DegenerateDerivativesStayFinite|gpu"
  "gpu.determinism|Gpu.RendersAreBitIdentical|gpu,determinism"
  "gpu.bounds|Gpu.TrilinearWithinSpecBounds|gpu,bounds"
  "gpu.cli|Cli.*|gpu,cli"
  "gpu.sequence|Sequence.*|gpu,cli"
  "gpu.stochastic|Stf.*:StfCli.*|gpu,stochastic"
  "gpu.quality|Gpu.SupersampleConverges:Gpu.SupersampleIsTheOnePassTruthAwayFromEdges:Gpu.GaussianReferenceIsSmootherThanBox:Gpu.AnisotropicFiltersBeatTrilinear|gpu,quality"
  "gpu.caps|Gpu.EwaCapsBoundTexelsRead|gpu,probe"
  "gpu.bicubic|Gpu.Bicubic*|gpu,probe"
  "gpu.compute|Compute.*|gpu,probe"
  "gpu.sat|Gpu.Sat*|gpu,probe")
# gpu.other: every test that no group above names (a negative filter built from the list), so a
# new TEST_F always runs somewhere; it runs none while the list covers them all.
set(texfilter_gpu_listed)
foreach(group ${texfilter_gpu_groups})
  string(REPLACE "|" ";" parts "${group}")
  list(GET parts 1 filter)
  list(APPEND texfilter_gpu_listed ${filter})
endforeach()
list(JOIN texfilter_gpu_listed ":" texfilter_gpu_listed)
list(APPEND texfilter_gpu_groups "gpu.other|-${texfilter_gpu_listed}|gpu")
foreach(group ${texfilter_gpu_groups})
  string(REPLACE "|" ";" parts "${group}")
  list(GET parts 0 name)
  list(GET parts 1 filter)
  list(GET parts 2 labels)
  add_test(NAME ${name} COMMAND texfilter_gpu_tests --gtest_filter=${filter})
  string(REPLACE "," ";" labels "${labels}")
  # Without a usable device the Gpu tests GTEST_SKIP: CTest reports the group as skipped, not
  # passed.
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 240
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()
