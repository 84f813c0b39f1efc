#pragma once
// Where the hands are: the head in stage space and the wrist's pose over
// realistic arm poses, for a RIGHT hand (kinematics.hpp place_hand mirrors a
// left one through the stage's x = 0 plane).
//
// Stage space as OpenXR defines it: metres, +Y up, the user facing -Z, the
// floor at y = 0; a standing operator's head at about 1.6 m. A right wrist
// with the identity orientation is palm down with the fingers pointing
// forward (-Z) and the thumb toward the body's midline (-X).

#include <Eigen/Geometry>

#include "handloco/hand/hand_frame.hpp"

namespace handloco::synth {

class Rng;

// Forearm roll (pronation / supination) and hand pitch, the two choices an
// arm pose is drawn from; each then varies continuously.
enum class ForearmRoll : std::uint8_t { PalmDown, Sideways, PalmUp };
enum class HandPitch : std::uint8_t { Forward, Down };

struct ArmPose {
  ForearmRoll roll = ForearmRoll::PalmDown;
  HandPitch pitch = HandPitch::Forward;
};

// The reach volume: where a wrist may be, relative to the head's position
// (not its orientation: the body faces -Z whichever way the head looks), m.
struct ReachVolume {
  Eigen::Vector3d min{-0.15, -0.60, -0.65};  // x toward the other side, below the eyes, in front
  Eigen::Vector3d max{0.45, -0.05, -0.20};
  Eigen::Vector3d clamp(const Eigen::Vector3d& p) const { return p.cwiseMax(min).cwiseMin(max); }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

inline constexpr double kStandingEyeHeight = 1.6;  // m

// A head at about 1.6 m (+-0.1 for people's heights), looking ahead with a
// little yaw and pitch.
Pose sample_head(Rng& rng);
ArmPose sample_arm_pose(Rng& rng);
// The wrist's orientation for an arm pose: roll about the forearm (0, -90 or
// -180 degrees, +-20), pitch (forward: -15..+20, down: -70..-35), yaw
// -20..+35 (toward the midline), and up to 15 degrees of wrist flexion and
// 10 of deviation.
Eigen::Quaterniond sample_wrist_orientation(const ArmPose& arm, Rng& rng);
// Uniform in the reach volume around the head.
Eigen::Vector3d sample_wrist_position(const Pose& head, Rng& rng, const ReachVolume& reach = {});
// Both, for one right wrist.
Pose sample_wrist(const Pose& head, Rng& rng, const ReachVolume& reach = {});

}  // namespace handloco::synth
