// Orientations from positions: exact on the reference hand, equivariant under
// rigid motions and the left/right mirror, and measured against the real Quest
// poses, which carry the tracker's own orientations. Prints the per-joint
// table docs/importers.md quotes:
//   ctest --test-dir build/<dir> -R DerivedOrientations -V

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/shared_data.hpp"
#include "handloco/synth/derived_orientations.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_deg(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  const double dot = std::min(1.0, static_cast<double>(std::abs(a.normalized().dot(b.normalized()))));
  return 2.0 * std::acos(dot) * 180.0 / kPi;
}

// What a position-only source delivers of a full frame: the 21 joints it has,
// positions only (flags kPositionValid | kPositionTracked, identity orientation).
HandFrame positions_only(const HandFrame& full) {
  HandFrame out = full;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    JointPose& joint = out.joints[i];
    joint.orientation = Eigen::Quaternionf::Identity();
    joint.flags = derive_orientations_reads(static_cast<Joint>(i))
                      ? location_flags::kPositionValid | location_flags::kPositionTracked
                      : 0u;
    if (joint.flags == 0) joint.position = Eigen::Vector3f::Zero();
  }
  return out;
}

Pose some_wrist_pose() {
  Pose p;
  p.position = {0.21, 1.13, -0.37};
  p.orientation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()) *
                  Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitX());
  return p;
}

HandFrame placed(const synth::HandPose& pose, Hand hand, const Pose& wrist = some_wrist_pose()) {
  return synth::place_hand(synth::pose_right_hand(synth::reference_skeleton(), pose), wrist, hand, 0);
}

TEST(DerivedOrientations, TheReferenceFlatHandComesBackExactly) {
  for (Hand hand : {Hand::Right, Hand::Left}) {
    const HandFrame truth = placed(synth::HandPose{}, hand);
    HandFrame derived = positions_only(truth);
    ASSERT_EQ(derive_orientations(derived), DeriveStatus::Derived);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      EXPECT_LT(angle_deg(derived.joints[i].orientation, truth.joints[i].orientation), 0.05)
          << hand_name(hand) << ' ' << kJointNames[i];
      EXPECT_LT((derived.joints[i].position - truth.joints[i].position).norm(), 1e-5f)
          << hand_name(hand) << ' ' << kJointNames[i];
      EXPECT_EQ(derived.joints[i].flags, location_flags::kAll) << kJointNames[i];
    }
  }
}

TEST(DerivedOrientations, GivenPositionsAreKeptAndARigidMotionCarriesThrough) {
  const HandFrame truth = placed(synth::quest_pose_angles(synth::QuestPose::Point), Hand::Right);
  HandFrame a = positions_only(truth);
  ASSERT_EQ(derive_orientations(a), DeriveStatus::Derived);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (derive_orientations_reads(static_cast<Joint>(i))) {
      EXPECT_EQ(a.joints[i].position, truth.joints[i].position);
    }
  }
  const Eigen::Quaternionf turn(Eigen::AngleAxisf(2.0f, Eigen::Vector3f(0.2f, 0.9f, -0.4f).normalized()));
  const Eigen::Vector3f shift(-0.4f, 0.1f, 0.8f);
  HandFrame moved = positions_only(truth);
  for (JointPose& joint : moved.joints) joint.position = turn * joint.position + shift;
  ASSERT_EQ(derive_orientations(moved), DeriveStatus::Derived);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_LT(angle_deg(moved.joints[i].orientation, turn * a.joints[i].orientation), 0.05) << kJointNames[i];
    EXPECT_LT((moved.joints[i].position - (turn * a.joints[i].position + shift)).norm(), 1e-5f) << kJointNames[i];
  }
}

TEST(DerivedOrientations, ALeftHandIsTheMirrorOfItsRightHand) {
  const synth::HandPose pose = synth::quest_pose_angles(synth::QuestPose::Horns);
  HandFrame right = positions_only(placed(pose, Hand::Right));
  HandFrame left = positions_only(placed(pose, Hand::Left));
  ASSERT_EQ(derive_orientations(right), DeriveStatus::Derived);
  ASSERT_EQ(derive_orientations(left), DeriveStatus::Derived);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_LT(angle_deg(left.joints[i].orientation, mirror_x(right.joints[i].orientation)), 0.05) << kJointNames[i];
  }
}

TEST(DerivedOrientations, UntrackedPositionsGiveUntrackedOrientations) {
  HandFrame frame = positions_only(placed(synth::HandPose{}, Hand::Right));
  frame[Joint::IndexTip].flags = location_flags::kPositionValid;
  ASSERT_EQ(derive_orientations(frame), DeriveStatus::Derived);
  EXPECT_EQ(frame[Joint::MiddleDistal].flags, location_flags::kPositionValid | location_flags::kPositionTracked |
                                                  location_flags::kOrientationValid);
  EXPECT_EQ(frame[Joint::Palm].flags, location_flags::kPositionValid | location_flags::kOrientationValid);
}

