#pragma once
// What the two handy-work formats (handpose.hpp, webxr_csv.hpp) share: the
// pose-name -> class rule and the conversion of joint poses into the wrist's
// frame.
//
// handy-work (AdaRoseCannon/handy-work) names a recorded pose after its
// gesture. Rule: `fist` -> fist, `point` or `pointing` -> pointing, any other
// name -> unknown (the classes are fist, pointing and everything else; the
// bundled poses flat, horns, relax, shaka and vulcan are all "everything
// else"). A recording of a fist under another name would be mislabelled, so
// the importers list the labels they assigned in the capture's `source`.

#include <array>
#include <string_view>

#include "handloco/hand/layouts.hpp"

namespace handloco {

std::string_view handywork_pose_class(std::string_view pose_name);

// WebXR XRHandJoint names, in WebXR order (the CSV's `joint` column).
inline constexpr std::array<std::string_view, kWebXrJointCount> kWebXrJointNames = {
    "wrist",
    "thumb-metacarpal", "thumb-phalanx-proximal", "thumb-phalanx-distal", "thumb-tip",
    "index-finger-metacarpal", "index-finger-phalanx-proximal", "index-finger-phalanx-intermediate",
    "index-finger-phalanx-distal", "index-finger-tip",
    "middle-finger-metacarpal", "middle-finger-phalanx-proximal", "middle-finger-phalanx-intermediate",
    "middle-finger-phalanx-distal", "middle-finger-tip",
    "ring-finger-metacarpal", "ring-finger-phalanx-proximal", "ring-finger-phalanx-intermediate",
    "ring-finger-phalanx-distal", "ring-finger-tip",
    "pinky-finger-metacarpal", "pinky-finger-phalanx-proximal", "pinky-finger-phalanx-intermediate",
    "pinky-finger-phalanx-distal", "pinky-finger-tip",
};

// In place: every joint re-expressed in the wrist joint's frame (p' = R_w^T
// (p - p_w), q' = q_w^-1 q), so the capture can say `space: wrist` whatever
// the input's wrist held. handy-work stores wrist-relative poses already; for
// them this changes nothing beyond float rounding.
void to_wrist_space(std::array<JointPose, kWebXrJointCount>& joints);

}  // namespace handloco
