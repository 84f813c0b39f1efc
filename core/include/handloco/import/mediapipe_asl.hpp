#pragma once
// Importer for the graudt ASL alphabet landmarks (asl_landmarks_all.csv in
// ../shared/data/hands/mediapipe_asl_graudt): MediaPipe 21 landmarks with
// relative depth, one signer, letters A-Z. A header row
//   label,file,x0,y0,z0,...,x20,y20,z20          (65 fields)
// then one row per sample: x, y normalised to the image width and height
// (0..1, y down), z MediaPipe's relative depth (larger = farther from the
// camera) on about the x scale.
//
// Each row becomes one frame (docs/importers.md has the reasons and the
// measurements behind the defaults):
//   - the letter's class by the fixed rule of ../shared/README.md
//     (asl_letter_class);
//   - OpenXR axes: X = x, Y = -y * aspect, Z = -z * depth_scale. (x, y down,
//     z away) is already right-handed, so this is a rotation plus the aspect
//     correction that gives y the x scale again: no mirror;
//   - hand: `left` by default. The collecting script does not mirror the
//     camera image, and the landmark geometry is that of a left hand (curled
//     fingertips lie on the palm side of a left hand; tested on the fist
//     letters). Whether the signer used the left hand or the camera mirrored
//     is not recorded and does not matter: `hand` must describe the joints'
//     geometry, for the features' mirror step;
//   - aspect = image height / width, default 9/16 (the set was recorded with
//     OpenCV on a Mac, whose default capture is 1280 x 720; a palm-rigidity
//     fit over the set also points at 0.55-0.65);
//   - depth_scale, default 1 (z as MediaPipe gives it). The set's bones are
//     most nearly constant in length at about 1.5 (scripts/asl-depth-scale):
//     its depth is compressed against x; the shipped models were chosen on
//     depth scale 1 and train on compressed synthetic depth instead;
//   - the nominal scale of mediapipe_import_frame();
//   - t_ns = row index x 33,333,333 (a nominal 30 Hz; independent samples);
//     the `file` field is not kept (row k of the capture is data row k here).

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "handloco/import/import_source.hpp"
#include "handloco/io/text_line_reader.hpp"
#include "handloco/hand/layouts.hpp"

namespace handloco {

// ../shared/README.md: fist A M N S T; pointing D Z; excluded (ambiguous)
// E G L Q X; unknown every other letter. nullopt for anything but one
// upper-case letter A-Z.
std::optional<std::string_view> asl_letter_class(std::string_view letter);

inline constexpr double kAslDefaultAspect = 720.0 / 1280.0;
inline constexpr double kAslDefaultDepthScale = 1.0;

class MediaPipeAslSource : public ImportSource {
 public:
  static constexpr std::size_t kFields = 2 + 3 * kMediaPipeLandmarkCount;  // 65
  static constexpr std::int64_t kFramePeriodNs = 33'333'333;

  // Throws InputError for a missing file or a wrong header, std::invalid_argument
  // for an aspect or depth scale that is not a positive finite number.
  MediaPipeAslSource(const std::filesystem::path& path, Hand hand = Hand::Left, double aspect = kAslDefaultAspect,
                     double depth_scale = kAslDefaultDepthScale);
  MediaPipeAslSource(std::istream& in, std::string display_name, Hand hand = Hand::Left,
                     double aspect = kAslDefaultAspect, double depth_scale = kAslDefaultDepthScale);

  const CaptureMetadata& metadata() const override { return metadata_; }
  bool next(CaptureRow& row) override;

 private:
  void init();

  TextLineReader lines_;
  Hand hand_;
  double aspect_;
  double depth_scale_;
  CaptureMetadata metadata_;
  std::array<std::string_view, kFields> cells_{};
  std::int64_t rows_ = 0;
};

}  // namespace handloco
