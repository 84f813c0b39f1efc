#include "handloco/vulkan/robot_marker.hpp"

namespace handloco::vulkan {

std::vector<HandOverlay> make_robot_marker(const RobotObservation& robot, const RobotParams& params) {
  std::vector<HandOverlay> overlays;
  const std::optional<Eigen::Vector3d> heading = robot_heading(robot.pose.base);
  if (!heading) return overlays;
  const Eigen::Vector3f forward = heading->cast<float>();
  const Eigen::Vector3f left = Eigen::Vector3f::UnitY().cross(forward);
  // Lifted 1 cm so the outline is not lost in the floor's own points.
  const Eigen::Vector3f centre = robot.pose.base.position.cast<float>() + Eigen::Vector3f(0.0f, 0.01f, 0.0f);
  const float half_l = 0.5f * static_cast<float>(params.footprint_length_m);
  const float half_w = 0.5f * static_cast<float>(params.footprint_width_m);

  HandOverlay body;
  body.color = robot.stale ? kRobotStaleColor : kRobotColor;
  body.dot_px = kRobotDotPx;
  body.joints.push_back(centre);
  const Eigen::Vector3f corners[4] = {centre + half_l * forward + half_w * left, centre - half_l * forward + half_w * left,
                                      centre - half_l * forward - half_w * left, centre + half_l * forward - half_w * left};
  for (int i = 0; i < 4; ++i) body.bones.emplace_back(corners[i], corners[(i + 1) % 4]);
  // The heading: an arrow from the centre to a little past the front edge.
  const Eigen::Vector3f tip = centre + (half_l + 0.25f) * forward;
  body.bones.emplace_back(centre, tip);
  body.bones.emplace_back(tip, tip - 0.15f * forward + 0.1f * left);
  body.bones.emplace_back(tip, tip - 0.15f * forward - 0.1f * left);
  overlays.push_back(std::move(body));

  if (robot.pose.tool) {
    const Eigen::Vector3f origin = robot.pose.tool->position.cast<float>();
    const Eigen::Matrix3f axes = robot.pose.tool->orientation.toRotationMatrix().cast<float>();
    const Rgb colors[3] = {{230, 50, 50}, {60, 210, 80}, {60, 90, 255}};
    for (int a = 0; a < 3; ++a) {
      HandOverlay axis;
      axis.color = robot.stale ? kRobotStaleColor : colors[a];
      axis.bones.emplace_back(origin, origin + kToolAxisM * axes.col(a));
      overlays.push_back(std::move(axis));
    }
  }
  return overlays;
}

}  // namespace handloco::vulkan
