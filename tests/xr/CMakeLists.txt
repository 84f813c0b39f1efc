# xr/ tests: the replay runtime's interpolation (no OpenXR), and the real
# `handloco xr --headless` through Debian's loader against the replay runtime,
# with the core validation layer on.

add_executable(test_replay_timeline test_replay_timeline.cpp)
target_link_libraries(test_replay_timeline PRIVATE handloco_replay_timeline GTest::gtest GTest::gtest_main)
target_compile_definitions(test_replay_timeline PRIVATE HANDLOCO_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
handloco_warnings(test_replay_timeline)
gtest_discover_tests(test_replay_timeline DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# The real binary through the real loader. The runtime and `handloco` must be
# built first: the test depends on both targets.
add_executable(test_xr_headless test_xr_headless.cpp xr_run.cpp)
target_link_libraries(test_xr_headless PRIVATE handloco::core GTest::gtest GTest::gtest_main)
add_dependencies(test_xr_headless handloco handloco_replay_runtime)
get_filename_component(xr_layer_path ${HANDLOCO_XR_LAYER_MANIFEST} DIRECTORY)
target_compile_definitions(test_xr_headless PRIVATE
  HANDLOCO_EXE="$<TARGET_FILE:handloco>"
  HANDLOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HANDLOCO_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
  HANDLOCO_REPLAY_RUNTIME_JSON="${PROJECT_BINARY_DIR}/xr/replay_runtime/handloco_replay_runtime.json"
  HANDLOCO_XR_LAYER_PATH="${xr_layer_path}")
handloco_warnings(test_xr_headless)
# Each case runs `handloco` once or twice (well under a second each); the
# timeout catches a hang in the frame loop.
gtest_discover_tests(test_xr_headless DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 RUN_SERIAL ON)
