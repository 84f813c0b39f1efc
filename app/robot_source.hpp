#pragma once
// `--robot SOURCE` of `handloco replay` and `handloco xr`: "ros" (ROS 1 tf2,
// ros/, in a build with HANDLOCO_WITH_ROS) or a robot trajectory file
// (core's robot_track.hpp). docs/robot.md.

#include <memory>
#include <string>

#include "handloco/io/input_error.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/robot/robot_track.hpp"
#ifdef HANDLOCO_HAVE_ROS
#include "handloco/ros/ros_robot_link.hpp"
#endif

namespace handloco::app {

inline constexpr const char* kRobotOptionHelp =
    "the robot: 'ros' (ROS 1 transforms robot.map_frame -> robot.base_frame [-> robot.tool_frame] through tf2, "
    "the view published back) or a robot trajectory CSV (t_s,x,y,z,qx,qy,qz,qw[,tool_...]); drawn with the "
    "view, recorded in trajectory.csv, the target of locomotion.home.target robot (docs/robot.md)";

inline std::shared_ptr<RobotLink> open_robot_source(const std::string& source, const PipelineParams& params) {
  if (source == "ros") {
#ifdef HANDLOCO_HAVE_ROS
    return handloco::ros::make_ros_robot_link(params.robot, params.map_axes);
#else
    throw InputError("--robot ros", 0,
                     "this handloco was built without ROS (HANDLOCO_WITH_ROS, Debian's ROS 1: scripts/setup --ros); "
                     "give a robot trajectory file instead");
#endif
  }
  return std::make_shared<RobotTrackLink>(RobotTrack::read(source), source, params.map_axes, params.robot.stale_ms);
}

}  // namespace handloco::app
