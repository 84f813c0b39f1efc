// The feature pipeline: wrist frame, mirroring, sign rule, paper168 extraction,
// status codes, and no heap allocation per frame.

#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/feature_vectors.hpp"
#include "core/shared_data.hpp"
#include "support/allocation_counter.hpp"

namespace handloco {
namespace {

using Eigen::Matrix3f;
using Eigen::Quaternionf;
using Eigen::Vector3f;
using Features = std::array<float, 168>;

using test::kQuestPoses;
using test::max_abs_diff;
constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

Quaternionf rot(float degrees, const Vector3f& axis) {
  return Quaternionf(Eigen::AngleAxisf(degrees * kDeg, axis.normalized()));
}
// OpenXR flexion: a rotation about the bone's -X.
Quaternionf flex(float degrees) { return rot(-degrees, Vector3f::UnitX()); }

// --------------------------------------------------------- capture reading

struct QuestPose {
  std::string label;
  HandFrame frame;
};

std::vector<QuestPose> read_quest_poses() {
  std::vector<QuestPose> poses;
  for (const CaptureRow& row : read_capture(handloco::test::shared_path(kQuestPoses))) {
    poses.push_back({row.label, row.frame});
  }
  return poses;
}

// ---------------------------------------------------------- synthetic hands

struct Rigid {
  Quaternionf rotation = Quaternionf::Identity();
  Vector3f translation = Vector3f::Zero();
};

const Rigid kSomeWorldPose{rot(37.0f, Vector3f(0.4f, 1.0f, -0.3f)), Vector3f(0.3f, 1.4f, -0.6f)};

// A right hand built by forward kinematics in its wrist frame and placed in
// the world: curl 0 = flat open hand, 1 = tight fist (distal phalanges 255
// degrees from the wrist, beyond the real Quest fist's ~230).
HandFrame synthetic_right_hand(float curl, const Rigid& world = kSomeWorldPose) {
  HandFrame f;
  f.t_ns = 1000;
  f.hand = Hand::Right;
  f.active = true;
  auto set = [&](Joint j, const Vector3f& p, const Quaternionf& q) {
    f[j].position = world.rotation * p + world.translation;
    f[j].orientation = world.rotation * q;
    f[j].radius = 0.008f;
    f[j].flags = location_flags::kAll;
  };
  set(Joint::Wrist, Vector3f::Zero(), Quaternionf::Identity());

  struct Finger {
    Joint metacarpal;
    float x, splay, cmc_flex, lm, l1, l2, l3;
  };
  const Finger fingers[] = {
      {Joint::IndexMetacarpal, -0.016f, 6.0f, 0.0f, 0.055f, 0.040f, 0.025f, 0.020f},
      {Joint::MiddleMetacarpal, -0.003f, 0.0f, 0.0f, 0.055f, 0.045f, 0.028f, 0.022f},
      {Joint::RingMetacarpal, 0.008f, -5.0f, 5.0f, 0.050f, 0.042f, 0.027f, 0.021f},
      {Joint::LittleMetacarpal, 0.023f, -12.0f, 10.0f, 0.044f, 0.033f, 0.020f, 0.019f},
  };
  const Vector3f bone(0.0f, 0.0f, -1.0f);  // -Z: from a joint toward the fingertip
  for (const Finger& fi : fingers) {
    const auto j0 = index_of(fi.metacarpal);
    Quaternionf q = rot(fi.splay, Vector3f::UnitY()) * flex(fi.cmc_flex * curl);
    Vector3f p(fi.x, -0.009f, -0.035f);
    set(static_cast<Joint>(j0), p, q);
    const float flexion[] = {85.0f * curl, 105.0f * curl, 65.0f * curl};
    const float length[] = {fi.lm, fi.l1, fi.l2, fi.l3};
    for (std::size_t k = 0; k < 4; ++k) {
      p += q * (length[k] * bone);
      if (k < 3) q = q * flex(flexion[k]);
      set(static_cast<Joint>(j0 + k + 1), p, q);  // proximal, intermediate, distal, tip
    }
  }
  // Thumb: the metacarpal rolled and swung toward the palm (about the mean
  // real Quest thumb), then curled across it.
  Quaternionf q = Quaternionf(0.727f, 0.058f, 0.323f, 0.603f).normalized() * flex(20.0f * curl);
  Vector3f p(-0.020f, -0.025f, -0.038f);
  set(Joint::ThumbMetacarpal, p, q);
  const float thumb_flex[] = {50.0f * curl, 70.0f * curl};
  const float thumb_len[] = {0.035f, 0.032f, 0.025f};
  for (std::size_t k = 0; k < 3; ++k) {
    p += q * (thumb_len[k] * bone);
    if (k < 2) q = q * flex(thumb_flex[k]);
    set(static_cast<Joint>(index_of(Joint::ThumbProximal) + k), p, q);
  }
  // Palm: centre of the middle metacarpal (not used by paper168).
  set(Joint::Palm, Vector3f(-0.003f, -0.009f, -0.0625f), Quaternionf::Identity());
  return f;
}

// Its mirror image in the world: reflected through the plane n.x = d. A
// joint frame R becomes H R M (H the reflection, M = diag(-1, 1, 1)): the
// mirrored axes Y and Z are the reflected ones, X is flipped back so the
// frame stays right-handed, as OpenXR's joint frames are for either hand.
HandFrame mirrored_in_world(const HandFrame& in, Vector3f n, float d) {
  n.normalize();
  const Matrix3f h = Matrix3f::Identity() - 2.0f * n * n.transpose();
  const Matrix3f m = Vector3f(-1.0f, 1.0f, 1.0f).asDiagonal();
  HandFrame out = in;
  out.hand = in.hand == Hand::Left ? Hand::Right : Hand::Left;
  for (JointPose& j : out.joints) {
    j.position = h * j.position + 2.0f * d * n;
    j.orientation = Quaternionf(Matrix3f(h * j.orientation.toRotationMatrix() * m));
  }
  return out;
}

HandFrame moved(const HandFrame& in, const Rigid& t) {
  HandFrame out = in;
  for (JointPose& j : out.joints) {
    j.position = t.rotation * j.position + t.translation;
    j.orientation = t.rotation * j.orientation;
  }
  return out;
}

Rigid random_rigid(std::mt19937& rng) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  Quaternionf q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return {q, Vector3f(g(rng), g(rng), g(rng)) * 2.0f};
}

Features features_of(const HandFrame& f) {
  const FeatureExtractor fx("paper168");
  Features out{};
  const FeatureStatus s = fx.extract(f, out.data());
  EXPECT_EQ(s, FeatureStatus::Ok) << feature_status_name(s);
  return out;
}

// ------------------------------------------------------------ construction

TEST(FeatureExtractor, KnowsPaper168AndRejectsUnknownSets) {
  const FeatureExtractor fx("paper168");
  EXPECT_EQ(fx.width(), 168u);
  EXPECT_EQ(fx.name(), "paper168");
  EXPECT_TRUE(fx.info().needs_orientations);
  EXPECT_THROW(FeatureExtractor("paper169"), std::invalid_argument);
  EXPECT_THROW(FeatureExtractor(""), std::invalid_argument);
  try {
    FeatureExtractor unknown("fist-o-matic");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("fist-o-matic"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("paper168"));  // lists the known sets
  }
}

TEST(FeatureStatusName, NamesEveryStatus) {
  EXPECT_EQ(feature_status_name(FeatureStatus::Ok), "ok");
  EXPECT_EQ(feature_status_name(FeatureStatus::HandInactive), "hand_inactive");
  EXPECT_EQ(feature_status_name(FeatureStatus::MissingJoints), "missing_joints");
  EXPECT_EQ(feature_status_name(FeatureStatus::NonFinite), "non_finite");
}

// ------------------------------------------------------------ wrist frame

TEST(WristFrame, HandComputedExample) {
  // Wrist at (1, 2, 3), rotated +90 degrees about Y. R_y(90) = [[0,0,1],[0,1,0],[-1,0,0]]:
  // the wrist's +X axis points along world -Z, its +Z along world +X, +Y stays +Y.
  // p' = R^T (p - p_w):
  //   a at (1, 2, 2):   p - p_w = (0, 0, -1)  -> one metre along wrist +X -> (1, 0, 0)
  //   b at (2, 2, 3):   p - p_w = (1, 0, 0)   -> along wrist +Z          -> (0, 0, 1)
  //   c at (1, 2.5, 3): p - p_w = (0, 0.5, 0) -> along wrist +Y          -> (0, 0.5, 0)
  // q' = q_w^-1 q: a world orientation R_y(90) R_x(30) is R_x(30) in the wrist
  // frame; R_y(180) is R_y(90).
  HandFrame f;
  f[Joint::Wrist].position = {1.0f, 2.0f, 3.0f};
  f[Joint::Wrist].orientation = rot(90.0f, Vector3f::UnitY());
  f[Joint::IndexTip].position = {1.0f, 2.0f, 2.0f};
  f[Joint::IndexTip].orientation = rot(90.0f, Vector3f::UnitY()) * rot(30.0f, Vector3f::UnitX());
  f[Joint::MiddleTip].position = {2.0f, 2.0f, 3.0f};
  f[Joint::MiddleTip].orientation = rot(180.0f, Vector3f::UnitY());
  f[Joint::RingTip].position = {1.0f, 2.5f, 3.0f};

  HandFrame w;
  to_wrist_frame(f, w);
  const float eps = 1e-6f;
  EXPECT_TRUE(w[Joint::Wrist].position.isZero(eps));
  EXPECT_GT(std::abs(w[Joint::Wrist].orientation.w()), 1.0f - eps);
  EXPECT_TRUE(w[Joint::IndexTip].position.isApprox(Vector3f(1.0f, 0.0f, 0.0f), eps)) << w[Joint::IndexTip].position.transpose();
  EXPECT_TRUE(w[Joint::MiddleTip].position.isApprox(Vector3f(0.0f, 0.0f, 1.0f), eps)) << w[Joint::MiddleTip].position.transpose();
  EXPECT_TRUE(w[Joint::RingTip].position.isApprox(Vector3f(0.0f, 0.5f, 0.0f), eps)) << w[Joint::RingTip].position.transpose();
  EXPECT_GT(std::abs(w[Joint::IndexTip].orientation.dot(rot(30.0f, Vector3f::UnitX()))), 1.0f - eps);
  EXPECT_GT(std::abs(w[Joint::MiddleTip].orientation.dot(rot(90.0f, Vector3f::UnitY()))), 1.0f - eps);

  // In place gives the same, even though the wrist itself is overwritten.
  HandFrame in_place = f;
  to_wrist_frame(in_place, in_place);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(in_place.joints[j].position, w.joints[j].position) << kJointNames[j];
    EXPECT_EQ(in_place.joints[j].orientation.coeffs(), w.joints[j].orientation.coeffs());
  }
}

