// Joint distances between hands (realism.hpp).

#include "handloco/synth/realism.hpp"

#include <stdexcept>

#include "handloco/pipe/features.hpp"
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
