// The synthetic hand's geometry: OpenXR axis conventions, hand size, joint
// limits, and left = mirror(right).

#include <gtest/gtest.h>

#include <cmath>

#include "core/test_synth_helpers.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/gestures.hpp"
#include "handloco/synth/random.hpp"

namespace handloco::synth {
namespace {

using test::at;
using test::axis_x;
using test::axis_y;
using test::axis_z;
using Eigen::Vector3f;

constexpr float kCos25 = 0.906f;

// Draws of every family on hands of every size, some placed in stage space.
std::vector<HandJoints> many_hands(std::size_t per_family) {
  Rng rng(5);
  std::vector<HandJoints> out;
  for (const FamilyInfo& info : kFamilies) {
    for (std::size_t i = 0; i < per_family; ++i) {
      out.push_back(pose_right_hand(sample_skeleton(rng, SizeVariation{}), sample_pose(info.family, rng)));
    }
  }
  return out;
}

TEST(SynthAxes, QuaternionsAreUnitAndEveryJointValid) {
  for (const HandJoints& j : many_hands(40)) {
    for (const JointPose& p : j) {
      EXPECT_NEAR(p.orientation.norm(), 1.0f, 1e-5f);
      EXPECT_EQ(p.flags, location_flags::kAll);
      EXPECT_GT(p.radius, 0.0f);
    }
    EXPECT_TRUE(at(j, Joint::Wrist).position.isZero());
  }
}

TEST(SynthAxes, ZPointsAlongEachBoneFromTheChildTowardTheWrist) {
  // OpenXR: +Z runs along the bone from the tip toward the wrist. The bone of
  // joint j ends at its child, so child - j lies along -Z_j; the tip carries
  // the distal bone's frame, so tip -> distal lies along +Z_tip. (Quest's own
  // metacarpal frames sit up to 15 degrees off their bones; hence 25.)
  for (const HandJoints& j : many_hands(40)) {
    test::for_each_bone([&](Joint parent, Joint child) {
      const Vector3f toward_parent = (at(j, parent).position - at(j, child).position).normalized();
      EXPECT_GT(toward_parent.dot(axis_z(at(j, parent))), kCos25) << joint_name(parent);
      EXPECT_NEAR(axis_z(at(j, parent)).dot(axis_z(at(j, parent))), 1.0f, 1e-5f);
      if (child == Joint::ThumbTip || joint_name(child).ends_with("_tip")) {
        EXPECT_GT(toward_parent.dot(axis_z(at(j, child))), kCos25) << joint_name(child);
      }
    });
  }
}

TEST(SynthAxes, YPointsOutOfTheBackOfTheHand) {
  // Flat hand: every finger joint's +Y is the back of the hand's normal (the
  // wrist's +Y); the thumb, turned against the fingers, faces outward (-X)
  // and up. Curled: each finger curls toward its joints' -Y (the palm side).
  const HandJoints flat = test::on_reference(canonical_pose(Family::Flat));
  for (Finger f : kLongFingers) {
    for (std::size_t k = 0; k < 5; ++k) {
      const Joint joint = test::next(first_joint(f), k);
      EXPECT_GT(axis_y(at(flat, joint)).dot(Vector3f::UnitY()), 0.9f) << joint_name(joint);
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const Vector3f y = axis_y(at(flat, test::next(Joint::ThumbMetacarpal, k)));
    EXPECT_GT(y.dot(-Vector3f::UnitX()), 0.5f);
    EXPECT_GT(y.dot(Vector3f::UnitY()), 0.2f);
  }
  const HandJoints fist = test::on_reference(canonical_pose(Family::Fist));
  for (Finger f : kLongFingers) {
    const JointPose& proximal = at(fist, test::next(first_joint(f), 1));
    const JointPose& tip = at(fist, test::next(first_joint(f), 4));
    EXPECT_LT((tip.position - proximal.position).dot(axis_y(proximal)), -0.02f);  // > 2 cm toward the palm
    // Flexion is about -X: the finger's curl plane is the joint's YZ plane.
    EXPECT_LT(std::abs((tip.position - proximal.position).normalized().dot(axis_x(proximal))), 0.3f);
  }
}

TEST(SynthAxes, ARightHandsThumbAndIndexAreAtMinusXAndFingersAtMinusZ) {
  const HandJoints flat = test::on_reference(canonical_pose(Family::Flat));
  EXPECT_LT(at(flat, Joint::ThumbTip).position.x(), -0.03f);
  EXPECT_LT(at(flat, Joint::IndexProximal).position.x(), at(flat, Joint::LittleProximal).position.x());
  EXPECT_LT(at(flat, Joint::MiddleTip).position.z(), -0.15f);
  // The palm: halfway along the middle metacarpal, with its orientation.
  const Vector3f mid = 0.5f * (at(flat, Joint::MiddleMetacarpal).position + at(flat, Joint::MiddleProximal).position);
  EXPECT_LT((at(flat, Joint::Palm).position - mid).norm(), 1e-6f);
}

TEST(SynthAxes, ConventionsHoldInStageSpaceForBothHands) {
  Rng rng(9);
  for (int i = 0; i < 200; ++i) {
    const HandJoints local = pose_right_hand(reference_skeleton(), sample_pose(Family::Pointing, rng));
    const Pose wrist = sample_wrist(sample_head(rng), rng);
    for (Hand hand : {Hand::Left, Hand::Right}) {
      const HandFrame f = place_hand(local, wrist, hand, 0);
      test::for_each_bone([&](Joint parent, Joint child) {
        const Vector3f toward_parent = (f[parent].position - f[child].position).normalized();
        EXPECT_GT(toward_parent.dot(axis_z(f[parent])), kCos25);
      });
      // Right-handed frames for either hand, +Y still the back of the hand.
      for (const JointPose& p : f.joints) {
        EXPECT_NEAR(axis_x(p).cross(axis_y(p)).dot(axis_z(p)), 1.0f, 1e-4f);
      }
      HandFrame w;
      to_wrist_frame(f, w);
      // The thumb's base and the index at -X for a right hand, +X for a left.
      for (Joint j : {Joint::ThumbMetacarpal, Joint::IndexProximal}) {
        const float x = w[j].position.x();
        EXPECT_TRUE(hand == Hand::Right ? x < -0.01f : x > 0.01f) << hand_name(hand);
      }
      EXPECT_GT(axis_y(w[Joint::IndexProximal]).y(), 0.8f);  // the pointing index: back of the hand up
    }
  }
}

TEST(SynthSkeleton, BoneLengthsScaleWithHandSize) {
  const HandSkeleton& ref = reference_skeleton();
  const HandPose pose = canonical_pose(Family::Relaxed);
  const HandJoints a = pose_right_hand(ref, pose);
  for (float s : {0.8f, 1.0f, 1.2f}) {
    const HandJoints b = pose_right_hand(scaled(ref, s), pose);
    test::for_each_bone([&](Joint parent, Joint child) {
      const float la = (at(a, parent).position - at(a, child).position).norm();
      const float lb = (at(b, parent).position - at(b, child).position).norm();
      EXPECT_NEAR(lb / la, s, 1e-4f) << joint_name(parent);
    });
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_LT((b[j].position - s * a[j].position).norm(), 1e-6f);  // the same shape, s times the size
      EXPECT_LT(b[j].orientation.angularDistance(a[j].orientation), 1e-5f);
    }
  }
  EXPECT_NEAR(finger_length(scaled(ref, 1.2f), Finger::Middle), 1.2f * finger_length(ref, Finger::Middle), 1e-6f);
}

TEST(SynthSkeleton, SampledSizesAndProportionsStayInTheirRanges) {
  Rng rng(3);
  const SizeVariation v;
  const float ref_middle = finger_length(reference_skeleton(), Finger::Middle);
  float smallest = 10.0f, largest = 0.0f;
  for (int i = 0; i < 2000; ++i) {
    const HandSkeleton s = sample_skeleton(rng, v);
    EXPECT_GE(s.scale, v.min_scale);
    EXPECT_LE(s.scale, v.max_scale);
    for (std::size_t f = 0; f < kLongFingerCount; ++f) {
      for (std::size_t k = 0; k < 4; ++k) {
        const float ratio = s.fingers[f].bones[k].norm() / (s.scale * reference_skeleton().fingers[f].bones[k].norm());
        EXPECT_GE(ratio, 1.0f - v.proportion_limit - 1e-5f);
        EXPECT_LE(ratio, 1.0f + v.proportion_limit + 1e-5f);
      }
    }
    const float m = finger_length(s, Finger::Middle) / ref_middle;
    smallest = std::min(smallest, m);
    largest = std::max(largest, m);
  }
  // The whole 0.8-1.2 range is covered, proportions on top.
  EXPECT_LT(smallest, 0.8f);
  EXPECT_GT(largest, 1.2f);
  const HandSkeleton exact = sample_skeleton(rng, SizeVariation::none());
  EXPECT_FLOAT_EQ(finger_length(exact, Finger::Middle), ref_middle);
}

TEST(SynthLimits, EveryFamilyStaysInsideTheJointLimits) {
  Rng rng(11);
  for (const FamilyInfo& info : kFamilies) {
    for (int i = 0; i < 500; ++i) {
      const HandPose p = sample_pose(info.family, rng);
      ASSERT_TRUE(within_limits(p)) << info.name;
      for (const FingerAngles& f : p.fingers) {
        EXPECT_LE(f.mcp_flexion, 95.0f);
        EXPECT_LE(f.pip_flexion, 110.0f);
        EXPECT_LE(f.dip_flexion, 85.0f);
      }
    }
  }
}

TEST(SynthLimits, ClampingBringsAnyPoseInside) {
  HandPose wild;
  for (FingerAngles& f : wild.fingers) f = {200.0f, -90.0f, -50.0f, 300.0f};
  wild.thumb = {-100.0f, 100.0f, 50.0f, 120.0f, -60.0f};
  EXPECT_FALSE(within_limits(wild));
  const HandPose c = clamped(wild);
  EXPECT_TRUE(within_limits(c));
  EXPECT_EQ(c.fingers[0].mcp_flexion, kJointLimits.mcp_flexion.max);
  EXPECT_EQ(c.fingers[0].pip_flexion, kJointLimits.pip_flexion.min);
}

TEST(SynthDip, FollowsThePipAtAboutTwoThirds) {
  // Averaged over many draws, extra PIP flexion brings 2/3 as much DIP.
  Rng rng(13);
  double sxy = 0, sxx = 0, sx = 0, sy = 0;
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    const HandPose p = sample_pose(Family::RandomCurl, rng);
    for (const FingerAngles& f : p.fingers) {
      if (f.dip_flexion <= kJointLimits.dip_flexion.min || f.dip_flexion >= kJointLimits.dip_flexion.max) continue;
      sx += f.pip_flexion, sy += f.dip_flexion, sxx += f.pip_flexion * f.pip_flexion, sxy += f.pip_flexion * f.dip_flexion;
      ++n;
    }
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  EXPECT_NEAR(slope, 2.0 / 3.0, 0.05);
}

TEST(SynthMirror, ALeftHandIsTheMirrorImageOfTheRightOne) {
  Rng rng(17);
  for (int i = 0; i < 100; ++i) {
    const HandJoints local = pose_right_hand(sample_skeleton(rng, {}), sample_pose(Family::Horns, rng));
    const Pose wrist = sample_wrist(sample_head(rng), rng);
    const HandFrame right = place_hand(local, wrist, Hand::Right, 7);
    const HandFrame left = place_hand(local, wrist, Hand::Left, 7);
    EXPECT_EQ(left.hand, Hand::Left);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      // Stage space: reflected through x = 0.
      EXPECT_LT((left.joints[j].position - mirror_x(right.joints[j].position)).norm(), 1e-6f);
      EXPECT_LT(left.joints[j].orientation.angularDistance(mirror_x(right.joints[j].orientation)), 1e-4f);
    }
    // Wrist frame: exactly features.hpp's mirror_x, so both give the same features.
    HandFrame lw, rw;
    to_wrist_frame(left, lw);
    to_wrist_frame(right, rw);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_LT((lw.joints[j].position - mirror_x(rw.joints[j].position)).norm(), 1e-5f);
    }
    const FeatureExtractor fx("paper168");
    std::array<float, 168> a{}, b{};
    ASSERT_EQ(fx.extract(left, a.data()), FeatureStatus::Ok);
    ASSERT_EQ(fx.extract(right, b.data()), FeatureStatus::Ok);
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 2e-4f) << k;
  }
}

}  // namespace
}  // namespace handloco::synth