TEST(WristFrame, FeaturesReadTheWristFrameInOvrOrder) {
  // Right hand, so no mirroring: the 7 numbers of bone b are its wrist-frame
  // position and its sign-fixed wrist-frame orientation.
  const HandFrame f = synthetic_right_hand(0.4f);
  const Features out = features_of(f);
  HandFrame w;
  to_wrist_frame(f, w);
  std::array<JointPose, kOculusBoneCount> bones;
  to_oculus24(w, bones);
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
    const auto& r = kPaper168SignReference[b];
    const Quaternionf q = canonical_sign(bones[b].orientation, Quaternionf(r[3], r[0], r[1], r[2]));
    const float expected[7] = {bones[b].position.x(), bones[b].position.y(), bones[b].position.z(),
                               q.x(), q.y(), q.z(), q.w()};
    for (std::size_t k = 0; k < 7; ++k) EXPECT_NEAR(out[7 * b + k], expected[k], 2e-6f) << kOculusBoneNames[b] << " " << k;
  }
  // The two constant bones.
  const float wrist_root[7] = {0, 0, 0, 0, 0, 0, 1};
  const float stub[7] = {0, 0, kForearmStubOffset, 0, 0, 0, 1};
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_NEAR(out[k], wrist_root[k], 1e-6f) << k;
    EXPECT_NEAR(out[7 + k], stub[k], 1e-6f) << k;
  }
  // Spot check: Middle1 is middle_proximal, in metres: 3.5 + 5.5 cm ahead of the wrist.
  EXPECT_NEAR(out[7 * index_of(OculusBone::Middle1) + 0], -0.003f, 1e-6f);
  EXPECT_NEAR(out[7 * index_of(OculusBone::Middle1) + 2], -0.090f, 1e-6f);
}

