#pragma once
// The robot as the operator sees it (docs/robot.md): its footprint, a
// rectangle robot.footprint_length_m × robot.footprint_width_m lying at the
// base's height, and an arrow along its heading; the tool frame's axes (x red,
// y green, z blue) when the source gives a tool. A stale pose (older than
// robot.stale_ms) is drawn grey, axes too: seen, but not to be trusted.

#include <vector>

#include "handloco/robot/robot_pose.hpp"
#include "handloco/vulkan/hand_overlay.hpp"

namespace handloco::vulkan {

inline constexpr Rgb kRobotColor{40, 170, 255};   // a blue no mode, prompt, hand or marker uses
inline constexpr Rgb kRobotStaleColor{110, 110, 110};
inline constexpr float kToolAxisM = 0.15f;
inline constexpr float kRobotDotPx = 7.0f;

// The overlays (footprint and heading; then the tool's three axes, if any);
// empty when the base has no heading (its +X straight up or down).
std::vector<HandOverlay> make_robot_marker(const RobotObservation& robot, const RobotParams& params);

}  // namespace handloco::vulkan
