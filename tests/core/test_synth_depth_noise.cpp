// Depth noise and compression (synth/tracker_noise.hpp): a single camera's
// weakest coordinate. Noise moves joints along stage Z only, more at the
// fingertips than at the knuckles; compression scales a frame's depth toward
// the wrist; both are off unless asked for.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "handloco/synth/gestures.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"
#include "handloco/synth/reference_hand.hpp"
#include "handloco/synth/skeleton.hpp"
#include "handloco/synth/tracker_noise.hpp"

namespace handloco::synth {
namespace {

HandFrame open_hand() {
  const Pose wrist{Eigen::Vector3d(0.2, 1.1, -0.35), Eigen::Quaterniond::Identity()};
  return place_hand(pose_right_hand(reference_skeleton(), canonical_pose(Family::Open)), wrist, Hand::Right, 0);
}

TEST(DepthNoise, MovesJointsAlongZOnlyAndTheTipsMost) {
  TrackerNoise noise = TrackerNoise::none();
  noise.depth_finger_sd_m = 0.01f;
  noise.depth_joint_sd_m = 0.0f;
  const HandFrame clean = open_hand();
  Rng rng(3);
  double tip_sq = 0.0, knuckle_sq = 0.0, first_sq = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    HandFrame f = clean;
    TrackerNoiseState(noise).apply(f, 0.0, rng);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(f.joints[j].position.x(), clean.joints[j].position.x());
      EXPECT_EQ(f.joints[j].position.y(), clean.joints[j].position.y());
      EXPECT_TRUE(f.joints[j].orientation.isApprox(clean.joints[j].orientation));
    }
    const auto dz = [&](Joint j) { return f[j].position.z() - clean[j].position.z(); };
    first_sq += dz(Joint::IndexProximal) * dz(Joint::IndexProximal);
    knuckle_sq += dz(Joint::IndexIntermediate) * dz(Joint::IndexIntermediate);
    tip_sq += dz(Joint::IndexTip) * dz(Joint::IndexTip);
  }
  EXPECT_EQ(first_sq, 0.0);  // a finger's first joint stays: the finger turns about it
  // Standard deviations: a third of it at the next joint, all of it at the tip.
  EXPECT_NEAR(std::sqrt(knuckle_sq / n), 0.01 / 3.0, 0.0005);
  EXPECT_NEAR(std::sqrt(tip_sq / n), 0.01, 0.0008);

  noise.depth_finger_sd_m = 0.0f;
  noise.depth_joint_sd_m = 0.002f;
  double wrist_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    HandFrame f = clean;
    TrackerNoiseState(noise).apply(f, 0.0, rng);
    const float dz = f[Joint::Wrist].position.z() - clean[Joint::Wrist].position.z();
    wrist_sq += dz * dz;
  }
  EXPECT_NEAR(std::sqrt(wrist_sq / n), 0.002, 0.0002);  // every joint its own
}

TEST(DepthNoise, CompressionScalesEachFramesDepthTowardTheWristByOneFactor) {
  TrackerNoise noise = TrackerNoise::none();
  noise.depth_compression = 0.5f;
  // a hand turned so that its fingers reach along stage Z (toward the camera)
  const Pose wrist{Eigen::Vector3d(0.2, 1.1, -0.35),
                   Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1.0, 0.3, 0.0).normalized()))};
  const HandFrame clean =
      place_hand(pose_right_hand(reference_skeleton(), canonical_pose(Family::Open)), wrist, Hand::Right, 0);
  const float wrist_z = clean[Joint::Wrist].position.z();
  Rng rng(5);
  float lowest = 1.0f, highest = 0.0f;
  for (int i = 0; i < 500; ++i) {
    HandFrame f = clean;
    TrackerNoiseState(noise).apply(f, 0.0, rng);
    const float scale = (f[Joint::IndexTip].position.z() - wrist_z) / (clean[Joint::IndexTip].position.z() - wrist_z);
    lowest = std::min(lowest, scale);
    highest = std::max(highest, scale);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(f.joints[j].position.x(), clean.joints[j].position.x());
      EXPECT_EQ(f.joints[j].position.y(), clean.joints[j].position.y());
      // one factor for the whole frame
      EXPECT_NEAR(f.joints[j].position.z() - wrist_z, scale * (clean.joints[j].position.z() - wrist_z), 1e-6f)
          << kJointNames[j];
    }
  }
  EXPECT_GE(lowest, 0.5f);
  EXPECT_LT(lowest, 0.52f);  // the range is used, not a fixed factor
  EXPECT_LE(highest, 1.0f + 1e-6f);
  EXPECT_GT(highest, 0.98f);
}

TEST(DepthNoise, IsOffByDefault) {
  const TrackerNoise noise;
  EXPECT_EQ(noise.depth_finger_sd_m, 0.0f);
  EXPECT_EQ(noise.depth_joint_sd_m, 0.0f);
  EXPECT_EQ(noise.depth_compression, 0.0f);
  TrackerNoise none = TrackerNoise::none();
  const HandFrame clean = open_hand();
  HandFrame f = clean;
  Rng rng(4);
  TrackerNoiseState(none).apply(f, 0.0, rng);
  for (std::size_t j = 0; j < kJointCount; ++j) EXPECT_EQ(f.joints[j].position, clean.joints[j].position);
}

}  // namespace
}  // namespace handloco::synth