TEST(WristFrame, FeaturesAreInvariantUnderRigidMotions) {
  std::mt19937 rng(7);
  for (Hand hand : {Hand::Right, Hand::Left}) {
    for (float curl : {0.0f, 0.5f, 1.0f}) {
      HandFrame f = synthetic_right_hand(curl);
      if (hand == Hand::Left) f = mirrored_in_world(f, Vector3f(1.0f, 0.2f, -0.1f), 0.3f);
      const Features base = features_of(f);
      for (int i = 0; i < 20; ++i) {
        const Features other = features_of(moved(f, random_rigid(rng)));
        EXPECT_LT(max_abs_diff(base, other), 2e-5f) << hand_name(hand) << " curl " << curl << " #" << i;
      }
    }
  }
}

// --------------------------------------------------------------- mirroring

TEST(Mirror, QuaternionRuleIsTheReflectedFrame) {
  const Matrix3f m = Vector3f(-1.0f, 1.0f, 1.0f).asDiagonal();
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Quaternionf q = random_rigid(rng).rotation;
    const Matrix3f expected = m * q.toRotationMatrix() * m;
    EXPECT_TRUE(mirror_x(q).toRotationMatrix().isApprox(expected, 1e-5f));
    EXPECT_TRUE(mirror_x(mirror_x(q)).coeffs().isApprox(q.coeffs()));
  }
  EXPECT_EQ(mirror_x(Vector3f(1.0f, 2.0f, 3.0f)), Vector3f(-1.0f, 2.0f, 3.0f));
}

