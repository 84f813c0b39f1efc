// LocomotionController: each equation against values worked out by hand (the
// arithmetic is in the comments), plus the invariants that matter in use:
// Fixed is bit-exact, switches never jump, the wrist is read in tracking space
// (no feedback), and long sessions stay finite and unit.
//
// Conventions: tracking/world +X right, +Y up, -Z forward. Quaternions are
// written (w, x, y, z). A rotation by θ about unit axis a is
// (cos θ/2, sin θ/2 · a). c15 = cos 15°, s15 = sin 15°, h = √½.

#include "handloco/pipe/locomotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

namespace handloco {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
const double c15 = std::cos(kPi / 12);
const double s15 = std::sin(kPi / 12);
const double h = std::sqrt(0.5);
constexpr double kTol = 1e-12;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Quaterniond about(double deg, const Vector3d& axis) {
  return Quaterniond(Eigen::AngleAxisd(deg * kPi / 180.0, axis.normalized()));
}
Quaterniond yaw(double deg) { return about(deg, Vector3d::UnitY()); }

Pose pose(Vector3d p, Quaterniond q = Quaterniond::Identity()) { return Pose{p, q}; }

// q and -q are the same rotation: compare after putting b in a's hemisphere.
void expect_quat_near(const Quaterniond& actual, const Quaterniond& expected, double tol = kTol) {
  const double sign = actual.coeffs().dot(expected.coeffs()) < 0 ? -1.0 : 1.0;
  EXPECT_NEAR(actual.w(), sign * expected.w(), tol);
  EXPECT_NEAR(actual.x(), sign * expected.x(), tol);
  EXPECT_NEAR(actual.y(), sign * expected.y(), tol);
  EXPECT_NEAR(actual.z(), sign * expected.z(), tol);
}

void expect_vec_near(const Vector3d& actual, const Vector3d& expected, double tol = kTol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

// Bitwise equality of every component (memcmp per array: Pose has padding).
bool bit_equal(const Pose& a, const Pose& b) {
  return std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.orientation.coeffs().data(), b.orientation.coeffs().data(), 4 * sizeof(double)) == 0;
}

LocomotionParams params(Direction d, RotationFrame f = RotationFrame::Tracking) { return {d, f}; }

// ---------------------------------------------------------------- names

TEST(LocomotionNames, RoundTrip) {
  for (Mode m : {Mode::Fixed, Mode::Translation, Mode::Rotation}) {
    EXPECT_EQ(mode_from_name(mode_name(m)), m);
  }
  EXPECT_EQ(mode_name(Mode::Fixed), "fixed");
  EXPECT_EQ(mode_name(Mode::Translation), "translation");
  EXPECT_EQ(mode_name(Mode::Rotation), "rotation");
  EXPECT_FALSE(mode_from_name("Fixed").has_value());
  EXPECT_FALSE(mode_from_name("").has_value());
  for (Direction d : {Direction::ViewpointFollowsHand, Direction::WorldFollowsHand}) {
    EXPECT_EQ(direction_from_name(direction_name(d)), d);
  }
  for (RotationFrame f : {RotationFrame::Tracking, RotationFrame::Reference}) {
    EXPECT_EQ(rotation_frame_from_name(rotation_frame_name(f)), f);
  }
  EXPECT_EQ(direction_name(Direction::ViewpointFollowsHand), "viewpoint");  // as `replay --direction`
  EXPECT_EQ(direction_name(Direction::WorldFollowsHand), "world");
  EXPECT_EQ(rotation_frame_name(RotationFrame::Reference), "reference");
  EXPECT_FALSE(direction_from_name("x").has_value());
  EXPECT_FALSE(rotation_frame_from_name("x").has_value());
}

// ---------------------------------------------------------------- construction

TEST(Locomotion, StartsFixedAtInitialView) {
  const Pose v0 = pose({1, 2, 3}, yaw(40));
  LocomotionController c({}, v0);
  EXPECT_EQ(c.mode(), Mode::Fixed);
  expect_vec_near(c.view().position, v0.position, 0);
  expect_quat_near(c.view().orientation, v0.orientation);
}

TEST(Locomotion, RejectsUnusableView) {
  EXPECT_THROW(LocomotionController({}, pose({kNaN, 0, 0})), std::invalid_argument);
  EXPECT_THROW(LocomotionController({}, pose({0, 0, 0}, Quaterniond(0, 0, 0, 0))), std::invalid_argument);
  LocomotionController c;
  EXPECT_THROW(c.reset(pose({0, 0, 0}, Quaterniond(kNaN, 0, 0, 0))), std::invalid_argument);
}

TEST(Locomotion, NormalisesViewOrientation) {
  // (2, 0, 0, 0) is identity scaled by 2.
  LocomotionController c({}, pose({0, 0, 0}, Quaterniond(2, 0, 0, 0)));
  EXPECT_EQ(c.view().orientation.w(), 1.0);
}

// ---------------------------------------------------------------- translation

TEST(LocomotionTranslation, DisplacementGoesThroughOnsetViewOrientation) {
  // View at onset: P_v0 = (1, 2, 3), yawed 90° about +Y.
  // R_y(90°) maps (x, y, z) → (z, y, −x), so a tracking move of (0, 0, −0.1)
  // (wrist 0.1 m forward) becomes the world move (−0.1, 0, 0):
  // P_v = (1, 2, 3) + (−0.1, 0, 0) = (0.9, 2, 3).
  const Pose v0 = pose({1, 2, 3}, yaw(90));
  LocomotionController c({}, v0);
  const Vector3d w0(0.2, 1.0, -0.3);
  c.update(Mode::Translation, pose(w0, about(25, {1, 1, 0})));  // onset
  c.update(Mode::Translation, pose(w0 + Vector3d(0, 0, -0.1), about(60, {0, 1, 1})));
  expect_vec_near(c.view().position, {0.9, 2, 3});
  // Orientation is untouched, bit for bit, whatever the wrist's orientation does.
  EXPECT_TRUE(std::memcmp(c.view().orientation.coeffs().data(), LocomotionController({}, v0).view().orientation.coeffs().data(),
                          4 * sizeof(double)) == 0);
}

TEST(LocomotionTranslation, PitchedViewSendsForwardUp) {
  // View pitched 90° about +X: R_x(90°) maps (x, y, z) → (x, −z, y), so the
  // forward move (0, 0, −0.1) becomes (0, 0.1, 0): looking up, forward is up.
  LocomotionController c({}, pose({0, 0, 0}, about(90, Vector3d::UnitX())));
  c.update(Mode::Translation, pose({0, 0, 0}));
  c.update(Mode::Translation, pose({0, 0, -0.1}));
  expect_vec_near(c.view().position, {0, 0.1, 0});
}

TEST(LocomotionTranslation, WorldFollowsHandMovesTheOtherWay) {
  // Same as above with the sign flipped: (1, 2, 3) − (−0.1, 0, 0) = (1.1, 2, 3).
  LocomotionController c(params(Direction::WorldFollowsHand), pose({1, 2, 3}, yaw(90)));
  const Vector3d w0(0.2, 1.0, -0.3);
  c.update(Mode::Translation, pose(w0));
  c.update(Mode::Translation, pose(w0 + Vector3d(0, 0, -0.1)));
  expect_vec_near(c.view().position, {1.1, 2, 3});
}

TEST(LocomotionTranslation, FromOnsetNotIncremental) {
  // Wrist goes +0.3 along X and back: the view returns exactly to P_v0.
  LocomotionController c({}, pose({5, 0, 0}));
  c.update(Mode::Translation, pose({0.1, 0.2, 0.3}));
  c.update(Mode::Translation, pose({0.4, 0.2, 0.3}));
  expect_vec_near(c.view().position, {5.3, 0, 0});
  c.update(Mode::Translation, pose({0.1, 0.2, 0.3}));
  EXPECT_EQ(c.view().position, Vector3d(5, 0, 0));
}

// ---------------------------------------------------------------- rotation: reference equation

TEST(LocomotionRotationReference, MatchesHandComputedQuaternion) {
  // q_w0 = R_z(90°) = (h, 0, 0, h): palm sideways.
  // q_wt = R_y(30°)·q_w0 = (c15, 0, s15, 0)·(h, 0, 0, h).
  //   Hamilton product (w1,v1)(w2,v2) = (w1w2 − v1·v2, w1v2 + w2v1 + v1×v2):
  //   w = c15·h; v = (0,0,c15·h) + (0,h·s15,0) + (0,s15,0)×(0,0,h) = (h s15, h s15, h c15)
  //   q_wt = h(c15, s15, s15, c15).
  // B = q_w0⁻¹ q_wt = (h,0,0,−h)·h(c15,s15,s15,c15):
  //   w = h²c15 + h²c15 = c15;  v = h²(s15,s15,c15) + (0,0,−h²c15) + (h²s15, −h²s15, 0) = (s15, 0, 0)
  //   B = (c15, s15, 0, 0) = R_x(30°).
  // q_v0 = R_y(90°) = (h, 0, h, 0).
  // q_v = B·q_v0: w = c15·h; v = (0, c15 h, 0) + (h s15, 0, 0) + (s15,0,0)×(0,h,0) = (h s15, h c15, h s15)
  //   q_v = h(c15, s15, c15, s15).
  const Quaterniond q_w0(h, 0, 0, h);
  const Quaterniond q_wt = yaw(30) * q_w0;
  LocomotionController c(params(Direction::ViewpointFollowsHand, RotationFrame::Reference),
                         pose({1, 2, 3}, Quaterniond(h, 0, h, 0)));
  c.update(Mode::Rotation, pose({0, 1, 0}, q_w0));
  c.update(Mode::Rotation, pose({0.05, 1, 0}, q_wt));  // position moves too: ignored
  expect_quat_near(c.view().orientation, Quaterniond(h * c15, h * s15, h * c15, h * s15));
  EXPECT_EQ(c.view().position, Vector3d(1, 2, 3));
}

TEST(LocomotionRotationReference, WorldFollowsHandInvertsTheDelta) {
  // B⁻¹ = (c15, −s15, 0, 0). B⁻¹·q_v0 = (c15,−s15,0,0)·(h,0,h,0):
  //   w = c15 h; v = (0, c15 h, 0) + (−h s15, 0, 0) + (−s15,0,0)×(0,h,0) = (−h s15, h c15, −h s15)
  //   q_v = h(c15, −s15, c15, −s15).
  const Quaterniond q_w0(h, 0, 0, h);
  LocomotionController c(params(Direction::WorldFollowsHand, RotationFrame::Reference),
                         pose({0, 0, 0}, Quaterniond(h, 0, h, 0)));
  c.update(Mode::Rotation, pose({0, 0, 0}, q_w0));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30) * q_w0));
  expect_quat_near(c.view().orientation, Quaterniond(h * c15, -h * s15, h * c15, -h * s15));
}

