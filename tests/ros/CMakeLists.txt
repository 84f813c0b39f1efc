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