TEST(Mirror, MirrorToRightOnlyTouchesLeftHands) {
  HandFrame right;
  to_wrist_frame(synthetic_right_hand(0.3f), right);
  HandFrame copy = right;
  mirror_to_right(copy);
  EXPECT_EQ(copy.hand, Hand::Right);
  EXPECT_EQ(copy[Joint::IndexTip].position, right[Joint::IndexTip].position);
  HandFrame left = right;
  left.hand = Hand::Left;
  mirror_to_right(left);
  EXPECT_EQ(left.hand, Hand::Right);
  EXPECT_FLOAT_EQ(left[Joint::IndexTip].position.x(), -right[Joint::IndexTip].position.x());
}

// The issue's requirement: a left fist and its mirror-image right fist give
// the same feature vector.
TEST(Mirror, LeftFistEqualsItsMirrorImageRightFist) {
  const Vector3f planes[] = {{1.0f, 0.0f, 0.0f}, {0.3f, -0.8f, 0.5f}, {-0.2f, 0.1f, 1.0f}};
  for (float curl : {1.0f, 0.6f, 0.0f}) {
    const HandFrame right = synthetic_right_hand(curl, {rot(-110.0f, Vector3f(0.2f, 0.9f, 0.4f)), Vector3f(-0.2f, 1.1f, 0.4f)});
    const Features r = features_of(right);
    for (const Vector3f& n : planes) {
      const HandFrame left = mirrored_in_world(right, n, 0.7f);
      ASSERT_EQ(left.hand, Hand::Left);
      EXPECT_LT(max_abs_diff(features_of(left), r), 2e-5f) << "curl " << curl << " plane " << n.transpose();
      // Without the mirror step the left hand reads very differently: the
      // comparison above is not trivially satisfied.
      HandFrame unmirrored = left;
      unmirrored.hand = Hand::Right;
      EXPECT_GT(max_abs_diff(features_of(unmirrored), r), 0.1f);
    }
  }
}

