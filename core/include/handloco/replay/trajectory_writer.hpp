#pragma once
// trajectory.csv: one row per frame of the locomotion hand, as `handloco replay`
// writes it. Frames the classifier could not see (hand inactive, joints invalid)
// leave `gesture` and the probabilities empty: they were not classified.
// `collision` is 1 on a frame whose view collision or tether changed, `home` 1
// on the frame the home gesture fired; target_x/y/z is the world point the
// rotation orbits (locomotion.rotation_pivot = pointed), empty when it turns
// about the head; `teleport` is 1 on the frame a teleport landed the eye,
// `ground` 1 on a frame whose eye height followed the floor under it
// (locomotion.ground; 0 when off or held over a gap).
// With a robot source (`--robot`), kTrajectoryRobotColumns follow: the robot
// pose the frame used (robot_link.hpp), in the world frame like view_*:
// its stamp on the source's clock, its age at the frame, 1 if stale, the
// base's and the tool's poses; all empty on a frame without a robot, the tool's
// empty without a tool.

#include <filesystem>
#include <string>
#include <vector>

#include "handloco/io/atomic_file.hpp"
#include "handloco/pipe/pipeline.hpp"

namespace handloco {

inline constexpr std::string_view kTrajectoryHeader =
    "t_ns,hand,gesture,p_fist,p_pointing,p_unknown,mode,view_px,view_py,view_pz,view_qx,view_qy,"
    "view_qz,view_qw,collision,home,target_x,target_y,target_z,teleport,ground";

inline constexpr std::string_view kTrajectoryRobotColumns =
    "robot_stamp_ns,robot_age_s,robot_stale,robot_x,robot_y,robot_z,robot_qx,robot_qy,robot_qz,robot_qw,"
    "tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw";

class TrajectoryWriter {
 public:
  // with_robot: the robot columns too.
  TrajectoryWriter(const std::filesystem::path& path, std::vector<std::string> class_names, bool with_robot = false);
  void write(std::int64_t t_ns, Hand hand, const StepResult& step);
  // Renames the finished file into place; without it nothing appears at the path.
  void commit() { file_.commit(); }

 private:
  AtomicOutputFile file_;
  std::vector<std::string> class_names_;
  bool with_robot_;
  std::string line_;
};

}  // namespace handloco
