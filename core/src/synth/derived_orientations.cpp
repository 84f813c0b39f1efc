#include "handloco/synth/derived_orientations.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "handloco/pipe/features.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco {

namespace {

using Vec = Eigen::Vector3f;
using Quat = Eigen::Quaternionf;
using enum Joint;

constexpr float kMinLength = 1e-5f;  // m: shorter is two joints in one place

// A finger's joints from its metacarpal to its tip.
using Chain = std::array<Joint, 5>;
constexpr std::array<Chain, 5> kChains{{
    {ThumbMetacarpal, ThumbProximal, ThumbDistal, ThumbTip, ThumbTip},  // the thumb has 4: tip twice
    {IndexMetacarpal, IndexProximal, IndexIntermediate, IndexDistal, IndexTip},
    {MiddleMetacarpal, MiddleProximal, MiddleIntermediate, MiddleDistal, MiddleTip},
    {RingMetacarpal, RingProximal, RingIntermediate, RingDistal, RingTip},
    {LittleMetacarpal, LittleProximal, LittleIntermediate, LittleDistal, LittleTip},
}};
constexpr std::array<Joint, 5> kPlaced{Palm, IndexMetacarpal, MiddleMetacarpal, RingMetacarpal, LittleMetacarpal};

using Positions = std::array<Vec, kJointCount>;
using Frames = std::array<Quat, kJointCount>;

Vec at(const Positions& p, Joint j) { return p[index_of(j)]; }

// The wrist frame built from positions alone; false when it is degenerate.
bool wrist_frame(const Positions& p, Quat& out) {
  const Vec wrist = at(p, Wrist);
  const Vec forward = at(p, MiddleProximal) - wrist;
  const Vec dorsal = (at(p, LittleProximal) - wrist).cross(at(p, IndexProximal) - wrist);
  if (forward.norm() < kMinLength || dorsal.norm() < kMinLength * kMinLength) return false;
  const Vec z = -forward.normalized();
  const Vec y_raw = dorsal - dorsal.dot(z) * z;
  if (y_raw.norm() < kMinLength * kMinLength) return false;
  const Vec y = y_raw.normalized();
  Eigen::Matrix3f axes;
  axes.col(0) = y.cross(z);
  axes.col(1) = y;
  axes.col(2) = z;
  out = Quat(axes).normalized();
  return true;
}

// Every joint's frame from positions (the wrist frame carried down each
// finger), before the reference hand's twists; false when a bone has no length.
bool carried_frames(const Positions& p, Frames& frames) {
  Quat wrist;
  if (!wrist_frame(p, wrist)) return false;
  frames[index_of(Wrist)] = wrist;
  for (const Chain& chain : kChains) {
    Quat parent = wrist;
    for (std::size_t i = 0; i + 1 < chain.size() && chain[i] != chain[i + 1]; ++i) {
      const Vec bone = at(p, chain[i]) - at(p, chain[i + 1]);  // +Z: from the child toward the wrist
      if (bone.norm() < kMinLength) return false;
      const Quat swing = Quat::FromTwoVectors(parent * Vec::UnitZ(), bone.normalized());
      parent = (swing * parent).normalized();
      frames[index_of(chain[i])] = parent;
    }
    frames[index_of(chain.back())] = parent;  // the tip: its distal bone's
  }
  frames[index_of(Palm)] = frames[index_of(MiddleMetacarpal)];
  return true;
}

float hand_size(const Positions& p) { return (at(p, MiddleProximal) - at(p, Wrist)).norm(); }

// What the conversion takes from the reference hand: per joint, the rotation
// from the carried frame to the real one, and where the placed joints sit in
// the wrist frame at size 1.
struct Reference {
  Frames twist;
  std::array<Vec, kPlaced.size()> placed;
};

const Reference& reference() {
  static const Reference ref = [] {
    const synth::HandJoints joints = synth::pose_right_hand(synth::reference_skeleton(), synth::HandPose{});
    Positions p;
    for (std::size_t i = 0; i < kJointCount; ++i) p[i] = joints[i].position;
    Frames carried;
    Reference r;
    if (!carried_frames(p, carried)) throw std::logic_error("derive_orientations: the reference hand is degenerate");
    for (std::size_t i = 0; i < kJointCount; ++i) r.twist[i] = (carried[i].conjugate() * joints[i].orientation).normalized();
    const Quat wrist = carried[index_of(Wrist)];
    for (std::size_t k = 0; k < kPlaced.size(); ++k) {
      r.placed[k] = wrist.conjugate() * (at(p, kPlaced[k]) - at(p, Wrist)) / hand_size(p);
    }
    return r;
  }();
  return ref;
}

}  // namespace

bool derive_orientations_reads(Joint joint) {
  for (Joint placed : kPlaced) {
    if (joint == placed) return false;
  }
  return true;
}

DeriveStatus derive_orientations(HandFrame& frame) {
  if (!frame.active) return DeriveStatus::HandInactive;
  constexpr std::uint32_t kTracked = location_flags::kPositionTracked;
  bool all_tracked = true;
  Positions p;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointPose& joint = frame.joints[i];
    if (derive_orientations_reads(static_cast<Joint>(i))) {
      if (!joint.position_valid() || !joint.position.allFinite()) return DeriveStatus::MissingJoints;
      all_tracked = all_tracked && (joint.flags & kTracked) != 0;
    }
    // a left hand becomes its mirror image, a right hand
    p[i] = frame.hand == Hand::Left ? mirror_x(joint.position) : joint.position;
  }

  const Reference& ref = reference();
  Frames carried;
  Quat wrist;
  if (!wrist_frame(p, wrist)) return DeriveStatus::Degenerate;
  std::array<bool, kJointCount> placed{};
  for (std::size_t k = 0; k < kPlaced.size(); ++k) {
    const JointPose& joint = frame[kPlaced[k]];
    if (joint.position_valid() && joint.position.allFinite()) continue;
    p[index_of(kPlaced[k])] = at(p, Wrist) + wrist * (ref.placed[k] * hand_size(p));
    placed[index_of(kPlaced[k])] = true;
  }
  if (!carried_frames(p, carried)) return DeriveStatus::Degenerate;

  const std::uint32_t derived_flags =
      all_tracked ? location_flags::kAll : location_flags::kPositionValid | location_flags::kOrientationValid;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    JointPose& joint = frame.joints[i];
    const Quat q = (carried[i] * ref.twist[i]).normalized();
    joint.orientation = frame.hand == Hand::Left ? mirror_x(q) : q;
    if (placed[i]) {
      joint.position = frame.hand == Hand::Left ? mirror_x(p[i]) : p[i];
      joint.flags = derived_flags;
    } else {
      joint.flags |= derived_flags & (location_flags::kOrientationValid | location_flags::kOrientationTracked);
    }
  }
  return DeriveStatus::Derived;
}

DeriveStatus derive_as_position_only(HandFrame& frame) {
  if (!frame.active) return DeriveStatus::HandInactive;
  constexpr std::uint32_t kOrientationFlags = location_flags::kOrientationValid | location_flags::kOrientationTracked;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    JointPose& joint = frame.joints[i];
    if (derive_orientations_reads(static_cast<Joint>(i))) {
      joint.flags &= ~kOrientationFlags;
      joint.orientation = Quat::Identity();
    } else {
      joint = JointPose{};
    }
  }
  return derive_orientations(frame);
}

}  // namespace handloco
