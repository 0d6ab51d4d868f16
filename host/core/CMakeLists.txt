# Core layer: everything that needs no Vulkan device (scenes, textures, image files, metrics,
# contact sheets, the CPU references of the filters). Depends on no other layer.
add_library(texfilter_core STATIC
  scene.cpp
  scene_file_mesh.cpp
  mesh_file.cpp
  camera_path.cpp
  toml_read.cpp
  geometry.cpp
  textures.cpp
  image_io.cpp
  reference.cpp
  reference_ewa.cpp
  metrics.cpp
  blue_noise.cpp
  accumulate.cpp
  sheet.cpp
  errors.cpp
)
# Includes name their layer: #include "core/scene.h", "gpu/render.h"; shared.h is shaders/'s.
target_include_directories(texfilter_core PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(texfilter_core PUBLIC glm::glm PkgConfig::OIIO PkgConfig::TOMLPP PkgConfig::ASSIMP nlohmann_json::nlohmann_json)
# -Wno-missing-field-initializers: `VkFooInfo info = {VK_STRUCTURE_TYPE_FOO}` is the Vulkan idiom.
target_compile_options(texfilter_core PUBLIC -Wall -Wextra -Wno-missing-field-initializers)
target_compile_definitions(texfilter_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
