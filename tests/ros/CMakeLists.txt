# The live map from a ROS 1 robot, end to end with Debian's ROS (HANDLOCO_WITH_ROS, the `ros`
# preset, scripts/setup --ros; docs/live-map.md): roscore, a growing PointCloud2 on
# /rtabmap/cloud_map, pcl_ros's pointcloud_to_pcd writing each message as a PCD, and
# handloco's loader reading every one of them (check_live_map.sh).
set(count 5)
set(per_step 2000)
handloco_test_output(dir ros.live_map)

# The app following the map while it grows: `handloco xr --headless --cloud DIR --watch`
# against the replay runtime, paced in real time over a 60 s capture and stopped (SIGTERM,
# outputs committed) 3 s after the last map; check_live_map.sh then checks its
# `cloud: N points from FILE` lines: each swap to a larger map, the last to the full one.
set(watch_command "")
if(HANDLOCO_WITH_XR)
  set(watch_command --stop-after 3 -- bash ${CMAKE_CURRENT_SOURCE_DIR}/run_xr_watch.sh $<TARGET_FILE:handloco>
    ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json ${dir}/session.capture.csv ${dir}/xr ${dir}/live/maps)
endif()

add_test(NAME ros.live_map COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_live_map.sh
  --handloco $<TARGET_FILE:handloco> --script ${PROJECT_SOURCE_DIR}/scripts/ros-live-map
  --out ${dir} --count ${count} --points-per-step ${per_step} ${watch_command})
set_tests_properties(ros.live_map PROPERTIES LABELS ros TIMEOUT 300 FIXTURES_SETUP ros_live_map)

# The checks can fail: the same maps, expected to grow by another step, are refused.
add_test(NAME ros.live_map_check_catches_a_wrong_count COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_live_map.sh
  --handloco $<TARGET_FILE:handloco> --check ${dir}/live/maps --count ${count} --points-per-step 1000)
set_tests_properties(ros.live_map_check_catches_a_wrong_count PROPERTIES LABELS ros FIXTURES_REQUIRED ros_live_map
  PASS_REGULAR_EXPRESSION "\\(message 1\\): 2000 points, expected 1000")

# The robot in the map from ROS 1 (`--robot ros`, ros/, docs/robot.md).
# handloco_ros with no master: it refuses to start, within its timeout; the frame arithmetic of
# what it publishes (the link with a master is ros.robot_link's).
add_executable(test_ros_robot_link test_ros_robot_link.cpp)
target_link_libraries(test_ros_robot_link PRIVATE handloco::ros GTest::gtest GTest::gtest_main)
handloco_warnings(test_ros_robot_link)
gtest_discover_tests(test_ros_robot_link DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ros)

# End to end (check_robot_link.sh): roscore on a free port of its own (so these run beside
# ros.live_map and each other under ctest -j), a robot driving a known path on tf2, a listener
# for the view; `handloco xr --headless --robot ros` against the replay runtime, paced in real
# time over 8 s; check_robot_poses.py: the robot on every row is a published pose (to 1e-6),
# every view was received, as PoseStamped and TF. _stalled: the publisher stops for 3 s after
# 2 s: the app goes on, those rows are stale, the link's messages are not repeated.
if(HANDLOCO_WITH_XR)
  set(model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json)
  handloco_test_output(robot_dir ros.robot_link)
  add_test(NAME ros.robot_link COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_robot_link.sh
    --handloco $<TARGET_FILE:handloco> --model ${model} --out ${robot_dir})
  set_tests_properties(ros.robot_link PROPERTIES LABELS ros TIMEOUT 180 FIXTURES_SETUP ros_robot_link)
  handloco_test_output(stalled_dir ros.robot_link_stalled)
  add_test(NAME ros.robot_link_stalled COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_robot_link.sh
    --handloco $<TARGET_FILE:handloco> --model ${model} --out ${stalled_dir} --stall-after 2 --stall-for 3)
  set_tests_properties(ros.robot_link_stalled PROPERTIES LABELS ros TIMEOUT 180)

  # The checks can fail: the same run read as if the map were y-up is refused.
  add_test(NAME ros.robot_link_check_catches_wrong_axes COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/check_robot_poses.py --trajectory ${robot_dir}/xr/trajectory.csv
    --published ${robot_dir}/published.csv --views ${robot_dir}/views.csv --axes y_up)
  set_tests_properties(ros.robot_link_check_catches_wrong_axes PROPERTIES LABELS ros FIXTURES_REQUIRED ros_robot_link
    PASS_REGULAR_EXPRESSION "rows' robot poses differ from the published ones")
endif()
