include(GoogleTest)
include(TestCases.cmake)  # each test's own output folder, handloco_cli_case
# Helpers shared by the suites (tests/support): reading PNGs back.
add_library(handloco_test_support STATIC support/png_reader.cpp)
target_link_libraries(handloco_test_support PUBLIC handloco::core)
target_include_directories(handloco_test_support SYSTEM PRIVATE ${HANDLOCO_STB_INCLUDE_DIRS})
handloco_warnings(handloco_test_support)

# ../shared holds real recordings; tests that need it skip (with a message) when it is absent.
get_filename_component(HANDLOCO_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# handloco_test(name source...): one GoogleTest executable per concept.
function(handloco_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE handloco::core GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HANDLOCO_SHARED_DIR="${HANDLOCO_SHARED_DIR}"
    HANDLOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  handloco_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)  # a cross build lists them under Wine, slower under load
endfunction()

# The core suite: tests/core/test_NAME.cpp, one executable test_NAME each, by stage.
set(core_tests
  capture utf8_path environment layouts label_schedule model_file import_common import_mediapipe import_handywork  # hand, io, import
  locomotion pipeline replay_hook gesture_filter one_euro comfort collision home config cpu_kernels  # pipe
  floor ground teleport                                                                        # pipe: with a map
  robot                                                                                        # robot: its file, home to it
  locomotion_properties plot trajectory_plot gesture_metrics metrics trainer                   # replay, learn
  operating_point calibration real_data_targets safeguards interlock                            # learn: eval's figures
  replay_metrics                                                                               # replay: summary.json
  synth_calibration synth_kinematics synth_gestures synth_sequence synth_features synth_realism synth_realism_asl synth_depth_noise  # synth
  measured_hand relabel                                                                        # synth: the label rule on joints
  derived_orientations)                                                                        # synth: positions -> orientations
foreach(name IN LISTS core_tests)
  handloco_test(test_${name} core/test_${name}.cpp)
endforeach()
# Those that also check "no allocation per frame" (support/allocation_counter.hpp).
foreach(name IN ITEMS features position_features mlp point_index orbit)
  handloco_test(test_${name} core/test_${name}.cpp support/allocation_counter.cpp)
endforeach()
handloco_test(test_fuzz_regressions fuzz/test_fuzz_regressions.cpp fuzz/fuzz_core_entries.cpp fuzz/fuzz_scratch_file.cpp)
target_include_directories(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)

add_subdirectory(cli)
add_subdirectory(app)  # app/'s platform seams (run_program.hpp)
# The structure checks read the source tree and the registered tests' command lines, which
# are the same on every platform; a cross build leaves them to the native one.
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(structure)
endif()
if(HANDLOCO_WITH_RENDER)
  add_subdirectory(render)
endif()
# The Windows build's test harness (cmake/windows/wine-run).
if(CMAKE_CROSSCOMPILING)
  add_subdirectory(windows)
endif()
# The native builds' xr tests are added by xr/ (tests/xr); the Windows build's run under Wine.
if(HANDLOCO_WITH_XR AND CMAKE_CROSSCOMPILING)
  add_subdirectory(xr/windows)
endif()
# Debian's ROS 1 end to end (roscore, pointcloud_to_pcd): only where it is installed (scripts/setup --ros).
if(HANDLOCO_WITH_ROS)
  add_subdirectory(ros)
endif()
