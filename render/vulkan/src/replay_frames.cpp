// Frames along a replayed trajectory (replay_frames.hpp).

#include "handloco/vulkan/replay_frames.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "handloco/vulkan/hand_overlay.hpp"
#include "handloco/vulkan/landing_marker.hpp"
#include "handloco/vulkan/robot_marker.hpp"
#include "handloco/vulkan/target_marker.hpp"

namespace handloco::vulkan {

Eigen::Isometry3f isometry(const Pose& pose) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.linear() = pose.orientation.normalized().cast<float>().toRotationMatrix();
  t.translation() = pose.position.cast<float>();
  return t;
}

ViewPose in_world(const Pose& world_from_tracking, const Pose& tracking_pose) {
  const Eigen::Quaterniond v = world_from_tracking.orientation.normalized();
  ViewPose out;
  out.position = (world_from_tracking.position + v * tracking_pose.position).cast<float>();
  out.orientation = (v * tracking_pose.orientation.normalized()).normalized().cast<float>();
  return out;
}

ViewPose eye_in_world(const StepResult& step, const Pose* head) {
  Pose eye;
  if (head != nullptr) {
    eye = *head;
  } else {
    eye.position = Eigen::Vector3d(0.0, kDefaultEyeHeightM, 0.0);
  }
  return in_world(step.view, eye);  // world-from-eye = world-from-tracking * tracking-from-eye
}

FrameDesc replay_frame_desc(const ReplayStep& step, const ReplayFrameOptions& options) {
  FrameDesc desc;
  desc.width = options.width;
  desc.height = options.height;
  desc.view = eye_in_world(step.step, step.head);
  desc.point_radius_m = options.point_radius_m;
  desc.edl = options.edl;
  desc.vignette = static_cast<float>(std::clamp(step.step.vignette, 0.0, 1.0));
  desc.background = Rgb{24, 26, 32};
  if (step.hand != nullptr) desc.hand = make_hand_overlay(*step.hand, step.step.mode, isometry(step.step.view));
  if (step.step.orbit_target) desc.marker = make_target_marker(step.step.orbit_target->cast<float>());
  if (step.step.teleport_marker) desc.landing = make_landing_marker(step.step.teleport_marker->cast<float>());
  if (step.step.robot) desc.robot = make_robot_marker(*step.step.robot, options.robot);
  desc.fade = static_cast<float>(std::clamp(step.step.fade, 0.0, 1.0));
  return desc;
}

ReplayFrameWriter::ReplayFrameWriter(Renderer& renderer, ReplayFrameOptions options)
    : renderer_(&renderer), options_(std::move(options)) {
  if (options_.every < 1) throw std::invalid_argument("replay frames: every must be >= 1");
  if (options_.width < 16 || options_.height < 16 || options_.width > 8192 || options_.height > 8192) {
    throw std::invalid_argument("replay frames: width and height must be 16..8192");
  }
}

void ReplayFrameWriter::operator()(const ReplayStep& step) {
  const std::int64_t index = steps_++;
  if (index % options_.every != 0) return;
  renderer_->draw(replay_frame_desc(step, options_));
  const std::vector<RgbImage> images = renderer_->read_back();
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(index));
  const std::filesystem::path path = options_.dir / name;
  write_png(images.front(), path);  // atomic: a temporary, then a rename
  files_.push_back(path);
  times_.push_back(step.t_ns);
}

}  // namespace handloco::vulkan