// The real Quest left and right poses are mirror images through the wrist's
// YZ-plane (the rule mirror_x implements), not through another plane.
TEST(Mirror, RealQuestLeftAndRightRelateByTheYzReflection) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto poses = read_quest_poses();
  ASSERT_EQ(poses.size(), 14u);
  const Matrix3f mx = Vector3f(-1.0f, 1.0f, 1.0f).asDiagonal();
  const Matrix3f reflections[] = {Matrix3f::Identity(), mx, Vector3f(1.0f, -1.0f, 1.0f).asDiagonal(),
                                  Vector3f(1.0f, 1.0f, -1.0f).asDiagonal()};
  // Pairs in file order: fist, flat, horns, point, relax, shaka, vulcan. The
  // first four were recorded alike on both hands; relax, shaka and vulcan differ
  // between the hands beyond mirroring (up to 73 mm), so only "best" is asserted there.
  for (std::size_t pair = 0; pair < 7; ++pair) {
    const HandFrame& l = poses[2 * pair].frame;
    const HandFrame& r = poses[2 * pair + 1].frame;
    ASSERT_EQ(l.hand, Hand::Left);
    ASSERT_EQ(r.hand, Hand::Right);
    float pos_err[4] = {}, ang_err[4] = {};
    for (std::size_t k = 0; k < 4; ++k) {
      const Matrix3f& h = reflections[k];
      for (std::size_t j = 1; j < kJointCount; ++j) {  // palm: not recorded
        const Vector3f p = h * l.joints[j].position;
        // Identity: no mirror; otherwise the reflected, re-righthanded frame H R Mx.
        const Matrix3f rot_l = k == 0 ? l.joints[j].orientation.toRotationMatrix()
                                      : Matrix3f(h * l.joints[j].orientation.toRotationMatrix() * mx);
        pos_err[k] = std::max(pos_err[k], (p - r.joints[j].position).norm());
        ang_err[k] = std::max(ang_err[k], Quaternionf(rot_l).angularDistance(r.joints[j].orientation) / kDeg);
      }
    }
    for (std::size_t k : {0u, 2u, 3u}) {
      EXPECT_LT(pos_err[1], pos_err[k]) << "pair " << pair << " reflection " << k;
      EXPECT_LT(ang_err[1], ang_err[k]) << "pair " << pair << " reflection " << k;
    }
    // mirror_x is that YZ reflection, applied to quaternions directly.
    for (std::size_t j = 1; j < kJointCount; ++j) {
      const Quaternionf via_rule = mirror_x(l.joints[j].orientation);
      const Quaternionf via_matrix(Matrix3f(mx * l.joints[j].orientation.toRotationMatrix() * mx));
      EXPECT_GT(std::abs(via_rule.normalized().dot(via_matrix)), 1.0f - 1e-5f);
    }
    if (pair < 4) {  // measured: 6..11 mm, 9..19 degrees
      EXPECT_LT(pos_err[1], 0.012f) << "pair " << pair;
      EXPECT_LT(ang_err[1], 20.0f) << "pair " << pair;
    }
  }
}

TEST(Mirror, RealQuestLeftAndRightFistsGiveCloseFeatures) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto poses = read_quest_poses();
  ASSERT_EQ(poses.size(), 14u);
  ASSERT_EQ(poses[0].label, "fist");
  ASSERT_EQ(poses[1].label, "fist");
  const Features left = features_of(poses[0].frame);
  const Features right = features_of(poses[1].frame);
  // Two real hands, not exact mirror images: measured 0.064 (qx of Thumb3 and
  // ThumbTip, whose phalanges differ by 9 degrees); unmirrored they differ by 1.25.
  const float d = max_abs_diff(left, right);
  EXPECT_LT(d, 0.08f);
  EXPECT_GT(d, 1e-4f);  // really two recordings
  HandFrame unmirrored = poses[0].frame;
  unmirrored.hand = Hand::Right;
  EXPECT_GT(max_abs_diff(features_of(unmirrored), right), 0.5f);
  // A real right point is further from the right fist than the left fist is.
  ASSERT_EQ(poses[7].label, "pointing");
  EXPECT_GT(max_abs_diff(features_of(poses[7].frame), right), 4.0f * d);
}