// ---------------------------------------------------------------- rotation: tracking frame

TEST(LocomotionRotationTracking, YawAddsToOnsetYaw) {
  // View yawed 90°, hand yawed 30° about +Y: q_v0·D = R_y(90°)R_y(30°) = R_y(120°)
  // = (cos 60°, 0, sin 60°, 0) = (0.5, 0, √3/2, 0). Independent of the wrist's
  // onset orientation, so try identity and palm-sideways.
  for (const Quaterniond& q_w0 : {Quaterniond::Identity(), Quaterniond(h, 0, 0, h), about(70, {1, -2, 0.5})}) {
    LocomotionController c({}, pose({1, 2, 3}, yaw(90)));
    c.update(Mode::Rotation, pose({0, 1, 0}, q_w0));
    c.update(Mode::Rotation, pose({0, 1, 0}, yaw(30) * q_w0));
    expect_quat_near(c.view().orientation, Quaterniond(0.5, 0, std::sqrt(3.0) / 2, 0));
    EXPECT_EQ(c.view().position, Vector3d(1, 2, 3));
  }
}

TEST(LocomotionRotationTracking, WorldFollowsHandTurnsTheOtherWay) {
  // q_v0·D⁻¹ = R_y(90°)R_y(−30°) = R_y(60°) = (cos 30°, 0, sin 30°, 0) = (√3/2, 0, 0.5, 0).
  LocomotionController c(params(Direction::WorldFollowsHand), pose({0, 0, 0}, yaw(90)));
  const Quaterniond q_w0(h, 0, 0, h);
  c.update(Mode::Rotation, pose({0, 0, 0}, q_w0));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30) * q_w0));
  expect_quat_near(c.view().orientation, Quaterniond(std::sqrt(3.0) / 2, 0, 0.5, 0));
}

