# report.cmake — the HTML report in a real browser (label "gpu;report"): test_report_page.py drives
# headless Chromium over the DevTools protocol (tools/headless.py) on the pages of a small compare
# and a small sequence, and on the page of an image-diff case made to fail. Skipped (exit 77) without chromium or
# without a Vulkan device. Included by tests/CMakeLists.txt after render.cmake.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME report_page
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/test_report_page.py
          --texfilter $<TARGET_FILE:texfilter> --render-case $<TARGET_FILE:texfilter_render_case>
          --out ${CMAKE_BINARY_DIR}/tests/report)
set_tests_properties(report_page PROPERTIES LABELS "gpu;report" SKIP_RETURN_CODE 77 TIMEOUT 300)
