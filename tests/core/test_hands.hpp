#pragma once
// Test fixtures built in code: a crude stick hand in three poses, and a tiny
// hand-designed paper168 model that tells them apart. (The real synthesizer and
// trained models come with the training work; tests must not depend on them.)

#include <Eigen/Geometry>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/hand/layouts.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco::test {

// One frame at 72 Hz (the runtime's and the guided recording's rate), in ns.
inline constexpr std::int64_t kFrameNs = 13'888'889;

// A pose at `position`, turned by `orientation`.
inline Pose pose_at(const Eigen::Vector3d& position,
                    const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity()) {
  Pose p;
  p.position = position;
  p.orientation = orientation;
  return p;
}

enum class StickPose { Fist, Pointing, Flat };

// A right hand in its wrist frame (fingers along -Z, back of the hand +Y, so the
// thumb and index sit at -X as in OpenXR and the real Quest data),
// placed at `wrist` in tracking space. Every joint valid, orientations = the wrist's.
inline HandFrame stick_hand(StickPose pose, const Pose& wrist, std::int64_t t_ns, Hand hand = Hand::Right) {
  HandFrame frame;
  frame.t_ns = t_ns;
  frame.hand = hand;
  frame.active = true;
  const auto place = [&](Joint joint, Eigen::Vector3f local) {
    if (hand == Hand::Left) local.x() = -local.x();  // the mirror image
    JointPose& j = frame[joint];
    j.position = (wrist.orientation.cast<float>() * local + wrist.position.cast<float>());
    j.orientation = wrist.orientation.cast<float>();
    j.radius = 0.008f;
    j.flags = location_flags::kAll;
  };
  place(Joint::Wrist, {0, 0, 0});
  place(Joint::Palm, {0, 0, -0.05f});
  // finger: metacarpal, proximal, intermediate, distal, tip
  const auto finger = [&](Joint metacarpal, float x, bool extended) {
    const auto at = [&](int k) { return static_cast<Joint>(static_cast<int>(metacarpal) + k); };
    place(at(0), {x, 0, -0.03f});
    place(at(1), {x, 0, -0.09f});
    if (extended) {
      place(at(2), {x, 0, -0.13f});
      place(at(3), {x, 0, -0.155f});
      place(at(4), {x, 0, -0.175f});
    } else {
      place(at(2), {x, -0.03f, -0.10f});
      place(at(3), {x, -0.035f, -0.075f});
      place(at(4), {x, -0.02f, -0.07f});
    }
  };
  const bool index_out = pose != StickPose::Fist;
  const bool others_out = pose == StickPose::Flat;
  finger(Joint::IndexMetacarpal, -0.02f, index_out);
  finger(Joint::MiddleMetacarpal, 0.0f, others_out);
  finger(Joint::RingMetacarpal, 0.02f, others_out);
  finger(Joint::LittleMetacarpal, 0.04f, others_out);
  place(Joint::ThumbMetacarpal, {-0.025f, -0.01f, -0.02f});
  place(Joint::ThumbProximal, {-0.04f, -0.02f, -0.05f});
  place(Joint::ThumbDistal, {-0.03f, -0.03f, -0.07f});
  place(Joint::ThumbTip, {-0.02f, -0.035f, -0.085f});
  return frame;
}

// paper168 feature index of a bone's z coordinate (bones in OVR order, 7 values each).
inline int paper168_z(OculusBone bone) { return static_cast<int>(bone) * 7 + 2; }

// Two ReLU units measure how far the index and middle tips reach beyond 12 cm
// (wrist frame, fingers along -Z); the softmax layer then reads:
//   fist     = 2 - 3 h_index - 3 h_middle
//   pointing =     3 h_index - 3 h_middle
//   unknown  =                 2 h_middle
// Stick fist: h = (0, 0) -> logits (2, 0, 0). Pointing: tip z = -0.175 -> h_index = 5.5,
// h = (5.5, 0) -> (-14.5, 16.5, 0). Flat: h = (5.5, 5.5) -> (-31, 0, 11).
inline GestureModel hand_built_model() {
  DenseLayer hidden{Eigen::MatrixXf::Zero(2, 168), Eigen::VectorXf::Constant(2, -12.0f), Activation::ReLU};
  hidden.weights(0, paper168_z(OculusBone::IndexTip)) = -100.0f;
  hidden.weights(1, paper168_z(OculusBone::MiddleTip)) = -100.0f;
  DenseLayer output{Eigen::MatrixXf(3, 2), Eigen::VectorXf(3), Activation::Softmax};
  output.weights << -3, -3, 3, -3, 0, 2;
  output.bias << 2, 0, 0;
  return GestureModel("paper168", Eigen::VectorXf::Zero(168), Eigen::VectorXf::Ones(168),
                      {"fist", "pointing", "unknown"}, Mlp({hidden, output}),
                      {{"note", "hand-built test model (tests/core/test_hands.hpp)"}});
}

}  // namespace handloco::test