// ---------------------------------------------------- quaternion sign rule

TEST(SignRule, ReferenceTableFollowsTheDocumentedHalfCurledHand) {
  const Quaternionf thumb = Quaternionf(0.727061f, 0.058005f, 0.323027f, 0.603051f);
  const auto expect = [](OculusBone b, const Quaternionf& q) {
    const auto& r = kPaper168SignReference[index_of(b)];
    EXPECT_TRUE(Quaternionf(r[3], r[0], r[1], r[2]).coeffs().isApprox(q.coeffs(), 1e-5f)) << oculus_bone_name(b);
  };
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
    const auto& r = kPaper168SignReference[b];
    EXPECT_NEAR(Eigen::Vector4f(r[0], r[1], r[2], r[3]).norm(), 1.0f, 1e-5f) << kOculusBoneNames[b];
  }
  expect(OculusBone::WristRoot, Quaternionf::Identity());
  expect(OculusBone::ForearmStub, Quaternionf::Identity());
  expect(OculusBone::Thumb0, thumb);
  expect(OculusBone::Thumb1, thumb);
  expect(OculusBone::Thumb2, thumb * flex(30.0f));
  expect(OculusBone::Thumb3, thumb * flex(65.0f));
  expect(OculusBone::ThumbTip, thumb * flex(65.0f));
  expect(OculusBone::Pinky0, Quaternionf::Identity());
  for (OculusBone b : {OculusBone::Index1, OculusBone::Middle1, OculusBone::Ring1, OculusBone::Pinky1}) expect(b, flex(30.0f));
  for (OculusBone b : {OculusBone::Index2, OculusBone::Middle2, OculusBone::Ring2, OculusBone::Pinky2}) expect(b, flex(85.0f));
  for (OculusBone b : {OculusBone::Index3, OculusBone::Middle3, OculusBone::Ring3, OculusBone::Pinky3,
                       OculusBone::IndexTip, OculusBone::MiddleTip, OculusBone::RingTip, OculusBone::PinkyTip}) {
    expect(b, flex(120.0f));
  }
}

TEST(SignRule, CanonicalSignPicksTheHemisphereOfTheReference) {
  const Quaternionf ref = flex(85.0f);
  const Quaternionf q = flex(170.0f);  // w < 0 already: a naive rule would flip it
  EXPECT_EQ(canonical_sign(q, ref).coeffs(), q.coeffs());
  EXPECT_EQ(canonical_sign(Quaternionf(-q.coeffs()), ref).coeffs(), q.coeffs());
  EXPECT_GE(canonical_sign(flex(-100.0f), ref).coeffs().dot(ref.coeffs()), 0.0f);
}

TEST(SignRule, QAndMinusQGiveTheSameFeatures) {
  for (Hand hand : {Hand::Right, Hand::Left}) {
    HandFrame f = synthetic_right_hand(0.8f);
    if (hand == Hand::Left) f = mirrored_in_world(f, Vector3f(0.0f, 1.0f, 0.0f), 1.0f);
    const Features base = features_of(f);
    HandFrame all = f, some = f;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      all.joints[j].orientation.coeffs() *= -1.0f;
      if (j % 2 == 1) some.joints[j].orientation.coeffs() *= -1.0f;  // includes the wrist
    }
    EXPECT_LT(max_abs_diff(features_of(all), base), 1e-6f) << hand_name(hand);
    EXPECT_LT(max_abs_diff(features_of(some), base), 1e-6f) << hand_name(hand);
  }
}

