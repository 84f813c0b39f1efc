// The `position` feature set: a wrist frame from joint positions alone, hand
// size normalisation, mirroring, status codes, position-only frames, no
// allocation per frame, and its behaviour on the real Quest poses.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/feature_vectors.hpp"
#include "core/shared_data.hpp"
#include "core/test_hands.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"
#include "support/allocation_counter.hpp"

namespace handloco {
namespace {

using Eigen::Matrix3f;
using Eigen::Quaternionf;
using Eigen::Vector3f;
using Features = std::array<float, 63>;

using test::kQuestPoses;
using test::max_abs_diff;
// Rigid motions of up to 2 m and rotations leave about 1e-6 m of float error
// in every joint; over a 9 cm hand that is ~1e-5 in hand units.
constexpr float kTolerance = 3e-5f;

Features extract_ok(const HandFrame& frame) {
  static const FeatureExtractor fx("position");
  Features f{};
  EXPECT_EQ(fx.extract(frame, f.data()), FeatureStatus::Ok);
  return f;
}

FeatureStatus status_of(const HandFrame& frame) {
  static const FeatureExtractor fx("position");
  Features f{};
  return fx.extract(frame, f.data());
}

Vector3f feature_point(const Features& f, Joint j) {
  const std::size_t o = *position_feature_offset(j);
  return {f[o], f[o + 1], f[o + 2]};
}

// Every joint position (and orientation) through p -> A p + t, A any 3x3.
HandFrame transformed(const HandFrame& in, const Matrix3f& a, const Vector3f& t) {
  HandFrame out = in;
  for (JointPose& j : out.joints) j.position = a * j.position + t;
  return out;
}

struct RandomMotion {
  Matrix3f rotation;
  Vector3f translation;
};

RandomMotion random_motion(std::mt19937& rng) {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> metres(-2.0f, 2.0f);
  Quaternionf q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return {q.toRotationMatrix(), Vector3f(metres(rng), metres(rng), metres(rng))};
}

// The three stick poses (test_hands.hpp) and, curled differently, a hand whose
// joints are not all in a few planes: the stick fist with each curled finger
// turned a little sideways, so that no symmetry hides a sign error.
std::vector<HandFrame> test_hands() {
  std::vector<HandFrame> hands;
  for (auto pose : {test::StickPose::Fist, test::StickPose::Pointing, test::StickPose::Flat}) {
    hands.push_back(test::stick_hand(pose, Pose{}, 0));
  }
  HandFrame skew = test::stick_hand(test::StickPose::Fist, Pose{}, 0);
  float dx = 0.003f;
  for (Joint j : {Joint::MiddleTip, Joint::RingDistal, Joint::LittleTip, Joint::ThumbTip, Joint::IndexIntermediate}) {
    skew[j].position += Vector3f(dx, 0.002f, -dx);
    dx = -1.7f * dx;
  }
  hands.push_back(skew);
  return hands;
}

// The mirror image of a frame (through the plane x = 0 of its own space), as
// the other hand.
HandFrame mirror_image(const HandFrame& in) {
  HandFrame out = transformed(in, Eigen::Vector3f(-1.0f, 1.0f, 1.0f).asDiagonal(), Vector3f::Zero());
  out.hand = in.hand == Hand::Left ? Hand::Right : Hand::Left;
  return out;
}

// Clears every orientation bit and puts garbage in the orientations: the set
// must not read them.
HandFrame positions_only(const HandFrame& in) {
  HandFrame out = in;
  for (JointPose& j : out.joints) {
    j.flags &= location_flags::kPositionValid | location_flags::kPositionTracked;
    j.orientation = Quaternionf(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 0.0f);
  }
  return out;
}

// ------------------------------------------------------------ the table

TEST(PositionFeatures, IsInTheTableAsPositionOnly) {
  const FeatureSetInfo* info = find_feature_set("position");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->width, 63u);
  EXPECT_FALSE(info->needs_orientations);
  const FeatureExtractor fx("position");
  EXPECT_EQ(fx.name(), "position");
  EXPECT_EQ(fx.width(), 63u);
}

TEST(PositionFeatures, LayoutIsMediaPipeOrder) {
  EXPECT_EQ(position_feature_offset(Joint::Wrist), 0u);
  EXPECT_EQ(position_feature_offset(Joint::ThumbMetacarpal), 3u);
  EXPECT_EQ(position_feature_offset(Joint::IndexProximal), 15u);
  EXPECT_EQ(position_feature_offset(Joint::LittleTip), 60u);
  EXPECT_EQ(position_feature_offset(Joint::Palm), std::nullopt);
  EXPECT_EQ(position_feature_offset(Joint::MiddleMetacarpal), std::nullopt);
}

// ------------------------------------------------------ frame conventions

TEST(PositionFeatures, FrameFollowsOpenXrWristAxesForARightHand) {
  // Stick right hand in its OpenXR wrist frame: fingers along -Z, back +Y,
  // index (and thumb) at -X, little finger at +X.
  const HandFrame fist = test::stick_hand(test::StickPose::Fist, Pose{}, 0);
  const Features f = extract_ok(fist);
  const Vector3f index = feature_point(f, Joint::IndexProximal);
  const Vector3f little = feature_point(f, Joint::LittleProximal);
  EXPECT_LT(index.x(), 0.0f);
  EXPECT_GT(little.x(), 0.0f);
  EXPECT_LT(index.z(), 0.0f);
  EXPECT_LT(little.z(), 0.0f);
  EXPECT_NEAR(index.x(), -little.x(), 1e-6f) << "-Z bisects the two bases";
  EXPECT_LT(feature_point(f, Joint::ThumbTip).x(), 0.0f);
  // Curled fingertips lie on the palm side (-Y) of the plane of the bases.
  for (Joint tip : {Joint::IndexTip, Joint::MiddleTip, Joint::RingTip, Joint::LittleTip}) {
    EXPECT_LT(feature_point(f, tip).y(), 0.0f) << joint_name(tip);
  }
  EXPECT_NEAR(feature_point(f, Joint::MiddleProximal).norm(), 1.0f, 1e-6f) << "hand size is the unit";
}

TEST(PositionFeatures, ConstantInputsAreExactZeros) {
  std::mt19937 rng(7);
  for (const HandFrame& hand : test_hands()) {
    for (int i = 0; i < 50; ++i) {
      const RandomMotion m = random_motion(rng);
      const Features f = extract_ok(transformed(hand, m.rotation, m.translation));
      for (std::size_t k : kPositionConstantFeatures) EXPECT_EQ(f[k], 0.0f) << "feature " << k;
    }
  }
}

// ------------------------------------------------------------ invariance

TEST(PositionFeatures, InvariantToRigidMotion) {
  std::mt19937 rng(42);
  for (const HandFrame& hand : test_hands()) {
    const Features reference = extract_ok(hand);
    for (int i = 0; i < 200; ++i) {
      const RandomMotion m = random_motion(rng);
      EXPECT_LT(max_abs_diff(extract_ok(transformed(hand, m.rotation, m.translation)), reference), kTolerance);
    }
  }
}

TEST(PositionFeatures, InvariantToUniformScaling) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> scale(0.5f, 2.0f);
  for (const HandFrame& hand : test_hands()) {
    const Features reference = extract_ok(hand);
    for (int i = 0; i < 100; ++i) {
      const RandomMotion m = random_motion(rng);
      const float s = scale(rng);
      EXPECT_LT(max_abs_diff(extract_ok(transformed(hand, s * m.rotation, m.translation)), reference), kTolerance)
          << "scale " << s;
    }
  }
}

