#include "handloco/replay/robot_usage.hpp"

#include <algorithm>

namespace handloco {

void RobotUsage::add(const StepResult& step) {
  ++frames_;
  if (step.robot) {
    ++with_pose_;
    if (step.robot->stale) ++stale_;
    worst_age_s_ = std::max(worst_age_s_, step.robot->age_s);
  }
  if (step.homed) ++homes_;
  if (step.home_missed_robot) ++homes_missed_;
}

nlohmann::json RobotUsage::summary() const {
  return {{"source", source_},
          {"frames", frames_},
          {"frames_with_pose", with_pose_},
          {"stale_frames", stale_},
          {"frames_without_pose", frames_ - with_pose_},
          {"worst_age_s", worst_age_s_},
          {"homes", homes_},
          {"homes_missed_no_robot", homes_missed_}};
}

nlohmann::json RobotUsage::summary(const RobotLink& link) const {
  nlohmann::json out = summary();
  if (nlohmann::json costs = link.costs(); !costs.is_null()) out["costs"] = std::move(costs);
  return out;
}

}  // namespace handloco
