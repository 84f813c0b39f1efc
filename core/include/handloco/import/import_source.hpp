#pragma once
// Importers: other hand-data formats -> capture CSV v1 (docs/importers.md).
//
// Each format is an ImportSource that yields CaptureRows one at a time (it
// holds one input line or one small file, never the whole input), and
// import_capture() streams any source into a capture file. Every bad input
// throws InputError("file:line: what") at the first problem.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "handloco/io/capture.hpp"
#include "handloco/hand/hand_frame.hpp"

namespace handloco {

class ImportSource {
 public:
  virtual ~ImportSource() = default;
  // What the capture's `#` lines will say: source, space, units, labels.
  virtual const CaptureMetadata& metadata() const = 0;
  // The next row (every field overwritten); false when the input is exhausted.
  virtual bool next(CaptureRow& row) = 0;
};

enum class ImportFormat {
  MediaPipe2d,   // Kazuhito00 keypoint.csv: label, 21 x (x, y), 2-D
  MediaPipeAsl,  // graudt asl_landmarks_all.csv: letter, file, 21 x (x, y, z)
  HandPose,      // handy-work *.handpose: 2 hands x 25 WebXR joints, 4x4 matrices
  WebXrCsv,      // handywork_poses_joints.csv: one row per joint
};

// Command-line names: mediapipe2d, mediapipe-asl, handpose, webxr-csv.
std::string_view import_format_name(ImportFormat format);
std::optional<ImportFormat> import_format_from_name(std::string_view name);

struct ImportOptions {
  // MediaPipe formats only (their files do not say which hand): the hand the
  // landmarks depict; absent: the format's documented default.
  std::optional<Hand> hand;
  // mediapipe-asl only: image height / width, to undo MediaPipe's per-axis
  // normalisation; absent: the documented default.
  std::optional<double> aspect;
  // mediapipe-asl only: z's factor (MediaPipe's relative depth against x);
  // absent: 1.
  std::optional<double> depth_scale;
};

// Opens `in` as `format`. Throws InputError for a missing or unreadable input
// or a bad header, std::invalid_argument for an option the format does not take.
std::unique_ptr<ImportSource> open_import_source(ImportFormat format, const std::filesystem::path& in,
                                                 const ImportOptions& options);

// `source` with `transform` applied to every row's frame, and `note` appended
// to its metadata's source text ("; " + note), e.g. orientations derived from
// positions (handloco import --derive-orientations).
std::unique_ptr<ImportSource> with_frame_transform(std::unique_ptr<ImportSource> source,
                                                   std::function<void(HandFrame&)> transform, const std::string& note);

struct ImportSummary {
  std::int64_t rows = 0;
  std::map<std::string, std::int64_t> rows_per_label;  // "" for unlabeled rows
  CaptureMetadata metadata;
};

// Streams every row of `source` into the capture file `out` (written as
// `out.partial`, renamed on success; its directory is created if missing). On any error the .partial is removed and
// `out` is left as it was; an input without rows is an error (`input_name`: no
// data rows).
ImportSummary import_capture(ImportSource& source, const std::filesystem::path& out, const std::string& input_name);

}  // namespace handloco
