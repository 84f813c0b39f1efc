// Scripted sessions for teleport and ground following (locomotion_scripts.hpp).

#include "handloco/synth/locomotion_scripts.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/script.hpp"

namespace handloco::synth {
namespace {

constexpr std::int64_t kMs = 1'000'000;

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis));
}

Sequence standing(double rate_hz, std::int64_t duration_ms, const char* description) {
  Sequence seq;
  seq.rate_hz = rate_hz;
  seq.duration_ns = duration_ms * kMs;
  seq.head.position = Eigen::Vector3d(0.0, kStandingEyeHeight, 0.0);
  seq.description = description;
  return seq;
}

// The demo's resting right hand: palm down in front of the chest.
Pose rest_wrist() {
  Pose p;
  p.position = Eigen::Vector3d(0.18, kStandingEyeHeight - 0.38, -0.36);
  p.orientation = about(Eigen::Vector3d::UnitY(), 15.0);
  return p;
}

}  // namespace

Sequence teleport_sequence(double rate_hz, double aim_distance_m, int hops) {
  if (!(aim_distance_m > 0.5)) throw std::invalid_argument("teleport_sequence: aim distance must be > 0.5 m");
  if (hops < 1) throw std::invalid_argument("teleport_sequence: at least one hop");
  const std::int64_t hop_ms = 2600, end_ms = hops == 1 ? 5000 : 1000 + hops * hop_ms + 1000;
  Sequence seq = standing(rate_hz, end_ms, "handloco synth --script teleport: aim at the floor, hold, squeeze");
  const Pose rest = rest_wrist();
  // Pointing, thumb up (the demo's pointing hand), straight ahead and pitched
  // down so the fingers' line meets the floor aim_distance_m ahead of the wrist.
  Pose aim;
  aim.position = Eigen::Vector3d(0.15, kStandingEyeHeight - 0.3, -0.4);
  const double pitch = std::atan2(aim.position.y(), aim_distance_m) * 180.0 / std::numbers::pi;
  aim.orientation =
      (about(Eigen::Vector3d::UnitX(), -pitch) * about(Eigen::Vector3d::UnitZ(), -80.0)).normalized();
  if (hops == 1) {
    seq.hands.push_back(scripted_track(Hand::Right, true,
                                       {{Family::Relaxed, 0, 0, 1000, WristMotion::Hold, rest, rest},
                                        {Family::Pointing, 1000, 250, 3000, WristMotion::Hold, aim, aim},
                                        {Family::Fist, 3000, 80, 3250, WristMotion::Hold, aim, aim},
                                        {Family::Relaxed, 3250, 120, 5000, WristMotion::Hold, aim, aim}}));
    return seq;
  }
  std::vector<ScriptStep> steps{{Family::Relaxed, 0, 0, 1000, WristMotion::Hold, rest, rest}};
  for (int i = 0; i < hops; ++i) {
    const std::int64_t t = 1000 + i * hop_ms;
    const bool last = i + 1 == hops;
    steps.push_back({Family::Pointing, t, 250, t + 1600, WristMotion::Hold, aim, aim});
    steps.push_back({Family::Fist, t + 1600, 80, t + 1850, WristMotion::Hold, aim, aim});
    steps.push_back({Family::Relaxed, t + 1850, 120, last ? end_ms : t + hop_ms, WristMotion::Hold, aim, aim});
  }
  seq.hands.push_back(scripted_track(Hand::Right, true, steps));
  return seq;
}

Sequence ramp_walk_sequence(double rate_hz, int strokes) {
  if (strokes < 1) throw std::invalid_argument("ramp_walk_sequence: at least one stroke");
  const std::int64_t stroke_ms = 900, back_ms = 600, start_ms = 1000;
  const std::int64_t end_ms = start_ms + strokes * (stroke_ms + back_ms) + 1000;
  Sequence seq = standing(rate_hz, end_ms, "handloco synth --script ramp-walk: fist strokes forward");
  const Pose near = rest_wrist();
  Pose far = near;
  far.position += Eigen::Vector3d(0.0, 0.06, -0.35);
  std::vector<ScriptStep> steps{{Family::Relaxed, 0, 0, start_ms, WristMotion::Hold, near, near}};
  std::int64_t t = start_ms;
  for (int i = 0; i < strokes; ++i) {
    steps.push_back({Family::Fist, t, 152, t + stroke_ms, WristMotion::Translate, near, far});
    t += stroke_ms;
    const bool last = i + 1 == strokes;  // the last release rests to the end
    steps.push_back({Family::Relaxed, t, 152, last ? end_ms : t + back_ms, WristMotion::Reposition, far, near});
    t += back_ms;
  }
  seq.hands.push_back(scripted_track(Hand::Right, true, steps));
  return seq;
}

std::string_view locomotion_script_name(LocomotionScript script) {
  return script == LocomotionScript::Teleport ? "teleport" : "ramp-walk";
}

std::optional<LocomotionScript> locomotion_script_from_name(std::string_view name) {
  if (name == "teleport") return LocomotionScript::Teleport;
  if (name == "ramp-walk") return LocomotionScript::RampWalk;
  return std::nullopt;
}

Sequence locomotion_script(LocomotionScript script, double rate_hz) {
  return script == LocomotionScript::Teleport ? teleport_sequence(rate_hz) : ramp_walk_sequence(rate_hz);
}

}  // namespace handloco::synth
