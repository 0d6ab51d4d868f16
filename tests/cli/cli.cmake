# cli.cmake — the command line against hostile input (docs/testing.md, "Hostile input"). Included
# by tests/CMakeLists.txt.
#   cli.hostile    hostile.sh: huge image headers, special files, NaN options, degenerate cameras,
#                  device memory, compare's all-or-nothing publishing (label gpu, cli)
#   cli.full_disk  full_disk.sh: outputs on a 256 KiB tmpfs fail with exit 1 and leave nothing
#                  (skipped, 77, where the test may not mount)
#   cli.fuzz       texfilter_fuzz_cli: mutated shipped scenes through render and compare
#   unit.guard     runGuarded: an escaping exception is exit 1 with a message (label unit)
add_test(NAME cli.hostile COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/hostile.sh $<TARGET_FILE:texfilter> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.full_disk COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/full_disk.sh $<TARGET_FILE:texfilter> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.hostile cli.full_disk PROPERTIES LABELS "gpu;cli" SKIP_RETURN_CODE 77 TIMEOUT 360)

# The fuzz driver holds texfilter's command line (main.cpp without its main) and forks per mutant.
add_executable(texfilter_fuzz_cli ${CMAKE_CURRENT_LIST_DIR}/../fuzz/fuzz_cli.cpp
  ${PROJECT_SOURCE_DIR}/host/commands/main.cpp ${PROJECT_SOURCE_DIR}/host/commands/viewer_none.cpp)
target_link_libraries(texfilter_fuzz_cli PRIVATE texfilter_commands)
target_compile_definitions(texfilter_fuzz_cli PRIVATE TEXFILTER_NO_MAIN=1)
# Seed and count: TEXFILTER_FUZZ_SEED / TEXFILTER_FUZZ_COUNT in the environment override them.
set(TEXFILTER_FUZZ_COUNT 300 CACHE STRING "mutants per run of the cli.fuzz test")
add_test(NAME cli.fuzz COMMAND texfilter_fuzz_cli ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/fuzz
  --count ${TEXFILTER_FUZZ_COUNT} --jobs 2)
set_tests_properties(cli.fuzz PROPERTIES LABELS "gpu;cli;fuzz" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)

add_executable(texfilter_command_tests ${CMAKE_CURRENT_LIST_DIR}/test_guard.cpp)
target_link_libraries(texfilter_command_tests PRIVATE texfilter_commands GTest::gtest_main)
gtest_discover_tests(texfilter_command_tests TEST_PREFIX unit. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
