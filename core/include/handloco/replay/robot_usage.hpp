#pragma once
// summary.json's `robot` object: how the frames of a session saw the robot
// (robot_link.hpp), the same in `handloco replay` and `handloco xr`.

#include <cstdint>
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
  // The summary with the link's costs (RobotLink::costs) under "costs" when it has any.
  nlohmann::json summary(const RobotLink& link) const;

 private:
  std::string source_;
  std::int64_t frames_ = 0;
  std::int64_t with_pose_ = 0;
  std::int64_t stale_ = 0;
  std::int64_t homes_ = 0;
  std::int64_t homes_missed_ = 0;
  double worst_age_s_ = 0.0;
};

}  // namespace handloco
