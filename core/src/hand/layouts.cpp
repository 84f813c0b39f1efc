// Layout conversions: OpenXR-26 <-> Oculus-24, WebXR-25, MediaPipe-21.

#include "handloco/hand/layouts.hpp"

#include <Eigen/Geometry>

namespace handloco {

namespace {

// Shortest-arc rotation taking unit vector `from` onto unit vector `to`;
// `fallback` when they are (nearly) opposite and the arc is undefined.
Eigen::Quaternionf swing(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                         const Eigen::Quaternionf& fallback) {
  const float c = from.dot(to);
  if (c < -1.0f + 1e-6f) return fallback;
  // The half-way quaternion (1 + cos, from x to), normalised: no trigonometry,
  // and exactly the identity when the vectors agree.
  const Eigen::Vector3f axis = from.cross(to);
  return Eigen::Quaternionf(1.0f + c, axis.x(), axis.y(), axis.z()).normalized();
}

}  // namespace

JointPose oculus_forearm_stub(const JointPose& wrist) {
  JointPose out;
  out.position = wrist.position + wrist.orientation * Eigen::Vector3f(0.0f, 0.0f, kForearmStubOffset);
  out.orientation = wrist.orientation;
  out.flags = wrist.flags;
  return out;  // radius: unknown
}

JointPose oculus_thumb0(const JointPose& wrist, const JointPose& metacarpal) {
  JointPose out;
  out.position = wrist.position + kThumb0Fraction * (metacarpal.position - wrist.position);
  out.orientation = metacarpal.orientation;
  out.flags = wrist.flags & metacarpal.flags;
  const Eigen::Vector3f toward_wrist = wrist.position - metacarpal.position;
  const float length = toward_wrist.norm();
  if (length > 1e-6f) {
    const Eigen::Vector3f z = metacarpal.orientation * Eigen::Vector3f::UnitZ();
    const Eigen::Vector3f x = metacarpal.orientation * Eigen::Vector3f::UnitX();
    // 180 degrees about the metacarpal's X: w = 0, vector part = X.
    const Eigen::Quaternionf half_turn(0.0f, x.x(), x.y(), x.z());
    out.orientation = swing(z, toward_wrist / length, half_turn) * metacarpal.orientation;
  }
  return out;
}

void to_oculus24(const HandFrame& in, std::array<JointPose, kOculusBoneCount>& out) {
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
    if (const auto j = kOculusBoneJoint[b]) out[b] = in[*j];
  }
  const JointPose& wrist = in[Joint::Wrist];
  out[index_of(OculusBone::ForearmStub)] = oculus_forearm_stub(wrist);
  out[index_of(OculusBone::Thumb0)] = oculus_thumb0(wrist, in[Joint::ThumbMetacarpal]);
}

HandFrame from_webxr25(const std::array<JointPose, kWebXrJointCount>& joints, Hand hand,
                       std::int64_t t_ns) {
  HandFrame frame;
  frame.t_ns = t_ns;
  frame.hand = hand;
  frame.active = true;
  for (std::size_t i = 0; i < kWebXrJointCount; ++i) frame[kWebXrJoint[i]] = joints[i];
  return frame;  // palm: default JointPose, flags 0
}

void to_webxr25(const HandFrame& in, std::array<JointPose, kWebXrJointCount>& out) {
  for (std::size_t i = 0; i < kWebXrJointCount; ++i) out[i] = in[kWebXrJoint[i]];
}

HandFrame from_mediapipe21(const std::array<Eigen::Vector3f, kMediaPipeLandmarkCount>& landmarks,
                           Hand hand, std::int64_t t_ns) {
  HandFrame frame;
  frame.t_ns = t_ns;
  frame.hand = hand;
  frame.active = true;
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) {
    JointPose& joint = frame[kMediaPipeJoint[i]];
    joint.position = landmarks[i];
    joint.flags = location_flags::kPositionValid | location_flags::kPositionTracked;
  }
  return frame;
}

}  // namespace handloco
