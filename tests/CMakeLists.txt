find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: no Vulkan device needed (label "unit").
add_executable(texfilter_unit_tests
  unit/test_scene.cpp
  unit/test_camera_path.cpp
  unit/test_textures.cpp
  unit/test_reference.cpp
  unit/test_reference_ewa.cpp
  unit/test_pixel_filter.cpp
  unit/test_reference_bicubic.cpp
  unit/test_reference_sat.cpp
  unit/test_metrics.cpp
  unit/test_report_page.cpp
  unit/test_files.cpp
  unit/test_mesh_file.cpp
  unit/test_flicker.cpp
  unit/test_stochastic.cpp
)
target_link_libraries(texfilter_unit_tests PRIVATE texfilter_core GTest::gtest_main)
target_compile_definitions(texfilter_unit_tests PRIVATE
  TEXFILTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(texfilter_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

include(${CMAKE_CURRENT_SOURCE_DIR}/snippets/snippets.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gpu/gpu.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render/render.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report/report.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/lint/lint.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli.cmake)

# tools/plot.py's error-against-cost plot: the Pareto front of a made-up report with a known answer.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME plot_pareto COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_plot.py)
set_tests_properties(plot_pareto PROPERTIES LABELS unit)
