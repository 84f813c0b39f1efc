#pragma once
// The realism check: how far a synthetic hand is from a real one, joint by
// joint. tests/core/test_synth_realism.cpp prints the table for the real
// Quest poses (docs/synthesizer.md) and bounds it.

#include <cstddef>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/synth/gestures.hpp"

namespace handloco::synth {

struct JointDistance {
  float mean_mm = 0.0f;
  float max_mm = 0.0f;
  Joint worst = Joint::Wrist;
  std::size_t joints = 0;  // compared: position valid in both
};

// Both hands taken into their own wrist frames, a left hand mirrored into
// right-hand form (features.hpp), then the distance of each joint whose
// position is valid in both. Throws std::invalid_argument if no joint is.
JointDistance joint_distance(const HandFrame& a, const HandFrame& b);

// A family's canonical pose on the reference hand, without noise: a right
// hand in its wrist frame (the wrist at the origin).
HandFrame canonical_frame(Family family);

}  // namespace handloco::synth
