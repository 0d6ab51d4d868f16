# GPU layer: the thin Vulkan host (device, buffers and images, the filter table, the renderer).
# Depends on core only.
add_library(texfilter_gpu STATIC
  device.cpp
  resources.cpp
  filters.cpp
  render.cpp
  pipelines.cpp
  descriptors.cpp
  summed_area.cpp
  timestamps.cpp
)
target_link_libraries(texfilter_gpu PUBLIC texfilter_core Vulkan::Vulkan)
target_compile_definitions(texfilter_gpu PUBLIC TEXFILTER_SPIRV_DIR="${TEXFILTER_SPIRV_DIR}")
add_dependencies(texfilter_gpu texfilter_shaders)

# GLSL -> SPIR-V at run time (the viewer's hot reload), through glslang's C++ API.
if(TEXFILTER_HOT_RELOAD)
  add_library(texfilter_shader_compiler STATIC shader_compiler.cpp)
  target_link_libraries(texfilter_shader_compiler PUBLIC texfilter_core
    glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
endif()
