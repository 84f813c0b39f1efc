// Tracker noise (tracker_noise.hpp).

#include "handloco/synth/tracker_noise.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "handloco/hand/finger_chains.hpp"
#include "handloco/synth/random.hpp"

namespace handloco::synth {

namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

Eigen::Quaternionf small_rotation(double x, double y, double z) {
  const Eigen::Vector3f v(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  const float angle = v.norm();
  if (angle <= 0.0f) return Eigen::Quaternionf::Identity();
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, v / angle));
}

}  // namespace

void TrackerNoiseState::add_depth_noise(HandFrame& frame, Rng& rng) const {
  // Drawn fresh each frame: a single camera's depth error is not the
  // tracker's smoothed jitter.
  for (JointPose& joint : frame.joints) {
    joint.position.z() += static_cast<float>(rng.normal(0.0, noise_.depth_joint_sd_m));
  }
  for (const auto& chain : kFingerChains) {
    const double offset = rng.normal(0.0, noise_.depth_finger_sd_m);
    for (std::size_t k = 1; k < chain.size(); ++k) {
      frame[chain[k]].position.z() += static_cast<float>(offset * static_cast<double>(k) / 3.0);
    }
  }
}

void TrackerNoiseState::compress_depth(HandFrame& frame, Rng& rng) const {
  const float scale = static_cast<float>(rng.uniform(1.0 - noise_.depth_compression, 1.0));
  const float wrist_z = frame[Joint::Wrist].position.z();
  for (JointPose& joint : frame.joints) joint.position.z() = wrist_z + scale * (joint.position.z() - wrist_z);
}

void TrackerNoiseState::advance(double dt_s, Rng& rng) {
  // Ornstein-Uhlenbeck step with unit variance: x' = a x + sqrt(1 - a^2) n.
  double a = 0.0;
  if (started_ && noise_.correlation_time_s > 0.0f) a = std::exp(-dt_s / noise_.correlation_time_s);
  const double b = std::sqrt(1.0 - a * a);
  for (double& x : state_) x = a * x + b * rng.normal();
  started_ = true;
}

void TrackerNoiseState::apply(HandFrame& frame, double dt_s, Rng& rng) {
  advance(dt_s, rng);
  const double hp = noise_.hand_position_sd_m;
  const double ho = noise_.hand_orientation_sd_deg * kRadiansPerDegree;
  const double jp = noise_.joint_position_sd_m;
  const double jo = noise_.joint_orientation_sd_deg * kRadiansPerDegree;

  // The whole hand about its wrist.
  const Eigen::Vector3f wrist = frame[Joint::Wrist].position;
  const Eigen::Quaternionf turn = small_rotation(ho * state_[3], ho * state_[4], ho * state_[5]);
  const Eigen::Vector3f shift(static_cast<float>(hp * state_[0]), static_cast<float>(hp * state_[1]),
                              static_cast<float>(hp * state_[2]));
  for (std::size_t j = 0; j < kJointCount; ++j) {
    JointPose& joint = frame.joints[j];
    const double* s = &state_[6 + 6 * j];
    joint.position = turn * (joint.position - wrist) + wrist + shift +
                     Eigen::Vector3f(static_cast<float>(jp * s[0]), static_cast<float>(jp * s[1]),
                                     static_cast<float>(jp * s[2]));
    joint.orientation = (turn * joint.orientation * small_rotation(jo * s[3], jo * s[4], jo * s[5])).normalized();
  }

  // Drawn only when on, so that captures without them keep their draws.
  if (noise_.depth_compression > 0.0f) compress_depth(frame, rng);
  if (noise_.depth_joint_sd_m > 0.0f || noise_.depth_finger_sd_m > 0.0f) add_depth_noise(frame, rng);

  if (rng.chance(noise_.untracked_joints_rate)) {
    const std::size_t n = 1 + rng.index(4);
    for (std::size_t k = 0; k < n; ++k) {
      frame.joints[rng.index(kJointCount)].flags &=
          ~(location_flags::kPositionTracked | location_flags::kOrientationTracked);
    }
  }
  if (noise_.max_invalid_joints > 0 && rng.chance(noise_.invalid_joints_rate)) {
    const std::size_t n = 1 + rng.index(static_cast<std::size_t>(noise_.max_invalid_joints));
    for (std::size_t k = 0; k < n; ++k) {
      JointPose& joint = frame.joints[rng.index(kJointCount)];
      joint.flags = rng.chance(0.7) ? 0u : (location_flags::kPositionValid | location_flags::kPositionTracked);
    }
  }
}

void make_dropout(HandFrame& frame) {
  frame.active = false;
  for (JointPose& joint : frame.joints) joint = JointPose{};
}

}  // namespace handloco::synth
