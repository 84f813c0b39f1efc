// Comfort: the caps on the displayed view (speed, acceleration, turn rate),
// the vignette, and the locomotion shaping that serves comfort: the
// control-display gain, the speed-dependent gain, rotation axes, the head
// pivot (the head's world position stays put while rotating) and horizon
// levelling.
//
// Conventions as in test_locomotion.cpp: +X right, +Y up, -Z forward.

#include "handloco/pipe/comfort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "core/test_hands.hpp"
#include "handloco/pipe/locomotion.hpp"
#include "handloco/pipe/pipeline.hpp"

namespace handloco {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1.0 / 72.0;

Quaterniond about(double deg, const Vector3d& axis) {
  return Quaterniond(Eigen::AngleAxisd(deg * kPi / 180.0, axis.normalized()));
}
Quaterniond yaw(double deg) { return about(deg, Vector3d::UnitY()); }
Pose pose(Vector3d p, Quaterniond q = Quaterniond::Identity()) { return Pose{p, q}; }

// 100 frames of translation along +X that speed up by `acceleration` (m/s²) to
// `speed` (m/s), both within the caps; returns the target's last x.
double cruise_along_x(ComfortLimiter& c, double speed, double acceleration) {
  double x = 0.0, v = 0.0;
  for (int i = 0; i < 100; ++i) {
    v = std::min(speed, v + acceleration * kDt);
    x += v * kDt;
    c.update(pose({x, 0, 0}), Mode::Translation, Vector3d::Zero(), kDt);
  }
  return x;
}

bool bit_equal(const Pose& a, const Pose& b) {
  return std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.orientation.coeffs().data(), b.orientation.coeffs().data(), 4 * sizeof(double)) == 0;
}

ComfortParams caps() {
  ComfortParams c;
  c.enabled = true;
  c.max_linear_speed_mps = 1.4;
  c.max_linear_acceleration_mps2 = 5.0;
  c.max_angular_speed_dps = 60.0;
  return c;
}

// ---------------------------------------------------------------- limiter

TEST(ComfortOff, PassesTheTargetAndMeasuresIt) {
  ComfortLimiter c;  // disabled
  const ComfortOutput& o = c.update(pose({0.1, 0, 0}), Mode::Translation, Vector3d::Zero(), 0.1);
  EXPECT_TRUE(bit_equal(o.view, pose({0.1, 0, 0})));
  EXPECT_NEAR(o.linear_speed_mps, 1.0, 1e-12);
  EXPECT_EQ(o.vignette, 0.0);
}

TEST(ComfortCaps, WithinTheCapsTheViewIsTheTargetBitForBit) {
  ComfortLimiter c(caps(), pose({0, 0, 0}, yaw(10)));
  // 0.5 m/s after a gentle ramp (4.6 m/s^2 < 5): never limited.
  double x = 0.0, v = 0.0;
  for (int i = 0; i < 200; ++i) {
    v = std::min(0.5, v + 4.6 * kDt);
    x += v * kDt;
    const Pose target = pose({x, 0, -0.3 * x}, yaw(10));
    const ComfortOutput& o = c.update(target, Mode::Translation, Vector3d::Zero(), kDt);
    ASSERT_TRUE(bit_equal(o.view, target)) << i;
    ASSERT_FALSE(o.limited);
  }
}

TEST(ComfortCaps, SpeedAndAccelerationNeverExceedTheCaps) {
  // The target jumps to 3 m/s at once: the view ramps at 5 m/s^2 to 1.4 m/s
  // (0.28 s) and holds there; the rest of the target's motion is dropped.
  ComfortLimiter c(caps());
  Pose previous = c.last().view;
  double previous_speed = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const ComfortOutput& o = c.update(pose({3.0 * i * kDt, 0, 0}), Mode::Translation, Vector3d::Zero(), kDt);
    const double speed = (o.view.position - previous.position).norm() / kDt;
    ASSERT_LE(speed, 1.4 + 1e-9) << i;
    ASSERT_LE(std::abs(speed - previous_speed), 5.0 * kDt + 1e-9) << i;
    ASSERT_NEAR(o.linear_speed_mps, speed, 1e-9);
    previous = o.view;
    previous_speed = speed;
  }
  EXPECT_NEAR(previous_speed, 1.4, 1e-9);
  EXPECT_TRUE(c.last().limited);
}

