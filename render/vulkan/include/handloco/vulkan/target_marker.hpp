#pragma once
// The orbit target as the operator sees it: a dot on the picked map point and
// a small three-axis cross through it, in a colour no mode or prompt uses, so
// that while pointing turns the view it is plain which point it turns about
// (locomotion.rotation_pivot = pointed; core/include/handloco/pipe/orbit.hpp).

#include <Eigen/Core>

#include "handloco/vulkan/hand_overlay.hpp"

namespace handloco::vulkan {

inline constexpr Rgb kTargetColor{0, 220, 255};  // cyan
inline constexpr float kTargetArmM = 0.05f;      // each arm of the cross, from the point
inline constexpr float kTargetDotPx = 11.0f;

// The marker at `world_point` (world space, as the overlays are).
HandOverlay make_target_marker(const Eigen::Vector3f& world_point);

}  // namespace handloco::vulkan
