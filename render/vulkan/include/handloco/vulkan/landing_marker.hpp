#pragma once
// The armed teleport's landing spot as the operator sees it: a ring lying on
// the floor where the eye will land, a dot at its centre and a short post up
// from it (so a spot far along the floor, seen edge-on, still shows), in a
// violet no mode, prompt, hand or the orbit target uses
// (locomotion.teleport; core/include/handloco/pipe/teleport.hpp).

#include <Eigen/Core>

#include "handloco/vulkan/hand_overlay.hpp"

namespace handloco::vulkan {

inline constexpr Rgb kLandingColor{200, 90, 255};  // violet
inline constexpr float kLandingRingM = 0.3f;       // the ring's radius: about a person's footprint
inline constexpr float kLandingPostM = 0.4f;
inline constexpr int kLandingSegments = 32;
inline constexpr float kLandingDotPx = 9.0f;

// The marker at `floor_point` (world space, +Y up).
HandOverlay make_landing_marker(const Eigen::Vector3f& floor_point);

}  // namespace handloco::vulkan
