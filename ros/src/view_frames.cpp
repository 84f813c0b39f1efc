#include "handloco/ros/view_frames.hpp"

#include <algorithm>

namespace handloco::ros {

Pose view_in_map(const Pose& view, MapAxes axes) {
  // world_from_map is a pure rotation: its inverse is its conjugate.
  const Eigen::Quaterniond map_from_world = world_from_map(axes).orientation.conjugate();
  return Pose{map_from_world * view.position, (map_from_world * view.orientation).normalized()};
}

void SessionClock::anchor(std::int64_t ros_now_ns, std::int64_t session_ns) {
  if (anchored_) return;
  anchor_ns_ = ros_now_ns - session_ns;
  anchored_ = true;
}

double age_s(std::int64_t frame_ros_ns, std::int64_t stamp_ns) {
  return static_cast<double>(std::max<std::int64_t>(0, frame_ros_ns - stamp_ns)) * 1e-9;
}

}  // namespace handloco::ros
