#pragma once
// Where the app gets the robot from and sends the operator's view to
// (`--robot SOURCE`): a robot trajectory file (robot_track.hpp) or ROS 1 tf2
// (ros/, built where Debian's ROS is found). The frame loop calls both every
// frame, so neither may block: a live source looks up off the frame thread
// and hands over its latest result.

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "handloco/robot/robot_pose.hpp"

namespace handloco {

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  // The robot as known on the frame at session_ns (the frame's time since the
  // session's first frame, on the frame clock): in world coordinates (map.axes
  // applied), its age at that frame; nullopt: none yet (or none any more).
  virtual std::optional<RobotObservation> observe(std::int64_t session_ns) = 0;
  // The view shown on that frame (world-from-tracking, as trajectory.csv's
  // view_*) and the head in tracking space (null: unknown), for the robot's
  // stack. The file source keeps nothing.
  virtual void publish_view(std::int64_t session_ns, const Pose& view, const Pose* head) {
    (void)session_ns, (void)view, (void)head;
  }
  // A line for the user when the robot is missing on the last observe() (once
  // per absence: the source says when it is back); empty: nothing to say.
  virtual std::string take_message() { return {}; }
  // What the summary calls the source ("file:PATH", "ros").
  virtual std::string name() const = 0;
  // The source's own costs for summary.json's robot.costs (the ROS link's lookup
  // and frame-thread times); null: none to report.
  virtual nlohmann::json costs() const { return nullptr; }
};

}  // namespace handloco
