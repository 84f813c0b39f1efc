// The scripted demo session (demo.hpp).

#include "handloco/synth/demo.hpp"

#include <numbers>

#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/reference_hand.hpp"
#include "handloco/synth/script.hpp"

namespace handloco::synth {

namespace {

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis));
}

constexpr std::int64_t kMs = 1'000'000;

// Right-hand form wrist poses relative to the head at (0, 1.6, 0).
Pose wrist(double x, double y, double z, double yaw, double roll) {
  Pose p;
  p.position = Eigen::Vector3d(x, kStandingEyeHeight + y, z);
  p.orientation = (about(Eigen::Vector3d::UnitY(), yaw) * about(Eigen::Vector3d::UnitZ(), roll)).normalized();
  return p;
}

}  // namespace

Sequence demo_sequence(double rate_hz) {
  Sequence seq;
  seq.rate_hz = rate_hz;
  seq.duration_ns = static_cast<std::int64_t>(kDemoDurationS * 1000.0) * kMs;
  seq.head.position = Eigen::Vector3d(0.0, kStandingEyeHeight, 0.0);
  seq.description = "handloco synth --demo: scripted demo session (docs/synthesizer.md)";

  // Right hand: palm down in front of the chest, fingers forward and a
  // little toward the midline.
  const Pose rest = wrist(0.18, -0.38, -0.36, 15.0, 0.0);
  Pose moved = rest;  // after the fist's translation: 22 cm forward, 6 cm up, 5 cm in
  moved.position += Eigen::Vector3d(-0.05, 0.06, -0.22);
  Pose side = moved;  // thumb up, to point
  side.orientation = (about(Eigen::Vector3d::UnitY(), 15.0) * about(Eigen::Vector3d::UnitZ(), -80.0)).normalized();
  Pose turned = side;  // the pointing hand turned 50 degrees to the left
  turned.orientation = (about(Eigen::Vector3d::UnitY(), 50.0) * side.orientation).normalized();
  Pose back = rest;
  const std::vector<Family> negatives = {Family::V,     Family::L,     Family::ThumbsUp, Family::Horns,
                                         Family::Pinch, Family::Three, Family::HalfCurl, Family::Shaka};
  std::vector<ScriptStep> right = {
      {Family::Relaxed, 0, 0, 2000, WristMotion::Hold, rest, rest},
      {Family::Fist, 2000, 200, 7000, WristMotion::Translate, rest, moved},
      {Family::Relaxed, 7000, 250, 9000, WristMotion::Reposition, moved, side},
      {Family::Pointing, 9000, 200, 14000, WristMotion::Rotate, side, turned},
      {Family::Relaxed, 14000, 250, 16000, WristMotion::Reposition, turned, back},
  };
  std::int64_t t = 16000;
  for (std::size_t i = 0; i < negatives.size(); ++i) {
    const Pose here = (i % 2 == 0) ? back : side;
    const Pose from = right.back().to;
    right.push_back({negatives[i], t, 200, t + 1550, WristMotion::Reposition, from, here});
    t += 1550;
  }
  right.push_back({Family::Relaxed, t, 250, 30000, WristMotion::Reposition, right.back().to, rest});
  HandTrack main = scripted_track(Hand::Right, true, right);
  main.dropouts.push_back({15000 * kMs, 15300 * kMs});

  // Left hand (built as a right hand, mirrored): low, resting, changing between unknown poses.
  const Pose low = wrist(0.22, -0.55, -0.28, 10.0, -30.0);
  Pose low2 = low;
  low2.position += Eigen::Vector3d(0.03, 0.04, -0.05);
  const std::vector<ScriptStep> left = {
      {Family::Relaxed, 0, 0, 6500, WristMotion::Drift, low, low2},
      {Family::HalfCurl, 6500, 300, 12000, WristMotion::Drift, low2, low},
      {Family::Relaxed, 12000, 300, 18000, WristMotion::Drift, low, low2},
      {Family::Flat, 18000, 300, 23000, WristMotion::Drift, low2, low},
      {Family::Relaxed, 23000, 300, 30000, WristMotion::Drift, low, low2},
  };
  seq.hands.push_back(scripted_track(Hand::Left, false, left));
  seq.hands.push_back(main);
  return seq;
}

}  // namespace handloco::synth
