// Head and wrist poses in stage space (arm_pose.hpp).

#include "handloco/synth/arm_pose.hpp"

#include <array>
#include <numbers>

#include "handloco/synth/random.hpp"

namespace handloco::synth {

namespace {

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis));
}

}  // namespace

Pose sample_head(Rng& rng) {
  Pose head;
  head.position = Eigen::Vector3d(rng.uniform(-0.05, 0.05), kStandingEyeHeight + rng.uniform(-0.1, 0.1),
                                  rng.uniform(-0.05, 0.05));
  head.orientation = about(Eigen::Vector3d::UnitY(), rng.uniform(-15.0, 15.0)) *
                     about(Eigen::Vector3d::UnitX(), rng.uniform(-25.0, 5.0));  // looking ahead or down at the hands
  return head;
}

ArmPose sample_arm_pose(Rng& rng) {
  const std::array<double, 3> roll = {0.4, 0.4, 0.2};
  const std::array<double, 2> pitch = {0.7, 0.3};
  return {static_cast<ForearmRoll>(rng.weighted(roll)), static_cast<HandPitch>(rng.weighted(pitch))};
}

Eigen::Quaterniond sample_wrist_orientation(const ArmPose& arm, Rng& rng) {
  // Roll about the forearm (the wrist's Z): turning a right hand's thumb up
  // is a negative turn about +Z (it takes -X, the thumb side, to +Y).
  const double roll_centre = arm.roll == ForearmRoll::PalmDown ? 0.0 : (arm.roll == ForearmRoll::Sideways ? -90.0 : -180.0);
  const double roll = roll_centre + rng.uniform(-20.0, 20.0);
  // Pitch about the stage's X: negative tips the fingers down.
  const double pitch = arm.pitch == HandPitch::Forward ? rng.uniform(-15.0, 20.0) : rng.uniform(-70.0, -35.0);
  // Yaw about the vertical: positive turns a right hand's fingers toward the midline.
  const double yaw = rng.uniform(-20.0, 35.0);
  const double flexion = rng.uniform(-15.0, 15.0);  // the wrist itself, about its X
  const double deviation = rng.uniform(-10.0, 10.0);  // and about its Y
  return (about(Eigen::Vector3d::UnitY(), yaw) * about(Eigen::Vector3d::UnitX(), pitch) *
          about(Eigen::Vector3d::UnitZ(), roll) * about(Eigen::Vector3d::UnitX(), flexion) *
          about(Eigen::Vector3d::UnitY(), deviation))
      .normalized();
}

Eigen::Vector3d sample_wrist_position(const Pose& head, Rng& rng, const ReachVolume& reach) {
  return head.position + Eigen::Vector3d(rng.uniform(reach.min.x(), reach.max.x()),
                                         rng.uniform(reach.min.y(), reach.max.y()),
                                         rng.uniform(reach.min.z(), reach.max.z()));
}

Pose sample_wrist(const Pose& head, Rng& rng, const ReachVolume& reach) {
  Pose wrist;
  const ArmPose arm = sample_arm_pose(rng);
  wrist.orientation = sample_wrist_orientation(arm, rng);
  wrist.position = sample_wrist_position(head, rng, reach);
  return wrist;
}

}  // namespace handloco::synth
