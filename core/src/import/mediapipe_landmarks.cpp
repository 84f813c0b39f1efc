// The nominal scale both MediaPipe importers give their frames.

#include "handloco/import/mediapipe_landmarks.hpp"

#include <algorithm>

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

}  // namespace handloco
