#pragma once
// Importer for the Kazuhito00 hand-gesture-recognition-using-mediapipe
// keypoint.csv (../shared/data/hands/mediapipe_kazuhito00): 2-D MediaPipe
// landmarks, no header, one row per sample:
//   label, x0, y0, x1, y1, ..., x20, y20        (43 fields)
// x, y in image pixels relative to the wrist, divided by the row's largest
// absolute value; image y points down; the recording app mirrors the camera
// image (cv.flip) before MediaPipe sees it. Labels 0 Open, 1 Close, 2 Pointer.
//
// Each row becomes one frame (docs/importers.md has the reasons):
//   - label 0 Open -> unknown, 1 Close -> fist, 2 Pointer -> pointing;
//   - OpenXR axes: X = x, Y = -y (image y down -> +Y up), Z = 0: the set has
//     no depth, and the capture's `source` and `dimensions: 2` say so;
//   - the mirrored image is kept as logged: a planar hand has no handedness
//     (mirroring it equals turning it over), so which hand it "is" changes no
//     position feature; the rows say `right` unless ImportOptions::hand says
//     otherwise;
//   - the nominal scale of mediapipe_import_frame();
//   - t_ns = row index x 33,333,333 (a nominal 30 Hz: the rows are
//     independent samples, not a recording).

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "handloco/import/import_source.hpp"
#include "handloco/hand/layouts.hpp"
#include "handloco/io/text_line_reader.hpp"

namespace handloco {

// The class of a keypoint.csv label cell ("0", "1", "2"); nullopt otherwise.
std::optional<std::string_view> kazuhito_label_class(std::string_view label);

class MediaPipe2dSource : public ImportSource {
 public:
  static constexpr std::size_t kFields = 1 + 2 * kMediaPipeLandmarkCount;  // 43
  static constexpr std::int64_t kFramePeriodNs = 33'333'333;

  MediaPipe2dSource(const std::filesystem::path& path, Hand hand = Hand::Right);
  MediaPipe2dSource(std::istream& in, std::string display_name, Hand hand = Hand::Right);

  const CaptureMetadata& metadata() const override { return metadata_; }
  bool next(CaptureRow& row) override;

 private:
  void init_metadata();

  TextLineReader lines_;
  Hand hand_;
  CaptureMetadata metadata_;
  std::array<std::string_view, kFields> cells_{};
  std::int64_t rows_ = 0;
};

}  // namespace handloco
