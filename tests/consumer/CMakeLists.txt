# A tiny user project built against an *installed* texfilter (tests/consumer/consumer_test.cmake
# installs to a temporary prefix and configures this with CMAKE_PREFIX_PATH=<prefix>). It is what
# docs/snippets.md tells snippet users to write; no C or C++ compiler needed.
cmake_minimum_required(VERSION 3.20)
project(texfilter_consumer NONE)

find_package(texfilter 0.1 REQUIRED)
message(STATUS "texfilter ${texfilter_VERSION}: snippets in ${TEXFILTER_SNIPPET_DIR}")
# EXPECT_RUNTIME (set by consumer_test.cmake): whether the install has the runtime component (the
# binary and the harness SPIR-V); the package must say so.
if(DEFINED EXPECT_RUNTIME)
  if(EXPECT_RUNTIME AND NOT (TEXFILTER_EXECUTABLE AND TEXFILTER_SHADER_DIR))
    message(FATAL_ERROR "a full install, but TEXFILTER_EXECUTABLE / TEXFILTER_SHADER_DIR are not set")
  elseif(NOT EXPECT_RUNTIME AND (DEFINED TEXFILTER_EXECUTABLE OR DEFINED TEXFILTER_SHADER_DIR))
    message(FATAL_ERROR "a snippets-only install, but the package names a binary or SPIR-V folder")
  endif()
endif()

# user.frag includes texfilter/trilinear.glsl and texfilter/ewa.glsl; the example_* are the
# examples of docs/snippets.md, verbatim (fragment shaders and a compute shader).
texfilter_add_shaders(TARGET consumer_shaders
  SOURCES user.frag example_lod_atlas.frag example_trilinear.frag example_ewa.frag example_compute.comp
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/spirv
  FLAGS -Werror
  OUTPUT_VARIABLE spirv)
# The same snippet with an option: a second call on the same target, with DEFINES.
texfilter_add_shaders(TARGET consumer_shaders
  SOURCES user.frag
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/spirv-options
  DEFINES TF_EWA_MAX_TEXELS=128 TF_MIP_FRACTION_BITS=4
  FLAGS -O -Werror)
list(LENGTH spirv count)
message(STATUS "texfilter_add_shaders: ${count} shaders")
