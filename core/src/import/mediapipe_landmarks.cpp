// What both MediaPipe importers share: reading a row's landmarks, and the nominal scale of their frames.

#include "handloco/import/mediapipe_landmarks.hpp"

#include <algorithm>
#include <string>

namespace handloco {

namespace {
constexpr double kDegenerateFraction = 1e-6;
}  // namespace

std::optional<HandFrame> mediapipe_import_frame(const std::array<Eigen::Vector3d, kMediaPipeLandmarkCount>& openxr_axes,
                                                Hand hand, std::int64_t t_ns) {
  const Eigen::Vector3d wrist = openxr_axes[0];
  const double size = (openxr_axes[*mediapipe21_index(Joint::MiddleProximal)] - wrist).norm();
  double extent = 0.0;
  for (const Eigen::Vector3d& p : openxr_axes) extent = std::max(extent, (p - wrist).norm());
  // A palm a millionth of the hand's extent is a collapsed detection, not a scale.
  if (!(size > kDegenerateFraction * extent)) return std::nullopt;
  const double scale = kImportedHandSize / size;
  std::array<Eigen::Vector3f, kMediaPipeLandmarkCount> landmarks;
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) {
    landmarks[i] = ((openxr_axes[i] - wrist) * scale).cast<float>();
  }
  return from_mediapipe21(landmarks, hand, t_ns);
}

std::array<Eigen::Vector3d, kMediaPipeLandmarkCount> read_mediapipe_landmarks(const TextLineReader& lines,
                                                                              std::span<const std::string_view> cells,
                                                                              std::size_t first_field,
                                                                              std::size_t dimensions) {
  std::array<Eigen::Vector3d, kMediaPipeLandmarkCount> points;
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) {
    points[i] = Eigen::Vector3d::Zero();
    for (std::size_t axis = 0; axis < dimensions; ++axis) {
      const std::size_t field = first_field + dimensions * i + axis;
      const auto value = parse_finite_number(cells[field]);
      if (!value) {
        lines.fail("field " + std::to_string(field + 1) + " (" + "xyz"[axis] + std::to_string(i) +
                   "): " + quote_cell(cells[field]) + " is not a finite number");
      }
      points[i][static_cast<Eigen::Index>(axis)] = *value;
    }
  }
  return points;
}

void mediapipe_capture_row(const TextLineReader& lines,
                           const std::array<Eigen::Vector3d, kMediaPipeLandmarkCount>& openxr_axes, Hand hand,
                           std::int64_t t_ns, std::string_view label, CaptureRow& row) {
  auto frame = mediapipe_import_frame(openxr_axes, hand, t_ns);
  if (!frame) lines.fail("degenerate hand: the wrist (0) and middle finger MCP (9) coincide");
  row.frame = *frame;
  row.label.assign(label);
  row.head.reset();
}

}  // namespace handloco
