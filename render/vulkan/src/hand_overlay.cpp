// The virtual hand's geometry (hand_overlay.hpp).

#include "handloco/vulkan/hand_overlay.hpp"

namespace handloco::vulkan {

Rgb mode_color(Mode mode) {
  switch (mode) {
    case Mode::Translation: return Rgb{40, 200, 80};
    case Mode::Rotation: return Rgb{255, 140, 0};
    case Mode::Fixed: break;
  }
  return Rgb{170, 170, 170};
}

const std::vector<std::pair<Joint, Joint>>& hand_bones() {
  using J = Joint;
  static const std::vector<std::pair<Joint, Joint>> bones = {
      {J::Wrist, J::ThumbMetacarpal},       {J::ThumbMetacarpal, J::ThumbProximal},
      {J::ThumbProximal, J::ThumbDistal},   {J::ThumbDistal, J::ThumbTip},
      {J::Wrist, J::IndexMetacarpal},       {J::IndexMetacarpal, J::IndexProximal},
      {J::IndexProximal, J::IndexIntermediate}, {J::IndexIntermediate, J::IndexDistal},
      {J::IndexDistal, J::IndexTip},        {J::Wrist, J::MiddleMetacarpal},
      {J::MiddleMetacarpal, J::MiddleProximal}, {J::MiddleProximal, J::MiddleIntermediate},
      {J::MiddleIntermediate, J::MiddleDistal}, {J::MiddleDistal, J::MiddleTip},
      {J::Wrist, J::RingMetacarpal},        {J::RingMetacarpal, J::RingProximal},
      {J::RingProximal, J::RingIntermediate}, {J::RingIntermediate, J::RingDistal},
      {J::RingDistal, J::RingTip},          {J::Wrist, J::LittleMetacarpal},
      {J::LittleMetacarpal, J::LittleProximal}, {J::LittleProximal, J::LittleIntermediate},
      {J::LittleIntermediate, J::LittleDistal}, {J::LittleDistal, J::LittleTip},
  };
  return bones;
}

HandOverlay make_hand_overlay(const HandFrame& frame, Mode mode, const Eigen::Isometry3f& world_from_hand) {
  HandOverlay overlay;
  overlay.color = mode_color(mode);
  if (!frame.active) return overlay;
  for (const JointPose& joint : frame.joints) {
    if (joint.position_valid()) overlay.joints.push_back(world_from_hand * joint.position);
  }
  for (const auto& [a, b] : hand_bones()) {
    if (frame[a].position_valid() && frame[b].position_valid()) {
      overlay.bones.emplace_back(world_from_hand * frame[a].position, world_from_hand * frame[b].position);
    }
  }
  return overlay;
}

}  // namespace handloco::vulkan