TEST(LocomotionRotationTracking, TurnsAboutTheViewsOwnAxis) {
  // With a pitched-and-rolled view at onset, a hand yaw D about tracking +Y
  // must turn the view about the VIEW's up axis R(q_v0)·Y (the world axis the
  // operator sees as up), by the same 30°: q_v q_v0⁻¹ = q_v0 D q_v0⁻¹.
  const Quaterniond q_v0 = about(35, {1, 0, 0.4});
  LocomotionController c({}, pose({0, 0, 0}, q_v0));
  const Quaterniond q_w0 = about(50, {0.3, 1, -1});
  c.update(Mode::Rotation, pose({0, 0, 0}, q_w0));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30) * q_w0));
  const Eigen::AngleAxisd turn(c.view().orientation * q_v0.conjugate());
  EXPECT_NEAR(turn.angle(), 30 * kPi / 180, kTol);
  expect_vec_near(turn.axis(), q_v0 * Vector3d::UnitY());
}

// ---------------------------------------------------------------- the worked example (docs/locomotion.md)

TEST(LocomotionRotation, PalmSidewaysReferenceAndTrackingDiffer) {
  // Onset: view identity; wrist rolled palm-sideways, q_w0 = R_z(90°).
  // Hand yaws 30° about tracking +Y: q_wt = R_y(30°) q_w0.
  // Tracking:  q_v = D = R_y(30°) = (c15, 0, s15, 0). Forward (0,0,−1) → (−sin 30°, 0, −cos 30°)
  //            = (−0.5, 0, −√3/2): a 30° turn left about up; up stays (0, 1, 0).
  // Reference: q_v = B = R_x(30°) = (c15, s15, 0, 0) (derived above). Forward → (0, sin 30°, −cos 30°)
  //            = (0, 0.5, −√3/2): the view PITCHES up 30° although the hand yawed.
  const Quaterniond q_w0(h, 0, 0, h);
  const Quaterniond q_wt = yaw(30) * q_w0;
  const Vector3d fwd(0, 0, -1);
  const Vector3d up(0, 1, 0);

  LocomotionController tracking(params(Direction::ViewpointFollowsHand, RotationFrame::Tracking));
  tracking.update(Mode::Rotation, pose({0, 0, 0}, q_w0));
  tracking.update(Mode::Rotation, pose({0, 0, 0}, q_wt));
  expect_quat_near(tracking.view().orientation, Quaterniond(c15, 0, s15, 0));
  expect_vec_near(tracking.view().orientation * fwd, {-0.5, 0, -std::sqrt(3.0) / 2});
  expect_vec_near(tracking.view().orientation * up, up);

  LocomotionController reference(params(Direction::ViewpointFollowsHand, RotationFrame::Reference));
  reference.update(Mode::Rotation, pose({0, 0, 0}, q_w0));
  reference.update(Mode::Rotation, pose({0, 0, 0}, q_wt));
  expect_quat_near(reference.view().orientation, Quaterniond(c15, s15, 0, 0));
  expect_vec_near(reference.view().orientation * fwd, {0, 0.5, -std::sqrt(3.0) / 2});
}

