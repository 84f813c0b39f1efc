#include "handloco/replay/robot_usage.hpp"

#include <algorithm>
#include <iostream>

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

RobotSession::RobotSession(std::shared_ptr<RobotLink> link) : link_(std::move(link)), usage_(link_->name()) {}

const RobotObservation* RobotSession::observe(std::int64_t t_ns) {
  if (!start_ns_) start_ns_ = t_ns;
  session_ns_ = t_ns - *start_ns_;
  seen_ = link_->observe(session_ns_);
  if (const std::string message = link_->take_message(); !message.empty()) std::cerr << message << '\n';
  return seen_ ? &*seen_ : nullptr;
}

void RobotSession::stepped(const StepResult& step, const Pose* head) {
  link_->publish_view(session_ns_, step.view, head);
  usage_.add(step);
}

nlohmann::json RobotSession::summary() const {
  nlohmann::json out = usage_.summary();
  if (nlohmann::json costs = link_->costs(); !costs.is_null()) out["costs"] = std::move(costs);
  return out;
}

}  // namespace handloco
