#pragma once
// The virtual hand the operator sees: each valid joint as a dot and each bone whose two
// joints are valid as a line, in the colour of the locomotion mode, so the operator can
// tell at a glance what the classifier decided (translation, rotation or fixed).

#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/locomotion.hpp"
#include "handloco/io/png.hpp"

namespace handloco::vulkan {

// Fixed: grey; translation: green; rotation: orange (distinct for colour-blind viewers
// by lightness too).
Rgb mode_color(Mode mode);

struct HandOverlay {
  std::vector<Eigen::Vector3f> joints;                                // world space
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> bones;     // world space
  Rgb color;
  // > 0: this overlay's dot diameter in pixels (a prompt's text, sized to its dot pitch);
  // 0: FrameDesc::joint_px.
  float dot_px = 0.0f;
};

// The OpenXR hand skeleton's bones (wrist to each metacarpal, then along each finger), as
// joint pairs.
const std::vector<std::pair<Joint, Joint>>& hand_bones();

// The overlay for one frame: joints with a valid position, mapped by world_from_hand
// (e.g. the locomotion's world-from-tracking). An inactive hand gives an empty overlay.
HandOverlay make_hand_overlay(const HandFrame& frame, Mode mode,
                              const Eigen::Isometry3f& world_from_hand = Eigen::Isometry3f::Identity());

}  // namespace handloco::vulkan
