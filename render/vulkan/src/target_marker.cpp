#include "handloco/vulkan/target_marker.hpp"

namespace handloco::vulkan {

HandOverlay make_target_marker(const Eigen::Vector3f& world_point) {
  HandOverlay marker;
  marker.color = kTargetColor;
  marker.dot_px = kTargetDotPx;
  marker.joints.push_back(world_point);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3f arm = kTargetArmM * Eigen::Vector3f::Unit(axis);
    marker.bones.emplace_back(world_point - arm, world_point + arm);
  }
  return marker;
}

}  // namespace handloco::vulkan
