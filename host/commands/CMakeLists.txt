# Commands layer: the subcommands (render in main.cpp, compare, bench, view: viewer*.cpp) and what
# they share (cli.cpp: openRenderer), and the texfilter executable. Depends on gpu and core.
add_library(texfilter_commands STATIC
  cli.cpp
  compare.cpp
  bench.cpp
  staging.cpp
  plots.cpp
  sequence.cpp
)
target_link_libraries(texfilter_commands PUBLIC texfilter_gpu)
# The plotting script in the source tree: plots.cpp's fallback when it is not installed beside the binary.
target_compile_definitions(texfilter_commands PRIVATE TEXFILTER_PLOT_SCRIPT_SOURCE="${PROJECT_SOURCE_DIR}/tools/plot.py")

add_executable(texfilter main.cpp)
set_target_properties(texfilter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(texfilter PRIVATE texfilter_commands)
if(TEXFILTER_BUILD_VIEWER)
  target_sources(texfilter PRIVATE viewer.cpp viewer_draw.cpp viewer_input.cpp viewer_swapchain.cpp viewer_hot_reload.cpp)
  target_link_libraries(texfilter PRIVATE glfw)
  target_compile_definitions(texfilter PRIVATE TEXFILTER_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
  if(TEXFILTER_HOT_RELOAD)
    target_link_libraries(texfilter PRIVATE texfilter_shader_compiler)
    target_compile_definitions(texfilter PRIVATE TEXFILTER_HOT_RELOAD=1)
  endif()
else()
  target_sources(texfilter PRIVATE viewer_none.cpp)
endif()