TEST(PositionFeatures, ChangesWithTheGesture) {
  const auto hands = test_hands();
  for (std::size_t a = 0; a < hands.size(); ++a) {
    for (std::size_t b = a + 1; b < hands.size(); ++b) {
      EXPECT_GT(max_abs_diff(extract_ok(hands[a]), extract_ok(hands[b])), 0.01f) << a << " vs " << b;
    }
  }
}

// --------------------------------------------------------------- mirroring

TEST(PositionFeatures, LeftHandEqualsTheRightHandItMirrors) {
  std::mt19937 rng(11);
  for (const HandFrame& right : test_hands()) {
    const Features reference = extract_ok(right);
    for (int i = 0; i < 100; ++i) {
      // Mirror image, then anywhere and turned any way: still that left hand.
      const RandomMotion m = random_motion(rng);
      const HandFrame left = transformed(mirror_image(right), m.rotation, m.translation);
      ASSERT_EQ(left.hand, Hand::Left);
      EXPECT_LT(max_abs_diff(extract_ok(left), reference), kTolerance);
    }
  }
}

TEST(PositionFeatures, ReflectionThroughAnyPlaneIsTheSameMirror) {
  std::mt19937 rng(5);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const HandFrame right = test_hands().back();
  const Features reference = extract_ok(right);
  for (int i = 0; i < 50; ++i) {
    const Vector3f n = Vector3f(normal(rng), normal(rng), normal(rng)).normalized();
    const Matrix3f householder = Matrix3f::Identity() - 2.0f * n * n.transpose();
    HandFrame left = transformed(right, householder, Vector3f(0.3f, -1.0f, 0.2f));
    left.hand = Hand::Left;
    EXPECT_LT(max_abs_diff(extract_ok(left), reference), kTolerance);
  }
}

