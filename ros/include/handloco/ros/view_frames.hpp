#pragma once
// The frame arithmetic of the ROS link (ros_robot_link.hpp), without ROS:
// what goes out for a view, and the session clock's mapping to ROS time.

#include <cstdint>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/robot/robot_pose.hpp"

namespace handloco::ros {

// Map-from-tracking for a view (world-from-tracking): world_from_map(axes)'s
// inverse in front of it, position and orientation (unit quaternion).
Pose view_in_map(const Pose& view, MapAxes axes);

// The session clock anchored to ROS time (ros_robot_link.hpp, "Time").
class SessionClock {
 public:
  bool anchored() const { return anchored_; }
  // The first call fixes anchor = ros_now_ns - session_ns; later ones keep it.
  void anchor(std::int64_t ros_now_ns, std::int64_t session_ns);
  // anchor + session_ns (anchored() must hold).
  std::int64_t ros_ns(std::int64_t session_ns) const { return anchor_ns_ + session_ns; }

 private:
  bool anchored_ = false;
  std::int64_t anchor_ns_ = 0;
};

// How old a pose stamped stamp_ns is at frame_ros_ns, in seconds (never below 0).
double age_s(std::int64_t frame_ros_ns, std::int64_t stamp_ns);

}  // namespace handloco::ros