TEST(LocomotionRotation, ReferenceEqualsTrackingWhenWristAlignedAndViewYawOnly) {
  // q_w0 = I and q_v0 a pure yaw: B = D and D commutes with q_v0, so both give R_y(120°).
  for (RotationFrame f : {RotationFrame::Tracking, RotationFrame::Reference}) {
    LocomotionController c(params(Direction::ViewpointFollowsHand, f), pose({0, 0, 0}, yaw(90)));
    c.update(Mode::Rotation, pose({0, 0, 0}));
    c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30)));
    expect_quat_near(c.view().orientation, Quaterniond(0.5, 0, std::sqrt(3.0) / 2, 0));
  }
}

// ---------------------------------------------------------------- fixed

TEST(LocomotionFixed, BitExactOver10000WanderingFrames) {
  LocomotionController c({}, pose({0.3, 1.7, -2.1}, about(17, {1, 2, 3})));
  // Move the view to a pose with "ugly" bits first.
  c.update(Mode::Translation, pose({0.1, 0.2, 0.3}, about(5, {1, 0, 0})));
  c.update(Mode::Translation, pose({0.137, 0.251, 0.293}, about(9, {1, 0, 0})));
  c.update(Mode::Rotation, pose({0.1, 0.2, 0.3}, about(11, {0, 1, 0.2})));
  c.update(Mode::Rotation, pose({0.1, 0.2, 0.3}, about(37, {0.1, 1, 0.2})));
  const Pose held = c.view();

  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 0.01);
  Vector3d p(0.1, 0.2, 0.3);
  Quaterniond q = Quaterniond::Identity();
  for (int i = 0; i < 10000; ++i) {
    p += Vector3d(step(rng), step(rng), step(rng));
    q = (q * Quaterniond(1, step(rng), step(rng), step(rng))).normalized();
    const Pose& out = c.update(Mode::Fixed, pose(p, q));
    ASSERT_TRUE(bit_equal(out, held)) << "frame " << i;
    ASSERT_EQ(out.position.x(), held.position.x());
    ASSERT_EQ(out.orientation.w(), held.orientation.w());
  }
  EXPECT_EQ(c.mode(), Mode::Fixed);
}

// ---------------------------------------------------------------- switches

TEST(LocomotionSwitch, NoJumpAtAnySwitch) {
  // Visit every ordered pair of distinct modes with a wrist that keeps moving
  // and turning; at each switch the view must equal the view just before, bit
  // for bit, and the frame after must continue from there (small step only).
  const Mode seq[] = {Mode::Fixed,    Mode::Translation, Mode::Rotation, Mode::Fixed,
                      Mode::Rotation, Mode::Translation, Mode::Fixed};
  for (LocomotionParams prm : {params(Direction::ViewpointFollowsHand, RotationFrame::Tracking),
                               params(Direction::WorldFollowsHand, RotationFrame::Reference)}) {
    LocomotionController c(prm, pose({1, 0, -1}, yaw(10)));
    int frame = 0;
    auto wrist = [&frame] {
      const double t = frame * 0.01;
      return pose({0.2 * std::sin(t), 1 + 0.1 * std::cos(1.3 * t), -0.3 + 0.05 * t},
                  about(20 * t, {std::sin(t), 1, 0.3}));
    };
    for (Mode m : seq) {
      const Pose before = c.view();
      c.update(m, wrist());
      ++frame;
      ASSERT_TRUE(bit_equal(c.view(), before)) << "switch to " << mode_name(m);
      ASSERT_EQ(c.mode(), m);
      for (int i = 0; i < 50; ++i, ++frame) {
        const Pose prev = c.view();
        c.update(m, wrist());
        // Wrist steps ≤ ~2 mm and ~0.2° per frame: the view must not step more than that.
        ASSERT_LT((c.view().position - prev.position).norm(), 0.01);
        ASSERT_LT(c.view().orientation.angularDistance(prev.orientation), 0.01);
      }
    }
  }
}

TEST(LocomotionSwitch, TranslationRotationTranslationContinues) {
  // Fist: wrist forward 0.1 → view (0, 0, −0.1).
  // Point: wrist yaws 90° → view yaw 90°, position unchanged.
  // Fist again: wrist forward 0.1 in tracking → world R_y(90°)(0,0,−0.1) = (−0.1, 0, 0)
  //   → view (−0.1, 0, −0.1).
  LocomotionController c;
  c.update(Mode::Translation, pose({0, 1, 0}));
  c.update(Mode::Translation, pose({0, 1, -0.1}));
  expect_vec_near(c.view().position, {0, 0, -0.1});
  c.update(Mode::Rotation, pose({0, 1, -0.1}));
  c.update(Mode::Rotation, pose({0, 1, -0.1}, yaw(90)));
  expect_quat_near(c.view().orientation, yaw(90));
  expect_vec_near(c.view().position, {0, 0, -0.1});
  c.update(Mode::Translation, pose({0, 1, -0.1}, yaw(90)));
  expect_vec_near(c.view().position, {0, 0, -0.1});
  c.update(Mode::Translation, pose({0, 1, -0.2}, yaw(90)));
  expect_vec_near(c.view().position, {-0.1, 0, -0.1});
}

