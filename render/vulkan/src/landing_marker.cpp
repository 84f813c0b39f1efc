#include "handloco/vulkan/landing_marker.hpp"

#include <cmath>
#include <numbers>

namespace handloco::vulkan {

HandOverlay make_landing_marker(const Eigen::Vector3f& floor_point) {
  HandOverlay marker;
  marker.color = kLandingColor;
  marker.dot_px = kLandingDotPx;
  // Lifted 1 cm so the ring is not lost in the floor's own points.
  const Eigen::Vector3f centre = floor_point + Eigen::Vector3f(0.0f, 0.01f, 0.0f);
  marker.joints.push_back(centre);
  const auto on_ring = [&](int k) {
    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / kLandingSegments;
    return Eigen::Vector3f(centre + kLandingRingM * Eigen::Vector3f(std::cos(a), 0.0f, std::sin(a)));
  };
  for (int k = 0; k < kLandingSegments; ++k) marker.bones.emplace_back(on_ring(k), on_ring(k + 1));
  marker.bones.emplace_back(centre, centre + Eigen::Vector3f(0.0f, kLandingPostM, 0.0f));
  return marker;
}

}  // namespace handloco::vulkan
