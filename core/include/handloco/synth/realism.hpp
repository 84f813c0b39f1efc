#pragma once
// The realism check: how far a synthetic hand is from a real one, joint by
// joint. tests/core/test_synth_realism.cpp prints the table for the real
// Quest poses, test_synth_realism_asl.cpp the one for the real ASL letters
// (docs/synthesizer.md), and both bound them.

#include <array>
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

// The same for hands a position-only source (MediaPipe) could give: each hand
// through derive_as_position_only (so both wrist frames come from the same 21
// positions, not one from a tracker's wrist orientation), scaled about its
// wrist to `hand_size_m` from the wrist to the middle finger's base (the
// importers' size), into right-hand form in its wrist frame, keeping the 20
// joints besides the wrist such a source has. A shape is made once and
// compared many times (nearest of many draws, many real frames).
// position_only_shape throws std::invalid_argument when the hand cannot be
// converted (an invalid or degenerate joint).
struct PositionOnlyShape {
  static constexpr std::size_t kJoints = 20;
  std::array<Eigen::Vector3f, kJoints> positions;
};
std::array<Joint, PositionOnlyShape::kJoints> position_only_joints();
PositionOnlyShape position_only_shape(const HandFrame& hand, float hand_size_m);
JointDistance shape_distance(const PositionOnlyShape& a, const PositionOnlyShape& b);
// Only the mean, for the inner loop of a nearest-draw search.
float shape_mean_distance_mm(const PositionOnlyShape& a, const PositionOnlyShape& b);

// A family's canonical pose on the reference hand, without noise: a right
// hand in its wrist frame (the wrist at the origin).
HandFrame canonical_frame(Family family);

}  // namespace handloco::synth