// ---------------------------------------------------------------- reanchor

TEST(LocomotionReanchor, TranslationContinuesFromNewAnchor) {
  // Fist, wrist +0.1 X → view +0.1 X. Tracking loss: the wrist reappears at
  // +0.5 X; reanchor() there. No jump; a further +0.05 gives view +0.15.
  LocomotionController c;
  c.update(Mode::Translation, pose({0, 0, 0}));
  c.update(Mode::Translation, pose({0.1, 0, 0}));
  const Pose before = c.view();
  c.reanchor(pose({0.5, 0, 0}));
  EXPECT_TRUE(bit_equal(c.view(), before));
  EXPECT_EQ(c.mode(), Mode::Translation);
  c.update(Mode::Translation, pose({0.5, 0, 0}));
  expect_vec_near(c.view().position, {0.1, 0, 0});
  c.update(Mode::Translation, pose({0.55, 0, 0}));
  expect_vec_near(c.view().position, {0.15, 0, 0});
}

TEST(LocomotionReanchor, RotationContinuesFromNewAnchor) {
  // Point: wrist yaw 0 → 30° → view yaw 30°. Re-anchor at wrist yaw −50°
  // (the wrist came back differently); then yaw −50° → −40° adds 10° → view yaw 40°.
  LocomotionController c;
  c.update(Mode::Rotation, pose({0, 0, 0}));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30)));
  c.reanchor(pose({0, 0, 0}, yaw(-50)));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(-50)));
  expect_quat_near(c.view().orientation, yaw(30));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(-40)));
  expect_quat_near(c.view().orientation, yaw(40));
}

TEST(LocomotionReanchor, UnusableWristDefersToNextUpdate) {
  LocomotionController c;
  c.update(Mode::Translation, pose({0, 0, 0}));
  c.update(Mode::Translation, pose({0.1, 0, 0}));
  c.reanchor(pose({kNaN, 0, 0}));
  c.update(Mode::Translation, pose({0.7, 0, 0}));  // becomes the onset
  expect_vec_near(c.view().position, {0.1, 0, 0});
  c.update(Mode::Translation, pose({0.8, 0, 0}));
  expect_vec_near(c.view().position, {0.2, 0, 0});
}

TEST(LocomotionReset, BackToFixedAtView) {
  LocomotionController c;
  c.update(Mode::Translation, pose({0, 0, 0}));
  c.update(Mode::Translation, pose({0.1, 0, 0}));
  const Pose target = pose({4, 5, 6}, yaw(45));
  c.reset(target);
  EXPECT_EQ(c.mode(), Mode::Fixed);
  EXPECT_EQ(c.view().position, target.position);
  // Translation after reset starts from the reset view and the wrist then.
  c.update(Mode::Translation, pose({0.1, 0, 0}));
  EXPECT_EQ(c.view().position, target.position);
  c.update(Mode::Fixed, pose({9, 9, 9}));
  EXPECT_EQ(c.view().position, target.position);
}

// ---------------------------------------------------------------- feedback

TEST(LocomotionFeedback, StillWristInTrackingMeansStillView) {
  // Fist; the wrist moves 0.1 m along +X once and then stays still IN TRACKING
  // SPACE for 1,000 frames. The view must stay exactly at P_v0 + 0.1 X.
  //
  // Why this catches the feedback bug: a controller that measured the wrist in
  // the moved world, w_world = P_v + R(q_v) w_tracking, would see
  //   ΔP(t) = w_world(t) − w_world(0) = (P_v(t) − P_v0) + 0.1 X
  // and set P_v(t+1) = P_v0 + ΔP(t) = P_v(t) + 0.1 X: the view's own motion
  // re-enters ΔP and it drifts 0.1 m per frame → 100 m after 1,000 frames.
  // NaiveWorldWrist below is exactly that bug, and this test's check fails on it.
  const Vector3d p_v0(1, 2, 3);
  LocomotionController c({}, pose(p_v0));
  c.update(Mode::Translation, pose({0, 1, 0}));
  c.update(Mode::Translation, pose({0.1, 1, 0}));
  const Pose after_move = c.view();
  expect_vec_near(after_move.position, p_v0 + Vector3d(0.1, 0, 0));
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(bit_equal(c.update(Mode::Translation, pose({0.1, 1, 0})), after_move)) << "frame " << i;
  }

  struct NaiveWorldWrist {  // the bug, for contrast
    Vector3d view{1, 2, 3};
    Vector3d view0 = view;
    std::optional<Vector3d> wrist0_world;
    void update(const Vector3d& wrist_tracking) {
      const Vector3d w = view + wrist_tracking;  // identity orientation: R(q_v) = I
      if (!wrist0_world) wrist0_world = w;
      view = view0 + (w - *wrist0_world);
    }
  } naive;
  naive.update({0, 1, 0});
  naive.update({0.1, 1, 0});
  for (int i = 0; i < 1000; ++i) naive.update({0.1, 1, 0});
  EXPECT_GT((naive.view - (p_v0 + Vector3d(0.1, 0, 0))).norm(), 99.0);  // it ran away
}

