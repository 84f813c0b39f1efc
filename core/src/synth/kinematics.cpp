// Forward kinematics of the synthetic hand.

#include "handloco/synth/kinematics.hpp"

#include <cmath>
#include <numbers>

#include "handloco/pipe/features.hpp"

namespace handloco::synth {

namespace {

using Eigen::Quaternionf;
using Eigen::Vector3f;

constexpr float kRadiansPerDegree = std::numbers::pi_v<float> / 180.0f;

Quaternionf about(const Vector3f& axis, float degrees) {
  return Quaternionf(Eigen::AngleAxisf(degrees * kRadiansPerDegree, axis));
}

void set(HandJoints& joints, Joint j, const Vector3f& p, const Quaternionf& q, float radius) {
  JointPose& out = joints[index_of(j)];
  out.position = p;
  out.orientation = q.normalized();
  out.radius = radius;
  out.flags = location_flags::kAll;
}

Joint next(Joint j, std::size_t k) { return static_cast<Joint>(index_of(j) + k); }

Vector3f cmc_radians(const ThumbAngles& a) {
  return Vector3f(a.cmc_flexion, a.cmc_abduction, a.cmc_roll) * kRadiansPerDegree;
}

}  // namespace

Quaternionf hinge_rotation(float flexion_deg, float twist_per_degree) {
  return about(Vector3f::UnitX(), -flexion_deg) * about(Vector3f::UnitZ(), twist_per_degree * flexion_deg);
}

Quaternionf mcp_rotation(float abduction_deg, float flexion_deg, float twist_per_degree) {
  return about(Vector3f::UnitY(), abduction_deg) * hinge_rotation(flexion_deg, twist_per_degree);
}

Quaternionf cmc_rotation(const ThumbGeometry& thumb, const ThumbAngles& angles) {
  const Vector3f rotation_vector = thumb.cmc_axes * cmc_radians(angles);
  const float angle = rotation_vector.norm();
  if (angle <= 0.0f) return Quaternionf::Identity();
  return Quaternionf(Eigen::AngleAxisf(angle, rotation_vector / angle));
}

HandJoints pose_right_hand(const HandSkeleton& skeleton, const HandPose& pose) {
  HandJoints joints{};
  const auto radius = [&](Joint j) { return skeleton.radius[index_of(j)]; };
  set(joints, Joint::Wrist, Vector3f::Zero(), Quaternionf::Identity(), radius(Joint::Wrist));

  for (Finger f : kLongFingers) {
    const LongFingerGeometry& g = skeleton.finger(f);
    const FingerAngles& a = pose.finger(f);
    // MCP: abduction about the metacarpal's Y first, then flexion about the
    // abducted phalanx's X (of the two orders, this one leaves the smaller
    // residual roll on the real poses).
    const std::array<Quaternionf, 3> local = {
        mcp_rotation(a.mcp_abduction, a.mcp_flexion, g.twist[0]),
        hinge_rotation(a.pip_flexion, g.twist[1]),
        hinge_rotation(a.dip_flexion, g.twist[2]),
    };
    const Joint j0 = first_joint(f);
    Vector3f p = g.metacarpal_position;
    Quaternionf q = g.metacarpal_orientation;
    set(joints, j0, p, q, radius(j0));
    for (std::size_t k = 0; k < 4; ++k) {
      p += q * g.bones[k];
      if (k < 3) q = q * g.rest[k] * local[k];
      set(joints, next(j0, k + 1), p, q, radius(next(j0, k + 1)));
    }
  }

  const ThumbGeometry& t = skeleton.thumb;
  const ThumbAngles& a = pose.thumb;
  Vector3f p = t.metacarpal_position + t.cmc_glide * cmc_radians(a);
  Quaternionf q = t.metacarpal_orientation * cmc_rotation(t, a);
  set(joints, Joint::ThumbMetacarpal, p, q, radius(Joint::ThumbMetacarpal));
  const std::array<Quaternionf, 2> local = {hinge_rotation(a.mcp_flexion, t.twist[0]),
                                            hinge_rotation(a.ip_flexion, t.twist[1])};
  for (std::size_t k = 0; k < 3; ++k) {
    p += q * t.bones[k];
    if (k < 2) q = q * t.rest[k] * local[k];
    set(joints, next(Joint::ThumbMetacarpal, k + 1), p, q, radius(next(Joint::ThumbMetacarpal, k + 1)));
  }

  const JointPose& middle_metacarpal = joints[index_of(Joint::MiddleMetacarpal)];
  const JointPose& middle_proximal = joints[index_of(Joint::MiddleProximal)];
  set(joints, Joint::Palm, 0.5f * (middle_metacarpal.position + middle_proximal.position),
      middle_metacarpal.orientation, radius(Joint::Palm));
  return joints;
}

Pose mirrored(const Pose& pose) {
  Pose out;
  out.position = Eigen::Vector3d(-pose.position.x(), pose.position.y(), pose.position.z());
  const Eigen::Quaterniond& q = pose.orientation;
  out.orientation = Eigen::Quaterniond(q.w(), q.x(), -q.y(), -q.z());
  return out;
}

HandFrame place_hand(const HandJoints& right_wrist_frame, const Pose& wrist, Hand hand, std::int64_t t_ns) {
  HandFrame frame;
  frame.t_ns = t_ns;
  frame.hand = hand;
  frame.active = true;
  const Quaternionf r = wrist.orientation.cast<float>().normalized();
  const Vector3f t = wrist.position.cast<float>();
  for (std::size_t j = 0; j < kJointCount; ++j) {
    JointPose joint = right_wrist_frame[j];
    joint.position = r * joint.position + t;
    joint.orientation = (r * joint.orientation).normalized();
    if (hand == Hand::Left) {
      joint.position = mirror_x(joint.position);
      joint.orientation = mirror_x(joint.orientation);
    }
    frame.joints[j] = joint;
  }
  return frame;
}

}  // namespace handloco::synth
