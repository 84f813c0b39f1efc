// handy-work pose names and wrist-space conversion.

#include "handloco/import/handywork_poses.hpp"

#include <Eigen/Geometry>

namespace handloco {

std::string_view handywork_pose_class(std::string_view pose_name) {
  if (pose_name == "fist") return "fist";
  if (pose_name == "point" || pose_name == "pointing") return "pointing";
  return "unknown";
}

void to_wrist_space(std::array<JointPose, kWebXrJointCount>& joints) {
  const JointPose wrist = joints[0];  // WebXR index 0 is the wrist
  const Eigen::Quaternionf inverse = wrist.orientation.normalized().conjugate();
  for (JointPose& j : joints) {
    j.position = inverse * (j.position - wrist.position);
    j.orientation = inverse * j.orientation;  // not renormalised: an input already unit stays bit-exact
  }
}

}  // namespace handloco