TEST(PositionFeatures, HandednessMatters) {
  // A right hand declared left is mirrored: it is then a different hand (its
  // curled tips come out on the back side), not the same features.
  const HandFrame right = test_hands().back();
  HandFrame declared_left = right;
  declared_left.hand = Hand::Left;
  const Features f = extract_ok(declared_left);
  EXPECT_GT(max_abs_diff(f, extract_ok(right)), 0.1f);
  EXPECT_GT(feature_point(f, Joint::MiddleTip).y(), 0.0f);
}

// ------------------------------------------------------- position-only data

TEST(PositionFeatures, WorksWithoutAnyOrientationBits) {
  for (const HandFrame& hand : test_hands()) {
    const HandFrame bare = positions_only(hand);
    for (const JointPose& j : bare.joints) ASSERT_FALSE(j.orientation_valid());
    EXPECT_EQ(max_abs_diff(extract_ok(bare), extract_ok(hand)), 0.0f) << "orientations are never read";
  }
}

TEST(PositionFeatures, WorksOnAMediaPipeFrame) {
  // Exactly what from_mediapipe21 gives an importer: 21 positions, no palm, no
  // finger metacarpals, no orientations.
  const HandFrame hand = test_hands().back();
  std::array<Vector3f, kMediaPipeLandmarkCount> landmarks;
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) landmarks[i] = hand[kMediaPipeJoint[i]].position;
  const HandFrame mp = from_mediapipe21(landmarks, Hand::Right, 0);
  EXPECT_FALSE(mp[Joint::Palm].position_valid());
  EXPECT_FALSE(mp[Joint::IndexMetacarpal].position_valid());
  EXPECT_EQ(max_abs_diff(extract_ok(mp), extract_ok(hand)), 0.0f);
}

TEST(PositionFeatures, OrientationModelOnPositionOnlyFrameIsMissingJoints) {
  // A model declaring paper168 fed a position-only source: the extractor says
  // MissingJoints (the dataset/eval layer turns that into "model needs
  // orientations"), never features computed from identity placeholders.
  const FeatureExtractor paper("paper168");
  ASSERT_TRUE(paper.info().needs_orientations);
  std::array<float, 168> out{};
  const HandFrame full = test_hands().front();
  EXPECT_EQ(paper.extract(full, out.data()), FeatureStatus::Ok);
  EXPECT_EQ(paper.extract(positions_only(full), out.data()), FeatureStatus::MissingJoints);
  std::array<Vector3f, kMediaPipeLandmarkCount> landmarks;
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) landmarks[i] = full[kMediaPipeJoint[i]].position;
  EXPECT_EQ(paper.extract(from_mediapipe21(landmarks, Hand::Right, 0), out.data()), FeatureStatus::MissingJoints);
}