TEST(LocomotionFeedback, StillWristMeansStillViewInRotation) {
  // Same for rotation: turn once by 30°, then hold the wrist for 1,000 frames.
  LocomotionController c({}, pose({0, 0, 0}, yaw(90)));
  c.update(Mode::Rotation, pose({0, 0, 0}));
  c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30)));
  const Pose after_turn = c.view();
  expect_quat_near(after_turn.orientation, yaw(120));
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(bit_equal(c.update(Mode::Rotation, pose({0, 0, 0}, yaw(30))), after_turn)) << "frame " << i;
  }
}

// ---------------------------------------------------------------- robustness

TEST(LocomotionRobustness, UnusableWristHoldsAndReanchorsOnNextFrame) {
  const double inf = std::numeric_limits<double>::infinity();
  const Pose bad[] = {
      pose({kNaN, 0, 0}),
      pose({0, inf, 0}),
      pose({0, 0, 0}, Quaterniond(kNaN, 0, 0, 0)),
      pose({0, 0, 0}, Quaterniond(1, inf, 0, 0)),
      pose({0, 0, 0}, Quaterniond(0, 0, 0, 0)),  // cannot be normalised
  };
  for (const Pose& b : bad) {
    LocomotionController c;
    c.update(Mode::Translation, pose({0, 0, 0}));
    c.update(Mode::Translation, pose({0.1, 0, 0}));
    const Pose before = c.view();
    EXPECT_TRUE(bit_equal(c.update(Mode::Translation, b), before));
    EXPECT_EQ(c.mode(), Mode::Fixed);
    // The wrist comes back 0.4 m away: re-anchored, no jump.
    EXPECT_TRUE(bit_equal(c.update(Mode::Translation, pose({0.5, 0, 0})), before));
    EXPECT_EQ(c.mode(), Mode::Translation);
    c.update(Mode::Translation, pose({0.6, 0, 0}));
    expect_vec_near(c.view().position, {0.2, 0, 0});
  }
}

TEST(LocomotionRobustness, UnusableWristInFixedStillReanchorsAfter) {
  // Fixed → glitch → Fixed must not leave stale anchors behind.
  LocomotionController c;
  c.update(Mode::Fixed, pose({0, 0, 0}));
  c.update(Mode::Fixed, pose({kNaN, 0, 0}));
  c.update(Mode::Translation, pose({0.3, 0, 0}));
  c.update(Mode::Translation, pose({0.4, 0, 0}));
  expect_vec_near(c.view().position, {0.1, 0, 0});
}

TEST(LocomotionRobustness, NonUnitWristQuaternionIsNormalised) {
  // 3·R_y(30°) is the same rotation as R_y(30°): view yaw 90° + 30° = 120°.
  LocomotionController c({}, pose({0, 0, 0}, yaw(90)));
  c.update(Mode::Rotation, pose({0, 0, 0}, Quaterniond(0.5, 0, 0, 0)));
  Quaterniond q = yaw(30);
  q.coeffs() *= 3.0;
  c.update(Mode::Rotation, pose({0, 0, 0}, q));
  expect_quat_near(c.view().orientation, yaw(120));
}

TEST(LocomotionRobustness, LongRandomSessionStaysFiniteAndUnit) {
  for (LocomotionParams prm : {params(Direction::ViewpointFollowsHand, RotationFrame::Tracking),
                               params(Direction::ViewpointFollowsHand, RotationFrame::Reference),
                               params(Direction::WorldFollowsHand, RotationFrame::Tracking),
                               params(Direction::WorldFollowsHand, RotationFrame::Reference)}) {
    LocomotionController c(prm, pose({0, 0, 0}, about(33, {1, 1, 1})));
    std::mt19937 rng(12345);
    std::normal_distribution<double> step(0.0, 0.02);
    std::uniform_int_distribution<int> pick(0, 2);
    std::uniform_int_distribution<int> dwell(1, 120);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Vector3d p(0, 1, -0.3);
    Quaterniond q = Quaterniond::Identity();
    Mode m = Mode::Fixed;
    int left = 0;
    for (int i = 0; i < 100000; ++i) {
      if (left-- <= 0) {
        m = static_cast<Mode>(pick(rng));
        left = dwell(rng);
      }
      p += Vector3d(step(rng), step(rng), step(rng));
      // Float-like, not-quite-unit wrist quaternions, as tracking delivers.
      q = Quaterniond(q.coeffs() + Eigen::Vector4d(step(rng), step(rng), step(rng), step(rng))).normalized();
      Quaterniond fed = q;
      fed.coeffs() *= 1.0 + 1e-7 * step(rng);
      Pose w = pose(p, fed);
      if (u(rng) < 0.002) w.position.y() = kNaN;  // occasional tracking glitch
      if (i % 5000 == 0) c.reanchor(w);
      const Pose& v = c.update(m, w);
      ASSERT_TRUE(v.position.allFinite()) << i;
      ASSERT_TRUE(v.orientation.coeffs().allFinite()) << i;
      ASSERT_NEAR(v.orientation.norm(), 1.0, kTol) << i;
    }
  }
}

