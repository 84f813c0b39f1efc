#pragma once
// A hand's articulation: the joint angles the synthesizer samples, limits them
// to, and blends between. Degrees, measured from the reference hand's flat pose
// (the real Quest "flat" right hand is all zeros; docs/synthesizer.md).
//
// Flexion is positive toward the palm (OpenXR: a rotation about the bone's -X).
// MCP abduction is positive toward the thumb side (radial): the index spreads
// away from the middle finger with +, the ring and little fingers with -.

#include <array>

#include "handloco/synth/skeleton.hpp"

namespace handloco::synth {

struct FingerAngles {
  float mcp_flexion = 0.0f;
  float mcp_abduction = 0.0f;
  float pip_flexion = 0.0f;
  float dip_flexion = 0.0f;

  float total_flexion() const { return mcp_flexion + pip_flexion + dip_flexion; }
};

// The thumb's CMC angles are rotations about the calibrated CMC axes
// (ThumbGeometry::cmc_axes): flexion swings the thumb across the palm toward
// the little finger (the real fist's direction), abduction lifts it away from
// the index and palm, roll turns it about itself.
struct ThumbAngles {
  float cmc_flexion = 0.0f;
  float cmc_abduction = 0.0f;
  float cmc_roll = 0.0f;
  float mcp_flexion = 0.0f;
  float ip_flexion = 0.0f;
};

struct HandPose {
  ThumbAngles thumb;
  std::array<FingerAngles, kLongFingerCount> fingers{};

  FingerAngles& finger(Finger f) { return fingers[long_finger_slot(f)]; }
  const FingerAngles& finger(Finger f) const { return fingers[long_finger_slot(f)]; }
};

struct AngleRange {
  float min;
  float max;
  float clamp(float v) const { return v < min ? min : (v > max ? max : v); }
  bool contains(float v) const { return v >= min && v <= max; }
};

// Anatomical limits (from the reference hand's flat pose). The real Quest
// poses lie inside them (test_synth_calibration).
struct JointLimits {
  AngleRange mcp_flexion{-25.0f, 95.0f};
  AngleRange mcp_abduction{-35.0f, 35.0f};
  AngleRange pip_flexion{-5.0f, 110.0f};
  AngleRange dip_flexion{-10.0f, 85.0f};
  AngleRange cmc_flexion{-20.0f, 70.0f};
  AngleRange cmc_abduction{-25.0f, 60.0f};
  AngleRange cmc_roll{-15.0f, 15.0f};
  AngleRange thumb_mcp_flexion{-45.0f, 70.0f};
  AngleRange thumb_ip_flexion{-20.0f, 85.0f};
};

inline constexpr JointLimits kJointLimits{};

HandPose clamped(const HandPose& pose, const JointLimits& limits = kJointLimits);
bool within_limits(const HandPose& pose, const JointLimits& limits = kJointLimits);

// Angle by angle, a + w (b - a); w = 0 gives a, 1 gives b.
HandPose blend(const HandPose& a, const HandPose& b, float w);

// The usual coupling of the finger's two distal joints: DIP ~ 2/3 PIP.
inline constexpr float kDipPerPip = 2.0f / 3.0f;

}  // namespace handloco::synth