// ------------------------------------------------------------ status codes

TEST(PositionFeatures, InactiveHand) {
  HandFrame hand = test_hands().front();
  hand.active = false;
  EXPECT_EQ(status_of(hand), FeatureStatus::HandInactive);
}

TEST(PositionFeatures, EachNeededJointWithoutPositionIsMissingJoints) {
  for (Joint j : kMediaPipeJoint) {
    HandFrame hand = test_hands().front();
    // Orientation still valid, position tracked but not valid: not enough.
    hand[j].flags = location_flags::kOrientationValid | location_flags::kPositionTracked |
                    location_flags::kOrientationTracked;
    EXPECT_EQ(status_of(hand), FeatureStatus::MissingJoints) << joint_name(j);
  }
}

TEST(PositionFeatures, UnusedJointsMayBeInvalid) {
  HandFrame hand = test_hands().front();
  for (Joint j : {Joint::Palm, Joint::IndexMetacarpal, Joint::MiddleMetacarpal, Joint::RingMetacarpal,
                  Joint::LittleMetacarpal}) {
    hand[j].flags = 0;
    hand[j].position = Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  }
  EXPECT_EQ(status_of(hand), FeatureStatus::Ok);
}

TEST(PositionFeatures, NonFiniteInputIsNonFinite) {
  for (Joint j : {Joint::Wrist, Joint::IndexProximal, Joint::MiddleProximal, Joint::ThumbTip, Joint::LittleTip}) {
    HandFrame hand = test_hands().front();
    hand[j].position.y() = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(status_of(hand), FeatureStatus::NonFinite) << joint_name(j);
    hand[j].position.y() = std::numeric_limits<float>::infinity();
    EXPECT_EQ(status_of(hand), FeatureStatus::NonFinite) << joint_name(j);
  }
}

TEST(PositionFeatures, DegenerateHandIsNonFinite) {
  // No plane: the index and little bases on one line through the wrist.
  HandFrame collinear = test_hands().front();
  collinear[Joint::LittleProximal].position = 2.0f * collinear[Joint::IndexProximal].position;
  EXPECT_EQ(status_of(collinear), FeatureStatus::NonFinite);
  // No size: middle_proximal on the wrist.
  HandFrame no_size = test_hands().front();
  no_size[Joint::MiddleProximal].position = no_size[Joint::Wrist].position;
  EXPECT_EQ(status_of(no_size), FeatureStatus::NonFinite);
  // Every joint in one point.
  HandFrame point = test_hands().front();
  for (JointPose& j : point.joints) j.position = Vector3f(1.0f, 2.0f, 3.0f);
  EXPECT_EQ(status_of(point), FeatureStatus::NonFinite);
}

TEST(PositionFeatures, PlanarHandWorksAndHasNoHandedness) {
  // A 2-D source (z = 0, the mediapipe2d import): the frame is still defined,
  // and mirroring a planar hand is a rigid turn, so left and right agree.
  HandFrame flat = test_hands().back();
  for (JointPose& j : flat.joints) j.position = Vector3f(j.position.x(), -j.position.z(), 0.0f);
  HandFrame as_left = flat;
  as_left.hand = Hand::Left;
  EXPECT_LT(max_abs_diff(extract_ok(flat), extract_ok(as_left)), kTolerance);
}

// -------------------------------------------------------------- allocation

TEST(PositionFeatures, NoHeapAllocationPerFrame) {
  const FeatureExtractor fx("position");
  const HandFrame hand = test_hands().back();
  Features f{};
  int ok = 0;
  long allocations = 0;
  {
    const test::AllocationCounter counter;
    for (int i = 0; i < 1000; ++i) ok += fx.extract(hand, f.data()) == FeatureStatus::Ok;
    allocations = counter.count();
  }
  EXPECT_EQ(ok, 1000);
  EXPECT_EQ(allocations, 0);
}

// ----------------------------------------------------- real Quest poses