// ---------------------------------------------------------------- grab the world (fist_mode translate_yaw)

LocomotionParams grab(Direction d = Direction::ViewpointFollowsHand) {
  LocomotionParams p = params(d);
  p.fist_mode = FistMode::TranslateYaw;
  return p;
}

TEST(LocomotionFistMode, Names) {
  for (FistMode m : {FistMode::Translate, FistMode::TranslateYaw}) EXPECT_EQ(fist_mode_from_name(fist_mode_name(m)), m);
  EXPECT_EQ(fist_mode_name(FistMode::TranslateYaw), "translate_yaw");
  EXPECT_EQ(LocomotionParams{}.fist_mode, FistMode::Translate);  // the reference is the default
  EXPECT_FALSE(fist_mode_from_name("yaw").has_value());
}

TEST(LocomotionFistMode, TranslateIsTheReferenceEquationBitForBit) {
  // A wandering, turning wrist with a head, in every mode: in Translation the
  // view is P_v0 + R(q_v0)·(P_w − P_w0) evaluated exactly as before this
  // option existed, its orientation the onset's, bit for bit; and a controller
  // told Translate explicitly matches the default one bit for bit everywhere.
  LocomotionParams explicit_translate;
  explicit_translate.fist_mode = FistMode::Translate;
  LocomotionController c({}, pose({1, 0, -1}, yaw(10)));
  LocomotionController e(explicit_translate, pose({1, 0, -1}, yaw(10)));
  const Pose head = pose({0.3, 1.6, 0.2}, yaw(-15));
  const Mode seq[] = {Mode::Translation, Mode::Rotation, Mode::Translation, Mode::Fixed, Mode::Translation};
  int frame = 0;
  for (Mode m : seq) {
    Pose v0, w0;
    for (int i = 0; i < 60; ++i, ++frame) {
      const double t = frame * 0.01;
      LocomotionInput in;
      in.mode = m;
      in.head = &head;
      in.wrist = pose({0.2 * std::sin(t), 1 + 0.1 * std::cos(1.3 * t), -0.3 + 0.05 * t},
                      about(20 * t, {std::sin(t), 1, 0.3}));
      if (i == 0) v0 = c.view();
      c.update(in);
      e.update(in);
      ASSERT_TRUE(bit_equal(c.view(), e.view())) << frame;
      if (i == 0) w0 = in.wrist;
      if (m != Mode::Translation) continue;
      const Vector3d expected = v0.position + Vector3d(v0.orientation * Vector3d(in.wrist.position - w0.position));
      ASSERT_TRUE(bit_equal(c.view(), Pose{expected, v0.orientation})) << frame;
    }
  }
}

TEST(LocomotionFistMode, WristYawOf30DegreesTurnsTheView30AboutUp) {
  // View at onset yawed 20°; the fist yaws 30° about +Y without moving:
  // q_v = q_v0 · R_y(30°) = R_y(50°) (WorldFollowsHand: R_y(−10°)). No head:
  // the pivot is the tracking origin, so the position stays P_v0.
  for (Direction d : {Direction::ViewpointFollowsHand, Direction::WorldFollowsHand}) {
    LocomotionController c(grab(d), pose({1, 2, 3}, yaw(20)));
    const Quaterniond q_w0 = about(35, {0.2, 1, 0.4});  // any onset wrist
    c.update(Mode::Translation, pose({0.1, 1, -0.3}, q_w0));
    c.update(Mode::Translation, pose({0.1, 1, -0.3}, yaw(30) * q_w0));
    expect_quat_near(c.view().orientation, yaw(d == Direction::ViewpointFollowsHand ? 50 : -10));
    expect_vec_near(c.view().position, {1, 2, 3});
  }
}

TEST(LocomotionFistMode, PureTranslationMovesAsTranslateDoes) {
  // Without a turn of the wrist the two fist modes agree (to rounding: the
  // yaw path composes q_v0 with the identity), with a head and a gain.
  LocomotionParams ref;
  ref.translation_gain = 2.5;
  LocomotionParams yawing = grab();
  yawing.translation_gain = 2.5;
  const Pose v0 = pose({1, 2, 3}, yaw(90));
  const Pose head = pose({0.3, 1.6, 0.2}, yaw(-15));
  LocomotionController a(ref, v0), b(yawing, v0);
  for (int i = 0; i <= 40; ++i) {
    LocomotionInput in;
    in.mode = Mode::Translation;
    in.head = &head;
    in.wrist = pose(Vector3d(0.2, 1.0, -0.3) + i * Vector3d(0.001, 0.002, -0.003), about(25, {1, 1, 0}));
    a.update(in);
    b.update(in);
    expect_vec_near(b.view().position, a.view().position);
    expect_quat_near(b.view().orientation, v0.orientation);
  }
  expect_vec_near(a.view().position, Vector3d(1, 2, 3) + yaw(90) * Vector3d(0.1, 0.2, -0.3));  // 2.5 × 40 steps
}

