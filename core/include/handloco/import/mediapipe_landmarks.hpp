#pragma once
// What both MediaPipe importers do with a row: read its landmark cells and,
// once the landmarks are in OpenXR axes, make the frame.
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
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "handloco/io/capture.hpp"
#include "handloco/hand/hand_frame.hpp"
#include "handloco/io/text_line_reader.hpp"
#include "handloco/hand/layouts.hpp"

namespace handloco {

// The wrist -> middle_proximal distance of the real Quest hand in
// ../shared/data/hands/quest_handywork (0.0957 m), rounded.
inline constexpr double kImportedHandSize = 0.095;  // m

// from_mediapipe21 of the translated and scaled landmarks: positions valid and
// tracked, no orientations. nullopt when wrist and middle_proximal (nearly)
// coincide: under a millionth of the hand's extent, no scale exists.
std::optional<HandFrame> mediapipe_import_frame(const std::array<Eigen::Vector3d, kMediaPipeLandmarkCount>& openxr_axes,
                                                Hand hand, std::int64_t t_ns);

// The 21 landmarks of a data row as logged (image axes): `dimensions` (2 or 3)
// numbers each from cells[first_field] on (x0, y0[, z0], x1, ...); z is 0 when
// there are two. A cell that is not a finite number fails at the reader's line:
// "field 4 (y1): `0.7x` is not a finite number".
std::array<Eigen::Vector3d, kMediaPipeLandmarkCount> read_mediapipe_landmarks(const TextLineReader& lines,
                                                                              std::span<const std::string_view> cells,
                                                                              std::size_t first_field,
                                                                              std::size_t dimensions);

// `row` = the frame of mediapipe_import_frame(openxr_axes, hand, t_ns), class
// `label`, no head pose; a degenerate hand fails at the reader's line.
void mediapipe_capture_row(const TextLineReader& lines,
                           const std::array<Eigen::Vector3d, kMediaPipeLandmarkCount>& openxr_axes, Hand hand,
                           std::int64_t t_ns, std::string_view label, CaptureRow& row);

}  // namespace handloco
