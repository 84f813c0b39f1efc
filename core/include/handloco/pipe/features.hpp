#pragma once
// The feature pipeline: HandFrame -> the MLP's input vector, once per frame.
//
// paper168 (the reference design), in this order:
//   1. the hand's joints in the Oculus 24-bone layout (layouts.hpp),
//   2. expressed in the wrist frame (wrist_frame_of / to_wrist_frame),
//   3. a left hand mirrored into right-hand form (mirror_x), so one model
//      serves either hand,
//   4. each quaternion's sign fixed against a per-bone reference
//      (canonical_sign, kPaper168SignReference),
//   5. written as, for each bone b in OVRSkeleton order (WristRoot,
//      ForearmStub, Thumb0 .. PinkyTip):
//        out[7b + 0..2] = x, y, z      (metres, wrist frame)
//        out[7b + 3..6] = qx, qy, qz, qw
// WristRoot is then always (0,0,0, 0,0,0,1) and ForearmStub always
// (0,0,kForearmStubOffset, 0,0,0,1): 14 constant inputs, kept for the layout.
//
// position (for sources without orientations: MediaPipe, WebXR position dumps)
// reads only the positions of the 21 joints MediaPipe has (kMediaPipeJoint):
//   1. relative to the wrist, a left hand's mirrored in x (any reflection
//      would do: the next steps are rigid-motion invariant),
//   2. in a frame built from those positions: a = index_proximal, b =
//      little_proximal (wrist-relative); +Y = b x a (out of the back of a
//      right hand), -Z = a + b (toward the fingers, between the two bases),
//      +X = Y x Z (toward the little finger); right-handed,
//   3. divided by the hand size |middle_proximal - wrist|,
//   4. written as out[3k + 0..2] = x, y, z of joint kMediaPipeJoint[k].
// kPositionConstantFeatures are exactly 0 by construction. docs/features.md
// has the reasons.

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "handloco/pipe/feature_sets.hpp"
#include "handloco/hand/hand_frame.hpp"
#include "handloco/hand/layouts.hpp"

namespace handloco {

// ------------------------------------------------------------ wrist frame

// The rigid map from a hand's space into its wrist's frame:
//   p' = q_w^-1 (p - p_w),   q' = q_w^-1 q.
// The wrist orientation is normalised first, so a slightly non-unit stored
// quaternion (capture files keep 6 digits) cannot scale every position.
struct WristFrame {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Quaternionf inverse = Eigen::Quaternionf::Identity();  // q_w^-1

