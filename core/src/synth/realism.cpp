// Joint distances between hands (realism.hpp).

#include "handloco/synth/realism.hpp"

#include <stdexcept>

#include "handloco/pipe/features.hpp"
#include "handloco/synth/derived_orientations.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {

namespace {

HandFrame right_wrist_frame(const HandFrame& in) {
  HandFrame f;
  to_wrist_frame(in, f);
  mirror_to_right(f);
  return f;
}

}  // namespace

std::array<Joint, PositionOnlyShape::kJoints> position_only_joints() {
  std::array<Joint, PositionOnlyShape::kJoints> joints{};
  std::size_t n = 0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const auto joint = static_cast<Joint>(j);
    if (joint != Joint::Wrist && derive_orientations_reads(joint)) joints.at(n++) = joint;
  }
  if (n != joints.size()) throw std::logic_error("position_only_joints: a position-only hand has 21 joints");
  return joints;
}

PositionOnlyShape position_only_shape(const HandFrame& hand, float hand_size_m) {
  HandFrame converted = hand;
  if (derive_as_position_only(converted) != DeriveStatus::Derived) {
    throw std::invalid_argument("position_only_shape: the hand cannot be converted from its positions");
  }
  const HandFrame f = right_wrist_frame(converted);
  const float size = f[Joint::MiddleProximal].position.norm();  // the wrist is the origin
  if (!(size > 0.0f)) throw std::invalid_argument("position_only_shape: the hand has no size");
  static const std::array<Joint, PositionOnlyShape::kJoints> joints = position_only_joints();
  PositionOnlyShape shape;
  for (std::size_t k = 0; k < joints.size(); ++k) shape.positions[k] = f[joints[k]].position * (hand_size_m / size);
  return shape;
}

JointDistance shape_distance(const PositionOnlyShape& a, const PositionOnlyShape& b) {
  static const std::array<Joint, PositionOnlyShape::kJoints> joints = position_only_joints();
  JointDistance d;
  double sum = 0.0;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const float mm = 1000.0f * (a.positions[k] - b.positions[k]).norm();
    sum += mm;
    if (mm > d.max_mm) d.max_mm = mm, d.worst = joints[k];
  }
  d.joints = joints.size();
  d.mean_mm = static_cast<float>(sum / static_cast<double>(d.joints));
  return d;
}

float shape_mean_distance_mm(const PositionOnlyShape& a, const PositionOnlyShape& b) {
  float sum = 0.0f;
  for (std::size_t k = 0; k < PositionOnlyShape::kJoints; ++k) sum += (a.positions[k] - b.positions[k]).norm();
  return 1000.0f * sum / static_cast<float>(PositionOnlyShape::kJoints);
}

JointDistance joint_distance(const HandFrame& a, const HandFrame& b) {
  if (!a[Joint::Wrist].position_valid() || !a[Joint::Wrist].orientation_valid() ||
      !b[Joint::Wrist].position_valid() || !b[Joint::Wrist].orientation_valid()) {
    throw std::invalid_argument("joint_distance: both hands need a valid wrist pose");
  }
  const HandFrame x = right_wrist_frame(a), y = right_wrist_frame(b);
  JointDistance d;
  double sum = 0.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (j == index_of(Joint::Wrist) || !x.joints[j].position_valid() || !y.joints[j].position_valid()) continue;
    const float mm = 1000.0f * (x.joints[j].position - y.joints[j].position).norm();
    sum += mm;
    ++d.joints;
    if (mm > d.max_mm) d.max_mm = mm, d.worst = static_cast<Joint>(j);
  }
  if (d.joints == 0) throw std::invalid_argument("joint_distance: no joint valid in both hands");
  d.mean_mm = static_cast<float>(sum / static_cast<double>(d.joints));
  return d;
}

HandFrame canonical_frame(Family family) {
  return place_hand(pose_right_hand(reference_skeleton(), canonical_pose(family)), Pose{}, Hand::Right, 0);
}

}  // namespace handloco::synth
