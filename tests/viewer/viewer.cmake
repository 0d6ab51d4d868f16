# viewer.cmake — tests of `texfilter view` (label "gpu": lavapipe, validation on, under Xvfb).
# Included by tests/CMakeLists.txt. Skipped (exit 77) when xvfb-run is missing or no Vulkan
# device is usable; not added when the viewer is not built (TEXFILTER_VIEWER=OFF or no GLFW).
#   viewer_screenshot        view scenes/plane.toml for 5 frames, --screenshot not blank
#   viewer_split_screenshot  split screen (trilinear | hw-trilinear) at 320x180, not blank
#   viewer_hot_reload        a shader edited while the viewer runs: compile error reported as
#                            file:line with the previous shader kept, then the fix swapped in
#                            and seen in the last frame (needs glslang-dev; hot_reload.sh)
if(NOT TEXFILTER_BUILD_VIEWER) # set in the top-level CMakeLists.txt
  message(STATUS "viewer not built: viewer tests are not added")
  return()
endif()

add_executable(texfilter_check_image ${CMAKE_CURRENT_LIST_DIR}/check_image.cpp)
target_link_libraries(texfilter_check_image PRIVATE texfilter_core)

set(TEXFILTER_VIEWER_OUT ${CMAKE_BINARY_DIR}/tests/viewer)
# Each test gets its own X display range (-n base for xvfb-run -a) so that ctest -j does not race.
add_test(NAME viewer_screenshot
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_view.sh $<TARGET_FILE:texfilter> $<TARGET_FILE:texfilter_check_image>
          ${TEXFILTER_VIEWER_OUT}/plane.png 140 --scene scenes/plane.toml --frames 5
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME viewer_split_screenshot
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_view.sh $<TARGET_FILE:texfilter> $<TARGET_FILE:texfilter_check_image>
          ${TEXFILTER_VIEWER_OUT}/split.png 160 --scene scenes/plane.toml --width 320 --height 180
          --filter trilinear --split hw-trilinear --frames 3
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(viewer_split_screenshot PROPERTIES ENVIRONMENT "CHECK_ARGS=--size 320x180")
set(TEXFILTER_VIEWER_TESTS viewer_screenshot viewer_split_screenshot)

if(TEXFILTER_HOT_RELOAD)
  add_test(NAME viewer_hot_reload
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/hot_reload.sh $<TARGET_FILE:texfilter> $<TARGET_FILE:texfilter_check_image>
            ${TEXFILTER_VIEWER_OUT}/hot_reload 180
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  list(APPEND TEXFILTER_VIEWER_TESTS viewer_hot_reload)
endif()
set_tests_properties(${TEXFILTER_VIEWER_TESTS} PROPERTIES LABELS "gpu;viewer" SKIP_RETURN_CODE 77 TIMEOUT 180)
