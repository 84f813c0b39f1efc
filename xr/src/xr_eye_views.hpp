#pragma once
// Where the eyes are: xrLocateViews in the tracking space at the frame's display time,
// then carried into the virtual world by the locomotion's view V = world-from-tracking
// (StepResult::view), exactly as the head and hands are (replay_frames.hpp's rule).

#include <array>
#include <vector>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/vulkan/camera.hpp"
#include "openxr_vulkan.hpp"

namespace handloco::xr {

struct LocatedEyes {
  std::array<XrView, 2> views{};  // left, right
  bool valid = false;             // both poses' position and orientation valid
};

LocatedEyes locate_eyes(XrSession session, XrSpace tracking, XrTime time);

// world-from-eye = V * tracking-from-eye, with each eye's own field of view.
std::vector<vulkan::EyeView> eyes_in_world(const LocatedEyes& eyes, const Pose& world_from_tracking);

}  // namespace handloco::xr