// From open hand to tight fist in small steps: no feature may jump. The same
// sweep under a naive "w >= 0" rule does jump (the intermediate phalanges
// cross 180 degrees), which shows the sweep reaches the dangerous region.
TEST(SignRule, FeaturesAreContinuousAcrossACurlSweep) {
  constexpr int kSteps = 200;
  Features prev = features_of(synthetic_right_hand(0.0f));
  float max_step = 0.0f, max_naive_step = 0.0f;
  auto naive = [](Features v) {
    for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
      if (v[7 * b + 6] < 0.0f) {
        for (std::size_t k = 3; k < 7; ++k) v[7 * b + k] = -v[7 * b + k];
      }
    }
    return v;
  };
  for (int i = 1; i <= kSteps; ++i) {
    const Features cur = features_of(synthetic_right_hand(static_cast<float>(i) / kSteps));
    max_step = std::max(max_step, max_abs_diff(prev, cur));
    max_naive_step = std::max(max_naive_step, max_abs_diff(naive(prev), naive(cur)));
    prev = cur;
  }
  // A step turns a distal bone by at most 255/200 degrees: components move
  // by about sin(0.64 deg) = 0.011.
  EXPECT_LT(max_step, 0.03f);
  EXPECT_GT(max_naive_step, 0.5f);
  // The same for a left hand.
  prev = features_of(mirrored_in_world(synthetic_right_hand(0.0f), Vector3f(1.0f, 1.0f, 0.0f), 0.0f));
  float max_left = 0.0f;
  for (int i = 1; i <= kSteps; ++i) {
    const Features cur = features_of(mirrored_in_world(synthetic_right_hand(static_cast<float>(i) / kSteps), Vector3f(1.0f, 1.0f, 0.0f), 0.0f));
    max_left = std::max(max_left, max_abs_diff(prev, cur));
    prev = cur;
  }
  EXPECT_LT(max_left, 0.03f);
}

// On every real pose, every bone stays well inside its reference's hemisphere,
// so tracking noise cannot flip a sign; the naive rule's boundary instead runs
// right through the real fist.
TEST(SignRule, RealQuestPosesStayFarFromTheSignBoundary) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto poses = read_quest_poses();
  ASSERT_EQ(poses.size(), 14u);
  float closest = 180.0f;
  for (const QuestPose& p : poses) {
    const Features v = features_of(p.frame);
    for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
      const auto& r = kPaper168SignReference[b];
      const Quaternionf q(v[7 * b + 6], v[7 * b + 3], v[7 * b + 4], v[7 * b + 5]);
      const float to_ref = q.angularDistance(Quaternionf(r[3], r[0], r[1], r[2])) / kDeg;
      closest = std::min(closest, 180.0f - to_ref);
    }
  }
  EXPECT_GT(closest, 50.0f);  // measured 54.6 (curled ring distal phalanges)
  // The real right fist's intermediate phalanges: |w| < 0.2 wrist-relative.
  const HandFrame& fist = poses[1].frame;
  ASSERT_EQ(poses[1].label, "fist");
  for (Joint j : {Joint::IndexIntermediate, Joint::MiddleIntermediate, Joint::RingIntermediate, Joint::LittleIntermediate}) {
    EXPECT_LT(std::abs(fist[j].orientation.w()), 0.2f) << joint_name(j);
  }
}

// ------------------------------------------------------------ status codes