  Eigen::Vector3f position(const Eigen::Vector3f& p) const { return inverse * (p - origin); }
  Eigen::Quaternionf orientation(const Eigen::Quaternionf& q) const { return inverse * q; }
  void apply(JointPose& joint) const {
    joint.position = position(joint.position);
    joint.orientation = orientation(joint.orientation);
  }
};

WristFrame wrist_frame_of(const JointPose& wrist);

// In place: every joint into the given wrist's frame (take the WristFrame
// before transforming the wrist itself; it ends up at the identity).
void to_wrist_frame(std::span<JointPose> joints, const WristFrame& wrist);
// The whole frame into its own wrist's frame; `out` may be `in`.
void to_wrist_frame(const HandFrame& in, HandFrame& out);

// --------------------------------------------------------------- mirroring

// Reflection through the wrist frame's YZ-plane, applied to wrist-frame poses:
// p -> (-x, y, z) and, for a joint frame R -> M R M with M = diag(-1, 1, 1),
// q (x, y, z, w) -> (x, -y, -z, w). A left hand comes out as the right hand it
// mirrors, with OpenXR's right-handed joint axes (+Y still out of the back of
// the hand, +Z still toward the wrist). The real Quest left/right poses in
// ../shared relate exactly this way (tests/core/test_features.cpp).
inline Eigen::Vector3f mirror_x(const Eigen::Vector3f& p) { return {-p.x(), p.y(), p.z()}; }
inline Eigen::Quaternionf mirror_x(const Eigen::Quaternionf& q) {
  return Eigen::Quaternionf(q.w(), q.x(), -q.y(), -q.z());
}
void mirror_x(std::span<JointPose> joints);
// A wrist-frame HandFrame of a left hand becomes its right-hand mirror image
// (hand = Right); a right hand is left alone.
void mirror_to_right(HandFrame& wrist_frame);

// ---------------------------------------------------- quaternion sign rule

// q and -q are one rotation, but the MLP sees opposite inputs. Rule: the sign
// with dot(q, ref) >= 0, where ref is the bone's wrist-relative rotation in a
// half-curled reference right hand. The features then jump only where a bone
// is 180 degrees from its reference. A naive "w >= 0" (ref = identity) puts
// that jump at 180 degrees of flexion, exactly where a fist's intermediate
// phalanges sit (real Quest fist: 160-175 degrees, |w| < 0.16).
//
// Reference hand (right hand, wrist frame; OpenXR flexion is a rotation about
// the bone's -X): each joint flexed to the middle of its anatomical range,
// accumulated down the finger:
//   fingers  MCP -30..90 -> 30,  PIP 0..110 -> 55,  DIP -10..80 -> 35:
//     metacarpal 0, proximal 30, intermediate 85, distal and tip 120 degrees
//   thumb    base T = mean wrist-relative thumb_metacarpal rotation of the 14
//            real Quest poses (87 deg about (0.08, 0.47, 0.88)), then
//            MCP 0..60 -> 30, IP -10..80 -> 35:
//     Thumb0, Thumb1 = T;  Thumb2 = T R_x(-30);  Thumb3, ThumbTip = T R_x(-65)
//   WristRoot, ForearmStub: identity.
// Each reachable range then lies inside +-180 of its reference with margin:
// the distal bones (the widest range, about -40..280) keep 20 degrees at the
// anatomical extremes; on the real poses every bone stays >= 54 degrees clear.
inline Eigen::Quaternionf canonical_sign(const Eigen::Quaternionf& q, const Eigen::Quaternionf& ref) {
  return q.coeffs().dot(ref.coeffs()) < 0.0f ? Eigen::Quaternionf(-q.coeffs()) : q;
}

// (x, y, z, w) per OculusBone; tests check them against the rule above.
inline constexpr std::array<std::array<float, 4>, kOculusBoneCount> kPaper168SignReference = {{
    {0.0f, 0.0f, 0.0f, 1.0f},                       // WristRoot
    {0.0f, 0.0f, 0.0f, 1.0f},                       // ForearmStub
    {0.058005f, 0.323027f, 0.603051f, 0.727061f},   // Thumb0: T
    {0.058005f, 0.323027f, 0.603051f, 0.727061f},   // Thumb1: T
    {-0.132149f, 0.155939f, 0.666108f, 0.717300f},  // Thumb2: T R_x(-30)
    {-0.341729f, -0.051581f, 0.682170f, 0.644363f}, // Thumb3: T R_x(-65)
    {-0.258819f, 0.0f, 0.0f, 0.965926f},            // Index1: R_x(-30)
    {-0.675590f, 0.0f, 0.0f, 0.737277f},            // Index2: R_x(-85)
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // Index3: R_x(-120)
    {-0.258819f, 0.0f, 0.0f, 0.965926f},            // Middle1
    {-0.675590f, 0.0f, 0.0f, 0.737277f},            // Middle2
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // Middle3
    {-0.258819f, 0.0f, 0.0f, 0.965926f},            // Ring1
    {-0.675590f, 0.0f, 0.0f, 0.737277f},            // Ring2
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // Ring3
    {0.0f, 0.0f, 0.0f, 1.0f},                       // Pinky0: metacarpal
    {-0.258819f, 0.0f, 0.0f, 0.965926f},            // Pinky1
    {-0.675590f, 0.0f, 0.0f, 0.737277f},            // Pinky2
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // Pinky3
    {-0.341729f, -0.051581f, 0.682170f, 0.644363f}, // ThumbTip: as Thumb3
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // IndexTip: as Index3
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // MiddleTip
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // RingTip
    {-0.866025f, 0.0f, 0.0f, 0.500000f},            // PinkyTip
}};

// ------------------------------------------------------ position layout

// out[3k + 0..2] is joint kMediaPipeJoint[k]; nullopt for the joints the set
// does not read (palm, index..little metacarpals).
constexpr std::optional<std::size_t> position_feature_offset(Joint j) {
  const auto k = mediapipe21_index(j);
  return k ? std::optional<std::size_t>(3 * *k) : std::nullopt;
}

// Inputs that are 0 in every frame (written as exact zeros, so that a trainer
// sees zero spread, not float noise): the wrist's x, y, z (the origin) and the
// y of index_proximal and little_proximal (they span the XZ-plane).
inline constexpr std::array<std::size_t, 5> kPositionConstantFeatures = {0, 1, 2, 3 * 5 + 1, 3 * 17 + 1};

// ------------------------------------------------------------ extraction

enum class FeatureStatus {
  Ok,
  HandInactive,   // frame.active is false
  MissingJoints,  // a joint the set needs lacks a valid bit it needs
  NonFinite,      // a NaN or infinity reached the output (bad input values)
};

std::string_view feature_status_name(FeatureStatus s);

// Turns HandFrames into one feature set's vectors. Cheap to copy, no state
// between calls, no heap allocation in extract(): it runs every frame.
class FeatureExtractor {
 public:
  // Throws std::invalid_argument for a name find_feature_set() does not know
  // (or one it knows that has no extractor in this build).
  explicit FeatureExtractor(std::string_view feature_set);

  std::string_view name() const { return info_->name; }
  std::size_t width() const { return info_->width; }
  const FeatureSetInfo& info() const { return *info_; }

  // Writes width() floats to `out`. Ok only when the hand is active, every
  // joint the set needs is valid (paper168: the 22 joints oculus24_joint_mask()
  // names, position and orientation; position: the 21 MediaPipe joints,
  // position only) and every value is finite; otherwise the content of `out`
  // is unspecified. A set that needs orientations, given a positions-only frame,
  // reports MissingJoints. position reports NonFinite for a degenerate hand
  // (wrist, index_proximal and little_proximal collinear, or a zero hand size);
  // paper168 for a hand with a collapsed bone (two joints of a finger's chain,
  // from the wrist to the tip, less than 1 mm apart).
  FeatureStatus extract(const HandFrame& frame, float* out) const;

  // One feature set's extraction, so that a new set is one function and one
  // table entry in features.cpp.
  using ExtractFn = FeatureStatus (*)(const HandFrame& frame, float* out);

 private:
  const FeatureSetInfo* info_;
  ExtractFn extract_;
};

}  // namespace handloco
