#pragma once
// A labelled data set for training and evaluation: capture CSV v1 files
// (capture_reader.hpp) turned into one feature vector per labelled frame.
//
// Per row: `excluded` and unlabelled rows are counted and skipped; a label that
// is not one of the classes is an InputError (file:line); a frame whose
// features are not Ok (hand inactive, a needed joint invalid, non-finite) is
// counted by reason and skipped, never used. A file that carries positions
// only (no joint has an orientation valid bit on any active row) cannot feed
// a feature set that needs orientations: InputError naming the file.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/pipe/features.hpp"
#include "handloco/pipe/interlock.hpp"

namespace handloco {

// The label of ambiguous rows, which training and evaluation skip.
inline constexpr std::string_view kExcludedRowLabel = "excluded";

// The classes `handloco train` makes by default, in output order.
inline const std::vector<std::string>& default_gesture_classes() {
  static const std::vector<std::string> classes{"fist", "pointing", "unknown"};
  return classes;
}

// What one file contributed.
struct DatasetFileStats {
  std::string file;
  std::int64_t rows = 0;
  std::vector<std::int64_t> frames_per_class;  // used frames, in class order
  std::int64_t excluded = 0;
  std::int64_t unlabelled = 0;
  // With salvage: the cut-short last line dropped (0 or 1; capture_reader.hpp).
  std::int64_t dropped_cut_short = 0;
  // Labelled rows whose features were not Ok, by FeatureStatus (index 0, Ok, stays 0).
  std::array<std::int64_t, 4> unusable{};

  std::int64_t frames() const;
  std::int64_t unusable_total() const;
};

struct LabelledDataset {
  std::string feature_set;
  std::vector<std::string> classes;
  Eigen::MatrixXf features;  // feature width x frames, one column per used frame
  std::vector<int> labels;   // a class index per column
  // Per column, what the interlock sees of the frame beside what the MLP sees
  // (interlock.hpp's long_finger_flexion, from the joints' positions); nullopt
  // where it cannot be read.
  std::vector<std::optional<FingerFlexion>> finger_flexion;
  std::vector<DatasetFileStats> files;

  std::size_t frames() const { return labels.size(); }
  std::vector<std::int64_t> frames_per_class() const;
  std::int64_t excluded() const;
  std::int64_t unlabelled() const;
  std::int64_t unusable() const;
  std::array<std::int64_t, 4> unusable_by_status() const;

  // {"files": [{"file", "rows", "frames": {class: n}, "excluded", "unlabelled", "unusable"}],
  //  "frames": {class: n}, "excluded", "unlabelled", "unusable": {"hand_inactive": n, ...}}
  nlohmann::json summary() const;
};

// Reads every file in order. Throws InputError for a bad file or row (with
// file:line), a label outside `classes` and "excluded", or a positions-only
// file under a feature set that needs orientations; std::invalid_argument for
// an unknown feature set or an empty or duplicated class list. An empty result
// is not an error here: callers decide. A file whose last line was cut short
// is an error unless `salvage` (then its complete rows are used and the cut
// line is counted in DatasetFileStats::dropped_cut_short).
LabelledDataset load_labelled_dataset(std::span<const std::filesystem::path> files, std::string_view feature_set,
                                      const std::vector<std::string>& classes, bool salvage = false);

// A line for people: "1234 frames (fist 400, pointing 380, unknown 454); skipped:
// 12 excluded, 3 unlabelled, 2 unusable (missing joints 2)".
std::string describe(const LabelledDataset& data);

}  // namespace handloco