TEST(FeatureStatusCodes, InactiveMissingNonFinite) {
  const FeatureExtractor fx("paper168");
  Features out{};
  const HandFrame good = synthetic_right_hand(0.5f);
  EXPECT_EQ(fx.extract(good, out.data()), FeatureStatus::Ok);

  HandFrame f = good;
  f.active = false;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::HandInactive);
  f[Joint::Wrist].flags = 0;  // inactive wins
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::HandInactive);

  for (std::size_t j = 0; j < kJointCount; ++j) {
    const bool needed = ((oculus24_joint_mask() >> j) & 1u) != 0;
    for (std::uint32_t drop : {location_flags::kPositionValid, location_flags::kOrientationValid}) {
      f = good;
      f.joints[j].flags &= ~drop;
      EXPECT_EQ(fx.extract(f, out.data()), needed ? FeatureStatus::MissingJoints : FeatureStatus::Ok)
          << kJointNames[j] << " without flag " << drop;
    }
  }
  // Tracked bits alone do not count; valid bits alone suffice.
  f = good;
  f[Joint::IndexDistal].flags = location_flags::kPositionTracked | location_flags::kOrientationTracked;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::MissingJoints);
  f = good;
  for (auto& j : f.joints) j.flags = location_flags::kPositionValid | location_flags::kOrientationValid;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::Ok);
  // Position-only sources (MediaPipe) cannot feed paper168.
  f = good;
  for (auto& j : f.joints) j.flags = location_flags::kPositionValid | location_flags::kPositionTracked;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::MissingJoints);

  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  f = good;
  f[Joint::RingTip].position.y() = nan;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  f = good;
  f[Joint::ThumbProximal].orientation.x() = nan;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  f = good;
  f[Joint::Wrist].position.z() = inf;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  f = good;
  f[Joint::Wrist].orientation.coeffs().setZero();  // no rotation at all
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  f = good;
  f[Joint::Palm].position.x() = nan;  // not read by paper168
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::Ok);
  f = good;
  f[Joint::IndexMetacarpal].orientation.w() = nan;  // nor this
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::Ok);

  // A collapsed bone (a runtime glitch): never classified, like a NaN.
  f = good;
  f[Joint::IndexTip].position = f[Joint::IndexDistal].position;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  f = good;
  f[Joint::ThumbMetacarpal].position = f[Joint::Wrist].position + Vector3f(0.0005f, 0.0f, 0.0f);
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  f = good;
  for (auto& j : f.joints) j.position = good[Joint::Wrist].position;  // every joint on the wrist
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::NonFinite);
  // Denormal offsets are finite and tiny: a hand that is otherwise fine stays fine.
  f = good;
  f[Joint::RingTip].position.x() += 1e-40f;
  EXPECT_EQ(fx.extract(f, out.data()), FeatureStatus::Ok);
}

// --------------------------------------------------------- per-frame cost

TEST(FeatureCost, NoHeapAllocationPerCall) {
  const FeatureExtractor fx("paper168");
  const HandFrame right = synthetic_right_hand(0.7f);
  const HandFrame left = mirrored_in_world(right, Vector3f(1.0f, 0.0f, 0.0f), 0.0f);
  HandFrame inactive = right;
  inactive.active = false;
  Features out{};
  // The counter works: an allocation made while counting is seen.
  long probed = 0;
  {
    const test::AllocationCounter counter;
    int* volatile probe = new int(1);  // volatile: the pair cannot be elided
    delete probe;
    probed = counter.count();
  }
  ASSERT_EQ(probed, 1);

  float sink = 0.0f;
  long allocations = 0;
  {
    const test::AllocationCounter counter;
    for (int i = 0; i < 1000; ++i) {
      const HandFrame& f = i % 3 == 0 ? right : i % 3 == 1 ? left : inactive;
      if (fx.extract(f, out.data()) == FeatureStatus::Ok) sink += out[50];
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// Reported, not asserted: test builds may be unoptimised or sanitised.
TEST(FeatureCost, TimePerExtract) {
  const FeatureExtractor fx("paper168");
  const HandFrame left = mirrored_in_world(synthetic_right_hand(0.7f), Vector3f(1.0f, 0.0f, 0.0f), 0.0f);
  Features out{};
  constexpr int kCalls = 20000;
  float sink = 0.0f;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kCalls; ++i) {
    fx.extract(left, out.data());
    sink += out[static_cast<std::size_t>(i) % 168];
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / kCalls;
  RecordProperty("ns_per_extract", std::to_string(ns));
  std::printf("paper168 extract: %.0f ns per call (sink %g)\n", ns, static_cast<double>(sink));
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace handloco
