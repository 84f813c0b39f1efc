// Kazuhito00 keypoint.csv (2-D MediaPipe) -> capture rows.

#include "handloco/import/mediapipe2d.hpp"

#include <string>

#include "handloco/import/mediapipe_landmarks.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco {

std::optional<std::string_view> kazuhito_label_class(std::string_view label) {
  if (label == "0") return "unknown";   // Open
  if (label == "1") return "fist";      // Close
  if (label == "2") return "pointing";  // Pointer
  return std::nullopt;
}

MediaPipe2dSource::MediaPipe2dSource(const std::filesystem::path& path, Hand hand) : lines_(path), hand_(hand) {
  init_metadata();
}

MediaPipe2dSource::MediaPipe2dSource(std::istream& in, std::string display_name, Hand hand)
    : lines_(in, std::move(display_name)), hand_(hand) {
  init_metadata();
}

void MediaPipe2dSource::init_metadata() {
  metadata_.source = "Kazuhito00 keypoint.csv (MediaPipe 2-D, mirrored webcam image): " +
                     utf8_of(path_from_utf8(lines_.display_name()).filename()) +
                     "; X = x, Y = -y, z = 0 (2-D source, no depth); wrist at the origin, scaled to a 0.095 m "
                     "wrist-middle_proximal; labels 0 Open -> unknown, 1 Close -> fist, 2 Pointer -> pointing";
  metadata_.units = "m";
  metadata_.labels = std::vector<std::string>{"fist", "pointing", "unknown"};
  // A machine-readable mark for tools that must not mistake z = 0 for depth.
  metadata_.extra.emplace_back("dimensions", "2");
}

bool MediaPipe2dSource::next(CaptureRow& row) {
  if (!lines_.next()) return false;
  lines_.split_exactly(cells_, "row", "label, x0, y0, ..., x20, y20");
  const auto label = kazuhito_label_class(cells_[0]);
  if (!label) {
    lines_.fail("field 1 (label): " + quote_cell(cells_[0]) + " is not a label: 0 (Open), 1 (Close) or 2 (Pointer)");
  }

  // Image x, y -> OpenXR X = x, Y = -y (image y points down); no depth.
  auto points = read_mediapipe_landmarks(lines_, cells_, 1, 2);
  for (Eigen::Vector3d& p : points) p = Eigen::Vector3d(p.x(), -p.y(), 0.0);
  mediapipe_capture_row(lines_, points, hand_, rows_ * kFramePeriodNs, *label, row);
  ++rows_;
  return true;
}

}  // namespace handloco
