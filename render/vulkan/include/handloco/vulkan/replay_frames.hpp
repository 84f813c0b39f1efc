#pragma once
// Frames along a replayed trajectory (`handloco replay --render`): every Nth step of a
// replay (core's ReplayOptions::on_step) drawn from the operator's eye, with the virtual
// hand in the mode's colour and the comfort vignette, to DIR/frame_<step>.png.
//
// Spaces (locomotion.hpp): the pipe's StepResult::view is V = world-from-tracking, where
// the tracking space sits in the virtual world. Everything the capture measured is in
// tracking space, so the eye is V * head and the hand's joints are V * joint: the same
// transform for both, which is why the hand stays where the operator holds it while the
// world moves past. The wrist itself is never fed back through V (locomotion.hpp's rule).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "handloco/replay/replay.hpp"
#include "handloco/robot/robot_pose.hpp"
#include "handloco/vulkan/renderer.hpp"

namespace handloco::vulkan {

// Without a head pose in the capture: a standing eye 1.6 m above the tracking origin, level.
inline constexpr float kDefaultEyeHeightM = 1.6f;

struct ReplayFrameOptions {
  std::filesystem::path dir;  // frames go to dir/frame_NNNNNN.png (NNNNNN: the step index)
  int every = 15;             // >= 1: render steps 0, every, 2 * every, ...
  int width = 640;
  int height = 360;
  float point_radius_m = 0.01f;
  bool edl = true;
  RobotParams robot;  // how a step's robot (StepResult::robot) is drawn: its footprint
};

// A pose (core's, double) as a float transform: how tracked points reach the world.
Eigen::Isometry3f isometry(const Pose& pose);
// world-from-tracking * a pose in tracking space, composed in double (as the pipe keeps V),
// as the renderer's view pose.
ViewPose in_world(const Pose& world_from_tracking, const Pose& tracking_pose);

// The eye in the world for a step: V * head, or V * (0, 1.6, 0) without a head.
ViewPose eye_in_world(const StepResult& step, const Pose* head);

// The frame for a step: that eye, the locomotion hand (if it has a frame) placed by V in
// the colour of step.mode, and step.vignette.
FrameDesc replay_frame_desc(const ReplayStep& step, const ReplayFrameOptions& options);

// The hook itself: counts steps, renders and writes (atomically) every Nth. Throws
// std::invalid_argument for every < 1 or a size outside 16..8192; write errors propagate
// (and end the replay without committing its outputs).
class ReplayFrameWriter {
 public:
  ReplayFrameWriter(Renderer& renderer, ReplayFrameOptions options);
  void operator()(const ReplayStep& step);

  const std::vector<std::filesystem::path>& files() const { return files_; }
  // The t_ns of each written frame, for a video's frame rate.
  const std::vector<std::int64_t>& times() const { return times_; }

 private:
  Renderer* renderer_;
  ReplayFrameOptions options_;
  std::int64_t steps_ = 0;
  std::vector<std::filesystem::path> files_;
  std::vector<std::int64_t> times_;
};

}  // namespace handloco::vulkan
