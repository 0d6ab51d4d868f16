cmake_minimum_required(VERSION 3.25)
project(texfilter VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(TEXFILTER_VIEWER "Build the GLFW viewer (texfilter view)" ON)
option(TEXFILTER_TESTS "Build the tests" ON)

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
# Bookworm's OpenImageIOConfig.cmake names a missing opencv4 include dir: use pkg-config instead.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(nlohmann_json REQUIRED)

# ---------------------------------------------------------------------------------------------
# Shaders: GLSL -> SPIR-V at build time, with depfiles so that editing an included snippet
# rebuilds exactly the shaders that include it.
find_program(GLSLC glslc REQUIRED)
set(TEXFILTER_SHADER_SOURCES
  shaders/scene.vert
  shaders/hardware.frag
  shaders/classic.frag
  shaders/aniso.frag
  shaders/supersample.frag
  shaders/stochastic.frag
  shaders/sat_build.comp
)
set(TEXFILTER_SPIRV_DIR ${CMAKE_BINARY_DIR}/shaders)
set(TEXFILTER_SPIRV)
foreach(src ${TEXFILTER_SHADER_SOURCES})
  get_filename_component(name ${src} NAME)
  set(spv ${TEXFILTER_SPIRV_DIR}/${name}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TEXFILTER_SPIRV_DIR}
    COMMAND ${GLSLC} --target-env=vulkan1.2 -O -Werror
            -I ${CMAKE_SOURCE_DIR}/shaders -I ${CMAKE_SOURCE_DIR}/shaders/include
            -MD -MF ${spv}.d -o ${spv} ${CMAKE_SOURCE_DIR}/${src}
    DEPENDS ${CMAKE_SOURCE_DIR}/${src}
    DEPFILE ${spv}.d
    COMMENT "glslc ${src}"
    VERBATIM)
  list(APPEND TEXFILTER_SPIRV ${spv})
endforeach()
add_custom_target(texfilter_shaders ALL DEPENDS ${TEXFILTER_SPIRV})

# ---------------------------------------------------------------------------------------------
# The host, in three layers (docs/architecture.md); each folder is one target and depends only on
# the layers before it:
#   host/core      texfilter_core      scenes, textures, images, metrics, CPU references: no Vulkan
#   host/gpu       texfilter_gpu       device, resources, filter table, renderer
#   host/commands  texfilter_commands  the subcommands, and the texfilter executable
# What gets built, decided once here (host/commands and tests/viewer/viewer.cmake read these):
#   TEXFILTER_BUILD_VIEWER  texfilter view (GLFW)
#   TEXFILTER_HOT_RELOAD    the viewer's shader hot reload (glslang's C++ API, glslang-dev)
set(TEXFILTER_BUILD_VIEWER OFF)
set(TEXFILTER_HOT_RELOAD OFF)
if(TEXFILTER_VIEWER)
  find_package(glfw3 3.3 QUIET)
  if(glfw3_FOUND)
    set(TEXFILTER_BUILD_VIEWER ON)
    # glslang's config lacks find_dependency(Threads).
    find_package(Threads)
    find_package(glslang CONFIG QUIET)
    if(glslang_FOUND AND TARGET glslang::SPIRV)
      set(TEXFILTER_HOT_RELOAD ON)
    else()
      message(STATUS "glslang-dev not found: the viewer is built without hot reload")
    endif()
  endif()
endif()
add_subdirectory(host/core)
add_subdirectory(host/gpu)
add_subdirectory(host/commands)

# ---------------------------------------------------------------------------------------------

# Install components (docs/snippets.md, "Installing"):
#   snippets  the GLSL snippets, the CMake package and the licence: what a shader project needs
#             (cmake --install build --component snippets --prefix P)
#   runtime   the texfilter binary, the harness SPIR-V it loads and the plotting script (plot.py)
# A plain `cmake --install build` installs both.
install(TARGETS texfilter RUNTIME DESTINATION bin COMPONENT runtime)
install(FILES ${TEXFILTER_SPIRV} DESTINATION share/texfilter/shaders COMPONENT runtime)
install(PROGRAMS tools/plot.py DESTINATION share/texfilter COMPONENT runtime) # the plots `texfilter sequence` draws
install(DIRECTORY shaders/include/texfilter DESTINATION include COMPONENT snippets)
install(FILES LICENSE DESTINATION share/doc/texfilter COMPONENT snippets)
include(cmake/package.cmake)

if(TEXFILTER_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