TEST(ComfortCaps, FixedDeceleratesToRestThenIsBitExactlyStill) {
  ComfortLimiter c(caps());
  // Cruise at 1 m/s (reached within the caps), then Fixed.
  const double x = cruise_along_x(c, 1.0, 5.0);
  const double at_stop = c.last().view.position.x();
  const Pose target = pose({x, 0, 0});
  int moving_frames = 0;
  double previous_speed = 1.0;
  Pose previous = c.last().view;
  for (int i = 0; i < 200; ++i) {
    const ComfortOutput& o = c.update(target, Mode::Fixed, Vector3d::Zero(), kDt);
    const double speed = (o.view.position - previous.position).norm() / kDt;
    ASSERT_LE(previous_speed - speed, 5.0 * kDt + 1e-9);  // the deceleration is capped too
    if (speed > 0.0) ++moving_frames;
    previous = o.view;
    previous_speed = speed;
  }
  // v / a = 0.2 s = 14.4 frames of coasting; at most v^2 / 2a = 10 cm (plus one frame).
  EXPECT_LE(moving_frames, 15);
  EXPECT_LE(c.last().view.position.x() - at_stop, 0.1 + kDt * 1.0);
  // At rest, diverged from the target: the pipe is asked to re-anchor there.
  EXPECT_TRUE(c.resync_due());
  c.resync();
  EXPECT_FALSE(c.resync_due());
  const Pose rest = c.last().view;
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(bit_equal(c.update(target, Mode::Fixed, Vector3d::Zero(), kDt).view, rest));
}

TEST(ComfortCaps, ImmediateStopWhenDecelerationIsOff) {
  ComfortParams p = caps();
  p.decelerate_on_stop = false;
  ComfortLimiter c(p);
  double x = 0.0;
  for (int i = 1; i < 50; ++i) c.update(pose({x += 0.01, 0, 0}), Mode::Translation, Vector3d::Zero(), kDt);
  const Pose held = c.last().view;
  EXPECT_TRUE(bit_equal(c.update(pose({x, 0, 0}), Mode::Fixed, Vector3d::Zero(), kDt).view, held));
}

TEST(ComfortCaps, TurnRateIsCappedAboutThePivot) {
  // The target turns 180 deg/s about the head at (0.3, 1.6, 0.2); the view may
  // turn 60 deg/s, and the head's world position stays where it was.
  ComfortLimiter c(caps());
  const Vector3d head(0.3, 1.6, 0.2);
  const Vector3d head_world = head;  // view starts at the identity
  Pose previous = c.last().view;
  for (int i = 1; i <= 72; ++i) {
    const Quaterniond q = yaw(180.0 * i * kDt);
    const Pose target = pose(head_world - q * head, q);  // rotation about the head
    const ComfortOutput& o = c.update(target, Mode::Rotation, head, kDt);
    const double turned = o.view.orientation.angularDistance(previous.orientation) * 180 / kPi;
    ASSERT_LE(turned, 60.0 * kDt + 1e-9) << i;
    ASSERT_LT((o.view.position + o.view.orientation * head - head_world).norm(), 1e-12) << i;
    previous = o.view;
  }
  EXPECT_NEAR(c.last().view.orientation.angularDistance(Quaterniond::Identity()) * 180 / kPi, 60.0, 1e-6);
}

TEST(ComfortCaps, RepeatedTimestampMovesNothing) {
  ComfortLimiter c(caps());
  c.update(pose({0.01, 0, 0}), Mode::Translation, Vector3d::Zero(), kDt);
  const Pose shown = c.last().view;
  EXPECT_TRUE(bit_equal(c.update(pose({0.5, 0, 0}), Mode::Translation, Vector3d::Zero(), 0.0).view, shown));
}

