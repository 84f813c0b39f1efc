#pragma once
// What both MediaPipe importers do once a row's landmarks are in OpenXR axes.
//
// MediaPipe has no metric scale (image-normalised x, y; relative depth), so
// each frame is given a nominal one: translated so that the wrist is at the
// origin and scaled so that |middle_proximal - wrist| (landmarks 0 -> 9) is
// kImportedHandSize. The shape is kept exactly (one uniform scale per frame);
// the `position` feature set, which divides by that same distance, does not
// see the choice. A nominal size only makes the numbers plausible metres for
// plots and for tools that assume a hand-sized hand.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "handloco/hand_frame.hpp"
#include "handloco/layouts.hpp"

namespace handloco {

// The wrist -> middle_proximal distance of the real Quest hand in
// ../shared/data/hands/quest_handywork (0.0957 m), rounded.
inline constexpr double kImportedHandSize = 0.095;  // m

// from_mediapipe21 of the translated and scaled landmarks: positions valid and
// tracked, no orientations. nullopt when wrist and middle_proximal (nearly)
// coincide: under a millionth of the hand's extent, no scale exists.
std::optional<HandFrame> mediapipe_import_frame(const std::array<Eigen::Vector3d, kMediaPipeLandmarkCount>& openxr_axes,
                                                Hand hand, std::int64_t t_ns);

}  // namespace handloco
