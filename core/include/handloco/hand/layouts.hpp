#pragma once
// Joint layouts other than OpenXR's and their mappings onto HandFrame.
//
// OpenXR-26 (XrHandJointEXT, joint.hpp) is the native layout: every source is
// converted into a HandFrame, and the feature sets read from there. The other
// layouts:
//   - Oculus/OVR 24-bone hand skeleton (OVRSkeleton order): the layout of the
//     reference design's 168 features. 22 bones map onto OpenXR joints; two
//     (ForearmStub, Thumb0) have none and are derived, see to_oculus24().
//   - WebXR-25: OpenXR order without the palm.
//   - MediaPipe-21: positions only, no palm and no finger metacarpals.
// docs/joint-layouts.md has the tables and the reasons.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/hand/joint.hpp"

namespace handloco {

// ---------------------------------------------------------------- Oculus 24

// OVRSkeleton's hand bone ids (OVRPlugin.BoneId Hand_*), same numbers.
enum class OculusBone : std::uint8_t {
  WristRoot = 0,
  ForearmStub,
  Thumb0,
  Thumb1,
  Thumb2,
  Thumb3,
  Index1,
  Index2,
  Index3,
  Middle1,
  Middle2,
  Middle3,
  Ring1,
  Ring2,
  Ring3,
  Pinky0,
  Pinky1,
  Pinky2,
  Pinky3,
  ThumbTip,
  IndexTip,
  MiddleTip,
  RingTip,
  PinkyTip,
};

inline constexpr std::size_t kOculusBoneCount = 24;

constexpr std::size_t index_of(OculusBone b) { return static_cast<std::size_t>(b); }

inline constexpr std::array<std::string_view, kOculusBoneCount> kOculusBoneNames = {
    "WristRoot", "ForearmStub", "Thumb0",  "Thumb1",  "Thumb2",    "Thumb3",
    "Index1",    "Index2",      "Index3",  "Middle1", "Middle2",   "Middle3",
    "Ring1",     "Ring2",       "Ring3",   "Pinky0",  "Pinky1",    "Pinky2",
    "Pinky3",    "ThumbTip",    "IndexTip", "MiddleTip", "RingTip", "PinkyTip",
};

constexpr std::string_view oculus_bone_name(OculusBone b) { return kOculusBoneNames[index_of(b)]; }

// The OpenXR joint each Oculus bone is copied from; nullopt for the two derived
// bones. An OVR bone's pose sits at its proximal joint, as an OpenXR joint's
// does, so Index1 (proximal phalanx) is index_proximal, Pinky0 (the little
// finger's metacarpal, which OVR tracks and the other fingers' it does not) is
// little_metacarpal, Thumb1 (thumb metacarpal) is thumb_metacarpal.
inline constexpr std::array<std::optional<Joint>, kOculusBoneCount> kOculusBoneJoint = {
    Joint::Wrist,              // WristRoot
    std::nullopt,              // ForearmStub: derived
    std::nullopt,              // Thumb0 (trapezium): derived
    Joint::ThumbMetacarpal,    // Thumb1
    Joint::ThumbProximal,      // Thumb2
    Joint::ThumbDistal,        // Thumb3
    Joint::IndexProximal,      // Index1
    Joint::IndexIntermediate,  // Index2
    Joint::IndexDistal,        // Index3
    Joint::MiddleProximal,     // Middle1
    Joint::MiddleIntermediate, // Middle2
    Joint::MiddleDistal,       // Middle3
    Joint::RingProximal,       // Ring1
    Joint::RingIntermediate,   // Ring2
    Joint::RingDistal,         // Ring3
    Joint::LittleMetacarpal,   // Pinky0
    Joint::LittleProximal,     // Pinky1
    Joint::LittleIntermediate, // Pinky2
    Joint::LittleDistal,       // Pinky3
    Joint::ThumbTip,           // ThumbTip
    Joint::IndexTip,           // IndexTip
    Joint::MiddleTip,          // MiddleTip
    Joint::RingTip,            // RingTip
    Joint::LittleTip,          // PinkyTip
};

constexpr std::optional<Joint> oculus_source_joint(OculusBone b) { return kOculusBoneJoint[index_of(b)]; }

// Bit i set: OpenXR joint i feeds to_oculus24(). The derived bones need only
// wrist and thumb_metacarpal, which are mapped anyway, so these are exactly the
// 22 mapped joints (all but palm and the index, middle, ring metacarpals).
constexpr std::uint32_t oculus24_joint_mask() {
  std::uint32_t mask = 0;
  for (const auto& j : kOculusBoneJoint) {
    if (j) mask |= std::uint32_t{1} << index_of(*j);
  }
  return mask;
}

// ForearmStub: the wrist's pose moved this far along the wrist's +Z axis
// (OpenXR: +Z runs from the fingers toward the elbow). Wrist-relative it is
// therefore the constant pose ((0, 0, kForearmStubOffset), identity), just as
// the reference's forearm stub is rigid to its wrist root: it carries no
// gesture information, it only keeps the 24-bone layout. Any fixed value would
// do; 5 cm is a plausible stub length and keeps the bone a distinct point.
inline constexpr float kForearmStubOffset = 0.05f;  // m

// Thumb0 (trapezium, the carpal bone under the thumb's CMC joint). OpenXR has
// no carpal joints, but the trapezium lies on the wrist -> thumb_metacarpal
// segment, so:
//   position    = wrist + kThumb0Fraction * (thumb_metacarpal - wrist)
//   orientation = thumb_metacarpal's orientation swung (shortest arc) so that
//                 its +Z points along the segment toward the wrist, as an
//                 OpenXR bone's +Z points from its tip toward the wrist.
// The swing keeps the metacarpal's roll about the bone with no extra twist,
// is rigid-motion and mirror equivariant, and is singular only when the
// metacarpal points back at the wrist (anatomically impossible); there it falls
// back to a deterministic 180-degree turn about the metacarpal's X axis.
// Wrist-relative, Thumb0 depends on thumb_metacarpal alone: redundant, not
// noise, and it keeps the reference's 24-bone layout.
inline constexpr float kThumb0Fraction = 0.5f;

// The two derivations on their own (any one space for both arguments), for
// code that has the source joints at hand in another form.
JointPose oculus_forearm_stub(const JointPose& wrist);
JointPose oculus_thumb0(const JointPose& wrist, const JointPose& thumb_metacarpal);

// Fills out[OculusBone] from a HandFrame in the frame's own space. Mapped bones
// are copied (pose, radius, flags). Derived bones take the AND of their
// sources' flags (ForearmStub: wrist; Thumb0: wrist & thumb_metacarpal) and an
// unknown (NaN) radius. Fields whose valid bits are clear are computed from
// whatever the frame holds and must not be read, as in JointPose.
void to_oculus24(const HandFrame& in, std::array<JointPose, kOculusBoneCount>& out);

// ----------------------------------------------------------------- WebXR 25

inline constexpr std::size_t kWebXrJointCount = 25;

// WebXR XRHandJoint order is OpenXR's without the palm: WebXR index i is
// OpenXR joint i + 1.
inline constexpr std::array<Joint, kWebXrJointCount> kWebXrJoint = [] {
  std::array<Joint, kWebXrJointCount> t{};
  for (std::size_t i = 0; i < kWebXrJointCount; ++i) t[i] = static_cast<Joint>(i + 1);
  return t;
}();

// The WebXR index of an OpenXR joint; nullopt for the palm.
constexpr std::optional<std::size_t> webxr25_index(Joint j) {
  if (j == Joint::Palm) return std::nullopt;
  return index_of(j) - 1;
}

// An active frame of the given hand; the palm stays invalid (flags 0).
HandFrame from_webxr25(const std::array<JointPose, kWebXrJointCount>& joints, Hand hand,
                       std::int64_t t_ns);
void to_webxr25(const HandFrame& in, std::array<JointPose, kWebXrJointCount>& out);

// ------------------------------------------------------------- MediaPipe 21

inline constexpr std::size_t kMediaPipeLandmarkCount = 21;

// MediaPipe landmark -> OpenXR joint (../shared/README.md): 0 wrist; thumb
// 1 CMC, 2 MCP, 3 IP, 4 tip -> thumb_metacarpal .. thumb_tip; each finger's
// MCP, PIP, DIP, tip -> _proximal, _intermediate, _distal, _tip.
inline constexpr std::array<Joint, kMediaPipeLandmarkCount> kMediaPipeJoint = {
    Joint::Wrist,
    Joint::ThumbMetacarpal,  Joint::ThumbProximal,      Joint::ThumbDistal,  Joint::ThumbTip,
    Joint::IndexProximal,    Joint::IndexIntermediate,  Joint::IndexDistal,  Joint::IndexTip,
    Joint::MiddleProximal,   Joint::MiddleIntermediate, Joint::MiddleDistal, Joint::MiddleTip,
    Joint::RingProximal,     Joint::RingIntermediate,   Joint::RingDistal,   Joint::RingTip,
    Joint::LittleProximal,   Joint::LittleIntermediate, Joint::LittleDistal, Joint::LittleTip,
};

// The MediaPipe landmark of an OpenXR joint; nullopt for palm and the finger
// metacarpals, which MediaPipe does not have.
constexpr std::optional<std::size_t> mediapipe21_index(Joint j) {
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) {
    if (kMediaPipeJoint[i] == j) return i;
  }
  return std::nullopt;
}

// An active frame with the landmarks as positions: mapped joints get
// kPositionValid | kPositionTracked and no orientation bits (identity
// orientation, NaN radius, not to be read); palm and the index..little
// metacarpals stay invalid. Landmarks are taken as they come: convert
// MediaPipe's image axes to OpenXR's before calling if the consumer cares.
HandFrame from_mediapipe21(const std::array<Eigen::Vector3f, kMediaPipeLandmarkCount>& landmarks,
                           Hand hand, std::int64_t t_ns);

}  // namespace handloco
