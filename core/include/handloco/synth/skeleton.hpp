#pragma once
// The synthetic hand's geometry: where the metacarpals sit in the wrist frame,
// each bone's offset to the next joint, each joint's rest rotation, and how the
// thumb's base moves. Angles (hand_pose.hpp) articulate it; kinematics.hpp
// turns both into the 26 OpenXR joints.
//
// The reference skeleton is the Meta Quest hand of ../shared/data/hands/
// quest_handywork (one runtime, one hand size, both hands exact mirror
// images); its numbers are constants in reference_hand.cpp, derived by
// tests/core/test_synth_calibration.cpp (docs/synthesizer.md).
//
// All geometry is for a RIGHT hand in its wrist frame (OpenXR: +Y out of the
// back of the hand, fingers toward -Z, thumb and index at -X); a left hand is
// its mirror image (kinematics.hpp).

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>

#include "handloco/hand/joint.hpp"

namespace handloco::synth {

class Rng;

enum class Finger : std::uint8_t { Thumb = 0, Index, Middle, Ring, Little };
inline constexpr std::size_t kFingerCount = 5;
inline constexpr std::size_t kLongFingerCount = 4;  // index, middle, ring, little
inline constexpr std::array<Finger, kLongFingerCount> kLongFingers = {Finger::Index, Finger::Middle, Finger::Ring,
                                                                      Finger::Little};

// 0 for the index .. 3 for the little finger; not for the thumb.
constexpr std::size_t long_finger_slot(Finger f) { return static_cast<std::size_t>(f) - 1; }
// The finger's first OpenXR joint (its metacarpal); the others follow in order.
constexpr Joint first_joint(Finger f) {
  return f == Finger::Thumb ? Joint::ThumbMetacarpal
                            : static_cast<Joint>(index_of(Joint::IndexMetacarpal) + 5 * long_finger_slot(f));
}

// Index, middle, ring, little: metacarpal (rigid in the palm) -> MCP ->
// proximal -> PIP -> intermediate -> DIP -> distal -> tip.
struct LongFingerGeometry {
  Eigen::Vector3f metacarpal_position = Eigen::Vector3f::Zero();  // wrist frame, m
  Eigen::Quaternionf metacarpal_orientation = Eigen::Quaternionf::Identity();
  // bones[k]: from joint k to joint k + 1 (metacarpal -> proximal, proximal ->
  // intermediate, intermediate -> distal, distal -> tip), in joint k's frame, m.
  std::array<Eigen::Vector3f, 4> bones{};
  // MCP, PIP, DIP: the child's rotation in its parent's frame at zero angles.
  std::array<Eigen::Quaternionf, 3> rest{Eigen::Quaternionf::Identity(), Eigen::Quaternionf::Identity(),
                                         Eigen::Quaternionf::Identity()};
  // MCP, PIP, DIP: roll about the bone's Z, degrees per degree of flexion (the
  // real joints' flexion axes are not exactly the bones' X axes).
  std::array<float, 3> twist{};
};

// Thumb: CMC (3 degrees of freedom, and the metacarpal's base glides) ->
// metacarpal -> MCP -> proximal -> IP -> distal -> tip.
struct ThumbGeometry {
  // The metacarpal's pose at zero CMC angles, wrist frame.
  Eigen::Vector3f metacarpal_position = Eigen::Vector3f::Zero();
  Eigen::Quaternionf metacarpal_orientation = Eigen::Quaternionf::Identity();
  // Columns: the CMC flexion, abduction and roll axes, unit vectors in the
  // zero-angle metacarpal frame. The CMC rotation is exp(axes * angles).
  Eigen::Matrix3f cmc_axes = Eigen::Matrix3f::Identity();
  // The metacarpal's base moves as the CMC turns (the real joint is a saddle,
  // not a ball): wrist-frame translation per radian of each CMC angle, m.
  Eigen::Matrix3f cmc_glide = Eigen::Matrix3f::Zero();
  // metacarpal -> proximal, proximal -> distal, distal -> tip, m.
  std::array<Eigen::Vector3f, 3> bones{};
  // MCP, IP rest rotations and roll couplings, as for the long fingers.
  std::array<Eigen::Quaternionf, 2> rest{Eigen::Quaternionf::Identity(), Eigen::Quaternionf::Identity()};
  std::array<float, 2> twist{};
};

struct HandSkeleton {
  std::array<LongFingerGeometry, kLongFingerCount> fingers{};
  ThumbGeometry thumb;
  std::array<float, kJointCount> radius{};  // m, per OpenXR joint
  float scale = 1.0f;                       // overall size relative to the reference

  LongFingerGeometry& finger(Finger f) { return fingers[long_finger_slot(f)]; }
  const LongFingerGeometry& finger(Finger f) const { return fingers[long_finger_slot(f)]; }
};

// Every length (positions, bones, glide, radii) times `factor`; rotations unchanged.
HandSkeleton scaled(const HandSkeleton& skeleton, float factor);

// Hand size and proportion variation.
struct SizeVariation {
  float min_scale = 0.8f;  // overall size, uniform in [min, max] x reference
  float max_scale = 1.2f;
  // Each bone (and the palm's width and length) independently times
  // 1 + N(0, sd), truncated at +-limit: people's proportions differ.
  float proportion_sd = 0.04f;
  float proportion_limit = 0.10f;

  static SizeVariation none() { return {1.0f, 1.0f, 0.0f, 0.0f}; }
};

HandSkeleton sample_skeleton(Rng& rng, const SizeVariation& variation);

// Length of a long finger (the three phalanges) or the thumb (metacarpal and
// two phalanges), m.
float finger_length(const HandSkeleton& skeleton, Finger f);

}  // namespace handloco::synth
