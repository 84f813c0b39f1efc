#pragma once
// A robot trajectory file (docs/robot.md, "Robot trajectory file"): the robot
// a replay or a test sees, as a ROS source would give it.
//
//   t_s,x,y,z,qx,qy,qz,qw[,tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw]
//
// One header line naming the columns (8, or 15 with the tool), then one row
// per sample: t_s the sample's time in seconds since the session's first
// frame, strictly increasing; the base's and the tool's poses in the map's
// frame (map.axes), quaternions x y z w of unit length within 1e-3
// (normalised). Lines starting with `#` are comments. Every fault is an
// InputError naming the file and line.
//
// A frame sees the latest sample at or before it (as a live source sees the
// latest transform), its age the difference; before the first sample there
// is no robot.

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "handloco/robot/robot_link.hpp"

namespace handloco {

class RobotTrack {
 public:
  static RobotTrack read(const std::filesystem::path& path);
  static RobotTrack read(std::istream& in, const std::string& display_name);
  // Samples already checked (increasing stamps; unit quaternions), e.g. made by a test.
  static RobotTrack from_samples(std::vector<RobotPose> samples, bool has_tool);

  // The pose (map frame, stamp_ns = its t_s) a frame at session_ns sees; nullopt before the first sample.
  const RobotPose* at(std::int64_t session_ns) const;
  const std::vector<RobotPose>& samples() const { return samples_; }
  bool has_tool() const { return has_tool_; }

 private:
  std::vector<RobotPose> samples_;
  bool has_tool_ = false;
};

// The file as a RobotLink: map.axes applied, stale after stale_ms.
class RobotTrackLink final : public RobotLink {
 public:
  RobotTrackLink(RobotTrack track, std::string path, MapAxes axes, double stale_ms);
  std::optional<RobotObservation> observe(std::int64_t session_ns) override;
  std::string name() const override { return "file:" + path_; }

 private:
  RobotTrack track_;
  std::string path_;
  MapAxes axes_;
  double stale_ms_;
};

// A map-frame pose to the world (world_from_map(axes) * pose).
RobotPose robot_to_world(const RobotPose& in_map, MapAxes axes);

}  // namespace handloco
