#pragma once
// The robot in the map (docs/robot.md): where its base stands and, when the
// source gives one, its tool (the suction gripper), as a pose source reports
// them (robot_link.hpp: a robot trajectory file here in core, ROS tf2 in ros/).
//
// Frames. A source gives poses in the map's frame, the frame the point cloud
// is in; map.axes says how that frame sits in handloco's world (OpenXR's: +Y
// up): `y_up` (the same, as the bundled scenes) or `z_up` (ROS REP 103,
// RTAB-Map's `map`: x forward, y left, z up; world = (−y, z, −x)). The cloud
// and the robot are turned alike, so they stay together. The base's own +X is its heading (REP 103
// again, whatever the map's axes): the footprint is drawn and home-to-robot
// looks along that axis laid flat on the world's floor.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "handloco/hand/hand_frame.hpp"

namespace handloco {

enum class MapAxes : std::uint8_t { YUp, ZUp };
std::string_view map_axes_name(MapAxes axes);  // "y_up", "z_up"
std::optional<MapAxes> map_axes_from_name(std::string_view name);

// World-from-map for the map's axes (a pure rotation).
Pose world_from_map(MapAxes axes);

struct RobotPose {
  std::int64_t stamp_ns = 0;  // the pose's own time on its source's clock (a file's t_s, ROS time)
  Pose base;                  // world-from-base
  std::optional<Pose> tool;   // world-from-tool; nullopt: no tool frame
};

// What a step is told about the robot.
struct RobotObservation {
  RobotPose pose;
  double age_s = 0.0;  // >= 0: how old the pose is at this step
  bool stale = false;  // older than robot.stale_ms: drawn greyed
};

// Config: robot.* (docs/robot.md). The frame and topic names are for the ROS
// source (ros/); core only carries them.
struct RobotParams {
  std::string map_frame = "map";         // the fixed frame the pose is looked up in
  std::string base_frame = "base_link";  // the robot's base
  std::string tool_frame;                // empty: no tool
  double stale_ms = 500.0;               // > 0: a pose older than this is stale
  double footprint_length_m = 0.8;       // > 0: along the heading
  double footprint_width_m = 0.6;        // > 0
  std::string view_frame = "handloco_view";  // the published view's child frame (map -> it)
  std::string view_topic = "/handloco/view"; // geometry_msgs/PoseStamped of the same
};

// Throws std::invalid_argument for an empty frame name, a bad number or topic.
void validate(const RobotParams& params);

// The heading: the base's +X laid flat on the world's floor (unit, y = 0);
// nullopt when the base's +X points straight up or down.
std::optional<Eigen::Vector3d> robot_heading(const Pose& base);

}  // namespace handloco
