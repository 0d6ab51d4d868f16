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
  files.cpp
  reference.cpp
  reference_ewa.cpp
  reference_bicubic.cpp
  reference_sat.cpp
  pixel_filter.cpp
  metrics.cpp
  blue_noise.cpp
  accumulate.cpp
  sheet.cpp
  errors.cpp
  report_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
)
# The HTML report's own CSS and JavaScript, readable in host/core/report/, carried in the binary
# (a page must work from file:// with nothing to fetch).
set(report_assets ${CMAKE_CURRENT_SOURCE_DIR}/report/page.css ${CMAKE_CURRENT_SOURCE_DIR}/report/page.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
          -DNAMES=kReportPageCss,kReportPageJs
          -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/report/page.css,${CMAKE_CURRENT_SOURCE_DIR}/report/page.js
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${report_assets} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "embedding the report page's CSS and JavaScript"
  VERBATIM)
# Includes name their layer: #include "core/scene.h", "gpu/render.h"; shared.h is shaders/'s.
target_include_directories(texfilter_core PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(texfilter_core PUBLIC glm::glm PkgConfig::OIIO PkgConfig::TOMLPP PkgConfig::ASSIMP nlohmann_json::nlohmann_json)
# -Wno-missing-field-initializers: `VkFooInfo info = {VK_STRUCTURE_TYPE_FOO}` is the Vulkan idiom.
target_compile_options(texfilter_core PUBLIC -Wall -Wextra -Wno-missing-field-initializers)
target_compile_definitions(texfilter_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