TEST(PositionFeaturesReal, QuestLeftPosesMatchTheirOwnRightPose) {
  // 7 poses, each recorded as a left and a right hand (two recordings, so not
  // identical). After mirroring, a left pose's features should be nearest to
  // its own right pose's. `relax` is the exception: its two recordings differ
  // (the right hand is curled far more: fingertip y -0.3..-0.5 hand sizes
  // against +0.03..+0.16 for the left), so 6 of 7 must match. Without the
  // mirror (left hands declared right) the features are of the wrong
  // chirality and fewer match.
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto rows = read_capture(test::shared_path(kQuestPoses));
  ASSERT_EQ(rows.size(), 14u);
  const auto matches = [&](bool mirror_left) {
    std::vector<Features> left, right;
    std::vector<std::string> names;
    for (const CaptureRow& row : rows) {
      HandFrame frame = row.frame;
      if (frame.hand == Hand::Left && !mirror_left) frame.hand = Hand::Right;
      (row.frame.hand == Hand::Left ? left : right).push_back(extract_ok(frame));
    }
    int count = 0;
    for (std::size_t a = 0; a < left.size(); ++a) {
      std::size_t nearest = 0;
      for (std::size_t b = 1; b < right.size(); ++b) {
        if (max_abs_diff(left[a], right[b]) < max_abs_diff(left[a], right[nearest])) nearest = b;
      }
      count += nearest == a;
      if (mirror_left && nearest != a) std::printf("left pose %zu is nearest to right pose %zu\n", a, nearest);
    }
    return count;
  };
  const int mirrored = matches(true);
  const int unmirrored = matches(false);
  std::printf("Quest poses matching their own other hand: %d of 7 mirrored, %d of 7 unmirrored\n", mirrored, unmirrored);
  EXPECT_GE(mirrored, 6);
  EXPECT_LT(unmirrored, mirrored);
}

TEST(PositionFeaturesReal, QuestFrameIsAFixedTurnOfTheWristFrame) {
  // Quest's palm is rigid, so on the real poses the position frame must sit
  // at one fixed rotation from the OpenXR wrist frame (about 11 degrees: the
  // wrist joint's axes are not aligned with the index/little bases), and the
  // hand size must be one length. Measured by Procrustes between the
  // wrist-space positions (poses.capture.csv is `space: wrist`; left hands
  // mirrored) and size x features.
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto rows = read_capture(test::shared_path(kQuestPoses));
  std::vector<float> angles;
  for (const CaptureRow& row : rows) {
    const Features f = extract_ok(row.frame);
    const float mirror = row.frame.hand == Hand::Left ? -1.0f : 1.0f;
    const auto wrist_space = [&](Joint j) {
      Vector3f p = row.frame[j].position;
      p.x() *= mirror;
      return p;
    };
    const float size = wrist_space(Joint::MiddleProximal).norm();
    EXPECT_NEAR(size, 0.0957f, 0.0005f);
    Matrix3f covariance = Matrix3f::Zero();
    for (Joint j : kMediaPipeJoint) covariance += (size * feature_point(f, j)) * wrist_space(j).transpose();
    Eigen::JacobiSVD<Matrix3f> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Matrix3f r = svd.matrixU() * svd.matrixV().transpose();  // features = r * wrist space
    ASSERT_GT(r.determinant(), 0.0f);
    float residual = 0.0f;
    for (Joint j : kMediaPipeJoint) residual = std::max(residual, (size * feature_point(f, j) - r * wrist_space(j)).norm());
    EXPECT_LT(residual, 1e-5f) << "the features are a rotation of the wrist-space hand";
    angles.push_back(Eigen::AngleAxisf(r).angle() * 180.0f / std::numbers::pi_v<float>);
  }
  const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
  EXPECT_LT(*hi - *lo, 0.5f);
  EXPECT_GT(*lo, 5.0f);
  EXPECT_LT(*hi, 20.0f);
  std::printf("position frame vs OpenXR wrist frame on the 14 Quest poses: %.2f .. %.2f degrees\n", *lo, *hi);
}

}  // namespace
}  // namespace handloco
