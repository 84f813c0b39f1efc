#pragma once
// The robot through a session's frames, the same in `handloco replay` and
// `handloco xr` (robot_link.hpp): RobotSession observes the link before each
// step and sends the step's view back after it; RobotUsage counts what the
// frames saw, for summary.json's `robot` object.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "handloco/pipe/pipeline.hpp"
#include "handloco/robot/robot_link.hpp"

namespace handloco {

class RobotUsage {
 public:
  explicit RobotUsage(std::string source) : source_(std::move(source)) {}
  void add(const StepResult& step);
  // {source, frames, frames_with_pose, stale_frames, frames_without_pose, worst_age_s, homes_to_robot, homes_missed}
  nlohmann::json summary() const;

 private:
  std::string source_;
  std::int64_t frames_ = 0;
  std::int64_t with_pose_ = 0;
  std::int64_t stale_ = 0;
  std::int64_t homes_ = 0;
  std::int64_t homes_missed_ = 0;
  double worst_age_s_ = 0.0;
};

class RobotSession {
 public:
  explicit RobotSession(std::shared_ptr<RobotLink> link);
  // Before the step at t_ns (the frame clock; the first call starts the robot's
  // clock, robot_link.hpp's session_ns): the robot the step is told of, valid
  // until the next call; null: none. The link's messages go to stderr.
  const RobotObservation* observe(std::int64_t t_ns);
  // After that step: its view back to the link (head in tracking space, may be null), the step counted.
  void stepped(const StepResult& step, const Pose* head);
  // RobotUsage's summary, with the link's costs (RobotLink::costs) under "costs" when it has any.
  nlohmann::json summary() const;

 private:
  std::shared_ptr<RobotLink> link_;
  RobotUsage usage_;
  std::optional<std::int64_t> start_ns_;
  std::int64_t session_ns_ = 0;
  std::optional<RobotObservation> seen_;
};

}  // namespace handloco
