// graudt asl_landmarks_all.csv (MediaPipe 3-D, ASL letters) -> capture rows.

#include "handloco/import/mediapipe_asl.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "handloco/import/mediapipe_landmarks.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco {

namespace {

// The expected header: label, file, x0, y0, z0, ..., x20, y20, z20.
std::string field_name(std::size_t field) {
  if (field == 0) return "label";
  if (field == 1) return "file";
  const std::size_t landmark = (field - 2) / 3;
  return std::string(1, "xyz"[(field - 2) % 3]) + std::to_string(landmark);
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace

std::optional<std::string_view> asl_letter_class(std::string_view letter) {
  if (letter.size() != 1 || letter[0] < 'A' || letter[0] > 'Z') return std::nullopt;
  switch (letter[0]) {
    case 'A': case 'M': case 'N': case 'S': case 'T': return "fist";
    case 'D': case 'Z': return "pointing";
    case 'E': case 'G': case 'L': case 'Q': case 'X': return "excluded";
    default: return "unknown";
  }
}

MediaPipeAslSource::MediaPipeAslSource(const std::filesystem::path& path, Hand hand, double aspect,
                                       double depth_scale)
    : lines_(path), hand_(hand), aspect_(aspect), depth_scale_(depth_scale) {
  init();
}

MediaPipeAslSource::MediaPipeAslSource(std::istream& in, std::string display_name, Hand hand, double aspect,
                                       double depth_scale)
    : lines_(in, std::move(display_name)), hand_(hand), aspect_(aspect), depth_scale_(depth_scale) {
  init();
}

void MediaPipeAslSource::init() {
  if (!(std::isfinite(aspect_) && aspect_ > 0.0)) {
    throw std::invalid_argument("aspect (image height / width) must be a positive number, got " + format_number(aspect_));
  }
  if (!(std::isfinite(depth_scale_) && depth_scale_ > 0.0)) {
    throw std::invalid_argument("depth scale must be a positive number, got " + format_number(depth_scale_));
  }
  // At the default the source text stays as it was, so that captures imported before are unchanged.
  const std::string depth = depth_scale_ == kAslDefaultDepthScale
                                ? "Z = -z (relative depth)"
                                : "Z = -z * " + format_number(depth_scale_) + " (relative depth, rescaled)";
  metadata_.source = "graudt ASL alphabet landmarks (MediaPipe 3-D, one signer): " +
                     utf8_of(path_from_utf8(lines_.display_name()).filename()) +
                     "; X = x, Y = -y * " + format_number(aspect_) + " (image height / width), " + depth + "; " +
                     "hand " + std::string(hand_name(hand_)) +
                     "; wrist at the origin, scaled to a 0.095 m wrist-middle_proximal; letters: fist A M N S T, "
                     "pointing D Z, excluded E G L Q X, unknown the rest";
  metadata_.units = "m";
  metadata_.labels = std::vector<std::string>{"fist", "pointing", "unknown", "excluded"};

  if (!lines_.next()) lines_.fail("empty file: expected the header `label,file,x0,y0,z0,...,x20,y20,z20`");
  const std::size_t count = split_csv_cells(lines_.line(), cells_);
  for (std::size_t i = 0; i < std::min(count, kFields); ++i) {
    if (cells_[i] != field_name(i)) {
      lines_.fail("header field " + std::to_string(i + 1) + " is " + quote_cell(cells_[i]) + ", expected `" +
                  field_name(i) + "` (header: label,file,x0,y0,z0,...,x20,y20,z20)");
    }
  }
  if (count != kFields) {
    lines_.fail("header has " + std::to_string(count) + " fields, expected " + std::to_string(kFields) +
                " (label,file,x0,y0,z0,...,x20,y20,z20)");
  }
}

bool MediaPipeAslSource::next(CaptureRow& row) {
  if (!lines_.next()) return false;
  lines_.split_exactly(cells_, "row", "label, file, x0, y0, z0, ..., x20, y20, z20");
  const auto label = asl_letter_class(cells_[0]);
  if (!label) lines_.fail("field 1 (label): " + quote_cell(cells_[0]) + " is not a letter A-Z");

  // Image x, y (down), z (away) -> OpenXR X = x, Y = -y * aspect, Z = -z * depth scale.
  auto points = read_mediapipe_landmarks(lines_, cells_, 2, 3);
  for (Eigen::Vector3d& p : points) p = Eigen::Vector3d(p.x(), -p.y() * aspect_, -p.z() * depth_scale_);
  mediapipe_capture_row(lines_, points, hand_, rows_ * kFramePeriodNs, *label, row);
  ++rows_;
  return true;
}

}  // namespace handloco