TEST(LocomotionFistMode, RollAndPitchOfTheWristDoNotTurnTheView) {
  for (const Vector3d& axis : {Vector3d(1, 0, 0), Vector3d(0, 0, 1), Vector3d(1, 0, 1)}) {
    LocomotionController c(grab(), pose({0, 0, 0}, yaw(20)));
    const Quaterniond q_w0 = about(35, {0.2, 1, 0.4});
    c.update(Mode::Translation, pose({0, 1, 0}, q_w0));
    c.update(Mode::Translation, pose({0, 1, 0}, about(40, axis) * q_w0));  // tracking-space pitch / roll
    expect_quat_near(c.view().orientation, yaw(20));
  }
  // A mixed turn keeps its twist about +Y only: up stays up.
  LocomotionController c(grab(), pose({0, 0, 0}));
  c.update(Mode::Translation, pose({0, 1, 0}));
  c.update(Mode::Translation, pose({0, 1, 0}, yaw(40) * about(20, Vector3d::UnitX())));
  expect_vec_near(c.view().orientation * Vector3d::UnitY(), Vector3d::UnitY());
}

TEST(LocomotionFistMode, TheHeadIsThePivotAndTheTranslationCarriesIt) {
  // Head 30 cm right, 20 cm behind, 1.6 m up (tracking); view at (2, 0, −1) yawed 40°.
  // The wrist only turns: the head's world position P_v + R(q_v)·h stays put.
  // Then it also moves 0.1 m forward: the head moves by R(q_v0)·(0, 0, −0.1) only.
  const Pose v0 = pose({2, 0, -1}, yaw(40));
  const Pose head = pose({0.3, 1.6, 0.2}, yaw(-15));
  const Vector3d head_world = v0.position + v0.orientation * head.position;
  LocomotionController c(grab(), v0);
  LocomotionInput in;
  in.mode = Mode::Translation;
  in.head = &head;
  const Vector3d w0(0.1, 1.2, -0.3);
  for (int i = 0; i <= 30; ++i) {
    in.wrist = pose(w0, yaw(i));
    c.update(in);
    expect_vec_near(c.view().position + c.view().orientation * head.position, head_world);
  }
  expect_quat_near(c.view().orientation, yaw(70));
  in.wrist = pose(w0 + Vector3d(0, 0, -0.1), yaw(30));
  c.update(in);
  expect_vec_near(c.view().position + c.view().orientation * head.position,
                  head_world + yaw(40) * Vector3d(0, 0, -0.1));
}

TEST(LocomotionFistMode, OnsetReturnsTheStoredViewAndSwitchesNeverJump) {
  // Onset after a rotation with a wrist yawed far from where the view is:
  // the first fist frame is the view before it, bit for bit.
  for (Direction d : {Direction::ViewpointFollowsHand, Direction::WorldFollowsHand}) {
    LocomotionController c(grab(d), pose({1, 0, -1}, yaw(10)));
    const Pose head = pose({0.3, 1.6, 0.2});
    LocomotionInput in;
    in.head = &head;
    in.mode = Mode::Rotation;
    in.wrist = pose({0, 1, 0});
    c.update(in);
    in.wrist = pose({0, 1, 0}, yaw(25) * about(10, Vector3d::UnitX()));
    c.update(in);
    for (Mode m : {Mode::Translation, Mode::Fixed, Mode::Translation}) {
      const Pose before = c.view();
      in.mode = m;
      in.wrist = pose({0.3, 1.1, -0.2}, about(70, {0.3, 1, 0.2}));
      c.update(in);
      EXPECT_TRUE(c.anchored());
      EXPECT_TRUE(bit_equal(c.view(), before)) << mode_name(m);
    }
  }
}

TEST(LocomotionFistMode, RotationGainAndSpeedGainShapeTheTurn) {
  // The incremental path: gain 2 doubles the yaw (10 + 2 × 30), and with the
  // speed gain a slow turn (below 20°/s) gets 0.5 of it; translation as usual.
  LocomotionParams p = grab();
  p.rotation_gain = 2.0;
  LocomotionController c(p, pose({0, 0, 0}, yaw(10)));
  for (int i = 0; i <= 30; ++i) c.update(Mode::Translation, pose({0.001 * i, 1, 0}, yaw(i)));
  expect_quat_near(c.view().orientation, yaw(70), 1e-9);
  expect_vec_near(c.view().position, yaw(10) * Vector3d(0.03, 0, 0), 1e-12);
  p = grab();
  p.speed_gain.enabled = true;
  LocomotionController s(p);
  LocomotionInput in;
  in.mode = Mode::Translation;
  in.dt_s = 0.1;  // 1° a frame: 10°/s, the slow end
  for (int i = 0; i <= 30; ++i) {
    in.wrist = pose({0, 1, 0}, yaw(i));
    s.update(in);
  }
  expect_quat_near(s.view().orientation, yaw(15), 1e-9);
}

}  // namespace
}  // namespace handloco
