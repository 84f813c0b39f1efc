#pragma once
// Shared by the synthesizer's tests.

#include <Eigen/Geometry>
#include <cstdint>

#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth::test {

inline const JointPose& at(const HandJoints& j, Joint joint) { return j[index_of(joint)]; }
inline Joint next(Joint j, std::size_t k) { return static_cast<Joint>(index_of(j) + k); }

// A joint's axes in its space.
inline Eigen::Vector3f axis_x(const JointPose& p) { return p.orientation * Eigen::Vector3f::UnitX(); }
inline Eigen::Vector3f axis_y(const JointPose& p) { return p.orientation * Eigen::Vector3f::UnitY(); }
inline Eigen::Vector3f axis_z(const JointPose& p) { return p.orientation * Eigen::Vector3f::UnitZ(); }

inline HandJoints on_reference(const HandPose& pose) { return pose_right_hand(reference_skeleton(), pose); }

// A fingertip's distance from the palm joint, mm.
inline float tip_to_palm_mm(const HandJoints& j, Finger f) {
  const Joint tip = next(first_joint(f), f == Finger::Thumb ? 3 : 4);
  return 1000.0f * (at(j, tip).position - at(j, Joint::Palm).position).norm();
}

// Every (joint, its child) pair along the bones: metacarpal -> proximal ...
// distal -> tip, for the thumb and the four fingers.
template <typename Fn>
void for_each_bone(Fn fn) {
  for (std::size_t k = 0; k < 3; ++k) fn(next(Joint::ThumbMetacarpal, k), next(Joint::ThumbMetacarpal, k + 1));
  for (Finger f : kLongFingers) {
    for (std::size_t k = 0; k < 4; ++k) fn(next(first_joint(f), k), next(first_joint(f), k + 1));
  }
}

}  // namespace handloco::synth::test