TEST(Vignette, RampsWithTheFasterOfLinearAndAngular) {
  VignetteParams v;  // 0.2 -> 1.4 m/s, 15 -> 60 deg/s
  EXPECT_EQ(vignette_strength(v, 0.0, 0.0), 0.0);
  EXPECT_EQ(vignette_strength(v, 0.2, 15.0), 0.0);
  EXPECT_DOUBLE_EQ(vignette_strength(v, 0.8, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(vignette_strength(v, 0.0, 37.5), 0.5);
  EXPECT_DOUBLE_EQ(vignette_strength(v, 0.8, 48.75), 0.75);
  EXPECT_EQ(vignette_strength(v, 5.0, 0.0), 1.0);
  v.enabled = false;
  EXPECT_EQ(vignette_strength(v, 5.0, 500.0), 0.0);
  // In the limiter it follows the displayed speed.
  ComfortLimiter c(caps());
  cruise_along_x(c, 0.8, 4.0);
  EXPECT_NEAR(c.last().vignette, 0.5, 1e-9);
}

TEST(ComfortParamsCheck, RejectsNonPositiveCaps) {
  ComfortParams p = caps();
  p.max_linear_speed_mps = 0.0;
  EXPECT_THROW(ComfortLimiter{p}, std::invalid_argument);
  p = caps();
  p.vignette.full_linear_speed_mps = p.vignette.start_linear_speed_mps;
  EXPECT_THROW(ComfortLimiter{p}, std::invalid_argument);
}

// ---------------------------------------------------------------- gain

LocomotionParams loco() { return LocomotionParams{}; }

TEST(Gain, TranslationGainScalesTheDisplacement) {
  LocomotionParams p = loco();
  p.translation_gain = 2.5;
  LocomotionController c(p);
  c.update(Mode::Translation, pose({0, 1, 0}));
  c.update(Mode::Translation, pose({0.1, 1, -0.2}));
  EXPECT_LT((c.view().position - Vector3d(0.25, 0, -0.5)).norm(), 1e-12);
}

TEST(Gain, RotationGainScalesTheAngle) {
  LocomotionParams p = loco();
  p.rotation_gain = 2.0;
  LocomotionController c(p, pose({0, 0, 0}, yaw(10)));
  c.update(Mode::Rotation, pose({0, 0, 0}));
  for (int i = 1; i <= 30; ++i) c.update(Mode::Rotation, pose({0, 0, 0}, yaw(i)));
  EXPECT_LT(c.view().orientation.angularDistance(yaw(70)), 1e-9);  // 10 + 2 x 30
}

TEST(Gain, SpeedDependentGainIsFineWhenSlowAndFarWhenFast) {
  // Factor 0.5 at or below 0.05 m/s, 2 at or above 0.5 m/s.
  LocomotionParams p = loco();
  p.speed_gain.enabled = true;
  const auto travel = [&](double speed) {
    LocomotionController c(p);
    LocomotionInput in;
    in.mode = Mode::Translation;
    in.dt_s = kDt;
    for (int i = 0; i <= 72; ++i) {
      in.wrist = pose({speed * i * kDt, 1, 0});
      c.update(in);
    }
    return c.view().position.x() / (speed * 72 * kDt);  // view travel / hand travel
  };
  EXPECT_NEAR(travel(0.02), 0.5, 1e-9);
  EXPECT_NEAR(travel(1.0), 2.0, 1e-9);
  EXPECT_NEAR(travel(0.275), 1.25, 1e-9);  // halfway up the ramp
  EXPECT_DOUBLE_EQ(speed_factor(0.275, 0.05, 0.5, 0.5, 2.0), 1.25);
}

TEST(Gain, RejectsNonPositiveGains) {
  LocomotionParams p = loco();
  p.translation_gain = 0.0;
  EXPECT_THROW(LocomotionController{p}, std::invalid_argument);
  p = loco();
  p.speed_gain.fast_speed_mps = p.speed_gain.slow_speed_mps;
  EXPECT_THROW(LocomotionController{p}, std::invalid_argument);
}

// ---------------------------------------------------------------- rotation axes

Quaterniond turned_view(RotationAxes axes, const Quaterniond& hand_turn, const Pose* head = nullptr) {
  LocomotionParams p = loco();
  p.rotation_axes = axes;
  LocomotionController c(p);
  LocomotionInput in;
  in.mode = Mode::Rotation;
  in.head = head;
  const Quaterniond q_w0 = about(35, {0.2, 1, 0.4});  // any onset wrist
  in.wrist = pose({0, 1, 0}, q_w0);
  c.update(in);
  in.wrist = pose({0, 1, 0}, hand_turn * q_w0);
  c.update(in);
  return c.view().orientation;
}

TEST(RotationAxes, FullFollowsTheWholeTurn) {
  const Quaterniond d = yaw(30) * about(20, Vector3d::UnitX()) * about(15, {0, 0, 1});
  EXPECT_LT(turned_view(RotationAxes::Full, d).angularDistance(d), 1e-12);
}

TEST(RotationAxes, YawKeepsOnlyTheTurnAboutUp) {
  // A pure pitch or roll of the hand does nothing; a yaw passes whole; a mix keeps its twist about +Y.
  EXPECT_LT(turned_view(RotationAxes::Yaw, about(25, Vector3d::UnitX())).angularDistance(Quaterniond::Identity()), 1e-12);
  EXPECT_LT(turned_view(RotationAxes::Yaw, about(25, Vector3d::UnitZ())).angularDistance(Quaterniond::Identity()), 1e-12);
  EXPECT_LT(turned_view(RotationAxes::Yaw, yaw(40)).angularDistance(yaw(40)), 1e-12);
  const Quaterniond v = turned_view(RotationAxes::Yaw, yaw(40) * about(20, Vector3d::UnitX()));
  EXPECT_LT((v * Vector3d::UnitY() - Vector3d::UnitY()).norm(), 1e-12);  // up stays up
}

TEST(RotationAxes, YawPitchFollowsWhereTheHandPointsWithoutRoll) {
  // Yaw 30 then pitch 20 (in the heading frame), plus a 25 degree roll: the
  // view gets R_y(30) R_x(20), its right axis stays horizontal.
  const Quaterniond d = yaw(30) * about(20, Vector3d::UnitX()) * about(25, Vector3d::UnitZ());
  const Quaterniond v = turned_view(RotationAxes::YawPitch, d);
  EXPECT_LT(v.angularDistance(yaw(30) * about(20, Vector3d::UnitX())), 1e-9);
  EXPECT_NEAR((v * Vector3d::UnitX()).y(), 0.0, 1e-12);
  // With the head facing +X (yawed -90), "pitch" is about the head's right axis (+Z... here -Z... R_y(-90) X = (0, 0, 1)).
  const Pose head = pose({0, 1.6, 0}, yaw(-90));
  const Quaterniond pitch_for_head = about(20, head.orientation * Vector3d::UnitX());
  const Quaterniond w = turned_view(RotationAxes::YawPitch, pitch_for_head, &head);
  EXPECT_LT(w.angularDistance(pitch_for_head), 1e-9);
  // ... whereas a roll about the head's forward axis is dropped.
  const Quaterniond roll_for_head = about(20, head.orientation * Vector3d(0, 0, -1));
  EXPECT_LT(turned_view(RotationAxes::YawPitch, roll_for_head, &head).angularDistance(Quaterniond::Identity()), 1e-9);
}

TEST(RotationAxes, Names) {
  for (RotationAxes a : {RotationAxes::Full, RotationAxes::Yaw, RotationAxes::YawPitch}) {
    EXPECT_EQ(rotation_axes_from_name(rotation_axes_name(a)), a);
  }
  EXPECT_EQ(rotation_axes_name(RotationAxes::YawPitch), "yaw_pitch");
}

// ---------------------------------------------------------------- pivot and horizon

TEST(HeadPivot, WhileRotatingTheHeadsWorldPositionStaysPut) {
  // Head 30 cm right of and 20 cm behind the stage origin, 1.6 m up; the view
  // starts translated and yawed. The hand turns through a 3-D path for 2 s.
  for (RotationAxes axes : {RotationAxes::Full, RotationAxes::Yaw, RotationAxes::YawPitch}) {
    for (bool comfort : {false, true}) {
      PipelineParams p;
      p.locomotion.rotation_axes = axes;
      p.comfort = caps();
      p.comfort.enabled = comfort;
      Pipeline pipe(test::hand_built_model(), "hand-built", p, pose({2, 0, -1}, yaw(40)));
      const Pose head = pose({0.3, 1.6, 0.2}, yaw(-15));
      const Vector3d head_world = Vector3d(2, 0, -1) + yaw(40) * head.position;
      for (int i = 0; i < 144; ++i) {
        const double t = i * kDt;
        const Pose wrist = pose({0.1, 1.2, -0.3}, about(50 * t, {std::sin(t), 1, 0.3 * std::cos(2 * t)}));
        const StepResult& r =
            pipe.step(test::stick_hand(test::StickPose::Pointing, wrist, static_cast<std::int64_t>(t * 1e9)), &head);
        ASSERT_EQ(r.mode, Mode::Rotation);
        const Vector3d now = r.view.position + r.view.orientation * head.position;
        ASSERT_LT((now - head_world).norm(), 1e-9) << "frame " << i << ", axes " << rotation_axes_name(axes);
      }
      EXPECT_GT(pipe.last().view.orientation.angularDistance(yaw(40)), 0.3);  // it did turn
    }
  }
}

TEST(GrabTheWorld, TheFistsTurnIsCappedByTheAngularSpeedLimit) {
  // fist_mode translate_yaw: the fist yaws 180 deg/s for 1 s without moving.
  // Uncapped the view turns 180 deg; with the caps at most 60 deg/s a frame
  // (60 deg in all), and either way the head's world position stays put.
  for (bool comfort : {false, true}) {
    PipelineParams p;
    p.locomotion.fist_mode = FistMode::TranslateYaw;
    p.comfort = caps();
    p.comfort.enabled = comfort;
    Pipeline pipe(test::hand_built_model(), "hand-built", p, pose({2, 0, -1}, yaw(40)));
    const Pose head = pose({0.3, 1.6, 0.2}, yaw(-15));
    const Vector3d head_world = Vector3d(2, 0, -1) + yaw(40) * head.position;
    Quaterniond previous = yaw(40);
    for (int i = 0; i <= 72; ++i) {
      const double t = i * kDt;
      const Pose wrist = pose({0.1, 1.2, -0.3}, yaw(180 * t));
      const StepResult& r =
          pipe.step(test::stick_hand(test::StickPose::Fist, wrist, static_cast<std::int64_t>(t * 1e9)), &head);
      ASSERT_EQ(r.mode, Mode::Translation);
      if (comfort) {
        // 1e-6 deg: the frame times are whole nanoseconds, so dt is kDt only to ~1e-9 s.
        ASSERT_LE(r.view.orientation.angularDistance(previous) * 180 / kPi, 60.0 * kDt + 1e-6) << i;
      }
      ASSERT_LT((r.view.position + r.view.orientation * head.position - head_world).norm(), 1e-9) << i;
      ASSERT_LT((r.view.orientation * Vector3d::UnitY() - Vector3d::UnitY()).norm(), 1e-12) << i;  // a yaw only
      previous = r.view.orientation;
    }
    const double turned = pipe.last().view.orientation.angularDistance(yaw(40)) * 180 / kPi;
    EXPECT_NEAR(turned, comfort ? 60.0 : 180.0, 1e-6) << (comfort ? "capped" : "uncapped");
    if (comfort) {
      EXPECT_TRUE(pipe.last().comfort_limited);
    }
  }
}

TEST(HeadPivot, WithoutAHeadThePivotIsTheTrackingOrigin) {
  LocomotionController c({}, pose({1, 2, 3}));
  c.update(Mode::Rotation, pose({0, 1, 0}));
  c.update(Mode::Rotation, pose({0, 1, 0}, yaw(45)));
  EXPECT_EQ(c.view().position, Vector3d(1, 2, 3));
}

TEST(HorizonLevelling, KeepsTheHeadsRightAxisHorizontal) {
  // A full 3-D turn with a roll: without levelling the view's horizon tilts,
  // with it the head's (flattened) right axis stays horizontal in the world.
  const Quaterniond d = yaw(20) * about(30, Vector3d(0, 0, -1));  // yaw and a 30 degree roll
  for (bool level : {false, true}) {
    LocomotionParams p = loco();
    p.level_horizon = level;
    LocomotionController c(p);
    const Pose head = pose({0, 1.6, 0});
    LocomotionInput in;
    in.mode = Mode::Rotation;
    in.head = &head;
    in.wrist = pose({0, 1, 0});
    c.update(in);
    in.wrist = pose({0, 1, 0}, d);
    c.update(in);
    const double tilt = (c.view().orientation * Vector3d::UnitX()).y();
    if (level) {
      EXPECT_NEAR(tilt, 0.0, 1e-12);
      // The yaw survives the levelling.
      Vector3d forward = c.view().orientation * Vector3d(0, 0, -1);
      EXPECT_NEAR(std::atan2(-forward.x(), -forward.z()) * 180 / kPi, 20.0, 1.0);
    } else {
      EXPECT_GT(std::abs(tilt), 0.3);
    }
  }
}

}  // namespace
}  // namespace handloco