TEST(DerivedOrientations, WhatItCannotTakeIsLeftAsItWas) {
  const HandFrame full = positions_only(placed(synth::HandPose{}, Hand::Right));
  HandFrame missing = full;
  missing[Joint::RingDistal].flags = 0;
  const HandFrame before = missing;
  EXPECT_EQ(derive_orientations(missing), DeriveStatus::MissingJoints);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_EQ(missing.joints[i].flags, before.joints[i].flags);
    EXPECT_EQ(missing.joints[i].orientation.coeffs(), before.joints[i].orientation.coeffs());
  }
  HandFrame not_finite = full;
  not_finite[Joint::ThumbTip].position.x() = std::nanf("");
  EXPECT_EQ(derive_orientations(not_finite), DeriveStatus::MissingJoints);
  HandFrame collapsed = full;
  for (JointPose& joint : collapsed.joints) joint.position = Eigen::Vector3f(0.1f, 0.2f, 0.3f);
  EXPECT_EQ(derive_orientations(collapsed), DeriveStatus::Degenerate);
  HandFrame bone_of_no_length = full;
  bone_of_no_length[Joint::IndexTip].position = bone_of_no_length[Joint::IndexDistal].position;
  EXPECT_EQ(derive_orientations(bone_of_no_length), DeriveStatus::Degenerate);
  HandFrame inactive = full;
  inactive.active = false;
  EXPECT_EQ(derive_orientations(inactive), DeriveStatus::HandInactive);
}

TEST(DerivedOrientations, AFullHandAsAPositionOnlySourceDeliversIt) {
  // derive_as_position_only on a full (Quest-like) hand gives what a position-only
  // source of the same 21 positions gives after the converter: every orientation,
  // the palm and the metacarpals from those positions, not the full hand's own.
  const synth::HandPose& pose = synth::quest_pose_angles(synth::QuestPose::Fist);
  for (Hand hand : {Hand::Right, Hand::Left}) {
    const HandFrame full = placed(pose, hand);
    HandFrame from_source = positions_only(full);
    ASSERT_EQ(derive_orientations(from_source), DeriveStatus::Derived);
    HandFrame converted = full;
    // a palm 1 cm off: it must not survive (equal to from_source below, where it is placed)
    converted[Joint::Palm].position += Eigen::Vector3f(0.01f, 0.0f, 0.0f);
    ASSERT_EQ(derive_as_position_only(converted), DeriveStatus::Derived);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      EXPECT_EQ(converted.joints[i].position, from_source.joints[i].position) << kJointNames[i];
      EXPECT_EQ(converted.joints[i].orientation.coeffs(), from_source.joints[i].orientation.coeffs())
          << kJointNames[i];
      EXPECT_EQ(converted.joints[i].flags, location_flags::kAll) << kJointNames[i];
    }
  }
}

TEST(DerivedOrientations, APositionOnlyHandItCannotConvertHasNoOrientations) {
  HandFrame frame = placed(synth::HandPose{}, Hand::Right);
  frame[Joint::MiddleTip].flags = 0;  // the tracker lost a fingertip
  EXPECT_EQ(derive_as_position_only(frame), DeriveStatus::MissingJoints);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_FALSE(frame.joints[i].orientation_valid()) << kJointNames[i];
    EXPECT_EQ(frame.joints[i].position_valid(),
              derive_orientations_reads(static_cast<Joint>(i)) && static_cast<Joint>(i) != Joint::MiddleTip)
        << kJointNames[i];
  }
  // so the pose model's features cannot read it, as from a real position-only source
  const FeatureExtractor paper168("paper168");
  std::vector<float> features(paper168.width());
  EXPECT_EQ(paper168.extract(frame, features.data()), FeatureStatus::MissingJoints);
}

// The real Quest poses: 7 poses x 2 hands, each with the tracker's own
// orientations. The flat pose's positions helped calibrate the reference hand
// whose twists the conversion uses, so its rows are not a hold-out; the six
// others are.
TEST(DerivedOrientations, AgainstTheRealQuestPoses) {
  HANDLOCO_REQUIRE_SHARED(test::kQuestPoses);
  std::vector<std::vector<double>> errors(kJointCount);
  std::size_t frames = 0;
  for (const CaptureRow& row : read_capture(test::shared_path(test::kQuestPoses))) {
    if (!row.frame.active) continue;
    HandFrame derived = positions_only(row.frame);
    ASSERT_EQ(derive_orientations(derived), DeriveStatus::Derived);
    ++frames;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (!row.frame.joints[i].orientation_valid()) continue;
      errors[i].push_back(angle_deg(derived.joints[i].orientation, row.frame.joints[i].orientation));
    }
  }
  ASSERT_EQ(frames, 14u);
  std::printf("derived orientations against the real Quest poses (%zu frames), degrees:\n", frames);
  std::printf("  %-22s %7s %7s %7s\n", "joint", "median", "mean", "max");
  std::vector<double> all;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    std::vector<double> e = errors[i];
    if (e.empty()) continue;  // the palm: WebXR, which these poses come from, has none
    ASSERT_EQ(e.size(), frames) << kJointNames[i];
    std::sort(e.begin(), e.end());
    double sum = 0.0;
    for (double v : e) sum += v;
    std::printf("  %-22s %7.1f %7.1f %7.1f\n", std::string(kJointNames[i]).c_str(), e[e.size() / 2],
                sum / static_cast<double>(e.size()), e.back());
    all.insert(all.end(), e.begin(), e.end());
    // Bounds a little above what was measured (docs/importers.md): the thumb's
    // twist about its own bones is what positions tell least.
    const bool thumb = i >= index_of(Joint::ThumbMetacarpal) && i <= index_of(Joint::ThumbTip);
    EXPECT_LT(e.back(), thumb ? 40.0 : 15.0) << kJointNames[i];
  }
  std::sort(all.begin(), all.end());
  const double median = all[all.size() / 2];
  const double p90 = all[all.size() * 9 / 10];
  std::printf("  all joints: median %.1f, 90th percentile %.1f, max %.1f\n", median, p90, all.back());
  EXPECT_LT(median, 3.0);
  EXPECT_LT(p90, 20.0);
}

}  // namespace
}  // namespace handloco
