# A tiny user project built against an *installed* texfilter (tests/consumer/consumer_test.cmake
# installs to a temporary prefix and configures this with CMAKE_PREFIX_PATH=<prefix>). It is what
# docs/snippets.md tells snippet users to write; no C or C++ compiler needed.
cmake_minimum_required(VERSION 3.20)
project(texfilter_consumer NONE)

find_package(texfilter 0.1 REQUIRED)
message(STATUS "texfilter ${texfilter_VERSION}: snippets in ${TEXFILTER_SNIPPET_DIR}")

# user.frag includes texfilter/trilinear.glsl and texfilter/ewa.glsl; the example_*.frag are the
# three examples of docs/snippets.md, verbatim.
texfilter_add_shaders(TARGET consumer_shaders
  SOURCES user.frag example_lod_atlas.frag example_trilinear.frag example_ewa.frag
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
