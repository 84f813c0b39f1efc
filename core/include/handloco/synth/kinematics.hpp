#pragma once
// Forward kinematics: skeleton + angles -> the 26 OpenXR joints, and placing
// a hand in stage space.
//
// Joint frames follow XR_EXT_hand_tracking: each joint's +Z points along its
// bone from the fingertip side toward the wrist, +Y out of the back of the
// hand (the dorsal side of each phalanx), +X completes a right-handed frame.
// A joint's pose is its bone's proximal end; a tip takes its distal bone's
// orientation; the palm sits halfway along the middle finger's metacarpal
// with that bone's orientation.

#include <array>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/synth/hand_pose.hpp"
#include "handloco/synth/skeleton.hpp"

namespace handloco::synth {

using HandJoints = std::array<JointPose, kJointCount>;

// A right hand in its own wrist frame (the wrist at the origin, identity).
// Every joint valid and tracked (flags 15), radius from the skeleton.
HandJoints pose_right_hand(const HandSkeleton& skeleton, const HandPose& pose);

// The hand placed in stage space. `wrist` is where the wrist of a RIGHT hand
// is (arm_pose.hpp samples such poses); a left hand is the mirror image of the
// whole right hand through the stage's x = 0 plane (the plane through the head
// that splits the body), so left = mirror(right) holds in stage space and in
// the wrist frame alike (features.hpp mirror_x: p -> (-x, y, z),
// q -> (x, -y, -z, w)).
HandFrame place_hand(const HandJoints& right_wrist_frame, const Pose& wrist, Hand hand, std::int64_t t_ns);

// The joint rotations the kinematics composes, each in its joint's rest frame
// (exposed for the calibration and the tests):
//   hinge (PIP, DIP, thumb MCP and IP): flexion about -X, then the roll
//     coupling about Z: R_x(-flexion) R_z(twist * flexion);
//   MCP: abduction about the metacarpal's Y, then the hinge: R_y(abduction) hinge;
//   CMC: exp(cmc_axes * (flexion, abduction, roll)).
Eigen::Quaternionf hinge_rotation(float flexion_deg, float twist_per_degree);
Eigen::Quaternionf mcp_rotation(float abduction_deg, float flexion_deg, float twist_per_degree);
Eigen::Quaternionf cmc_rotation(const ThumbGeometry& thumb, const ThumbAngles& angles);

// A stage-space pose reflected through x = 0, as place_hand reflects a left hand.
Pose mirrored(const Pose& pose);

}  // namespace handloco::synth
