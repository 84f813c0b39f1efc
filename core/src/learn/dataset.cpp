#include "handloco/learn/dataset.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/feature_sets.hpp"
#include "handloco/pipe/interlock.hpp"
#include "handloco/io/input_error.hpp"

namespace handloco {

namespace {

constexpr std::size_t kStatusCount = 4;
static_assert(static_cast<std::size_t>(FeatureStatus::NonFinite) + 1 == kStatusCount,
              "DatasetFileStats::unusable has one slot per FeatureStatus");

std::string class_list(const std::vector<std::string>& classes) {
  std::string s;
  for (const std::string& c : classes) s += (s.empty() ? "" : ", ") + c;
  return s;
}

// Feature sets usable on positions-only data, for the error message.
std::string position_only_sets() {
  std::string s;
  for (const auto& info : kFeatureSets) {
    if (!info.needs_orientations) s += (s.empty() ? "" : ", ") + std::string(info.name);
  }
  return s.empty() ? "none in this build" : s;
}

bool any_orientation_valid(const HandFrame& frame) {
  return std::any_of(frame.joints.begin(), frame.joints.end(),
                     [](const JointPose& j) { return j.orientation_valid(); });
}

}  // namespace

std::int64_t DatasetFileStats::frames() const {
  std::int64_t n = 0;
  for (std::int64_t c : frames_per_class) n += c;
  return n;
}

std::int64_t DatasetFileStats::unusable_total() const {
  std::int64_t n = 0;
  for (std::int64_t c : unusable) n += c;
  return n;
}

std::vector<std::int64_t> LabelledDataset::frames_per_class() const {
  std::vector<std::int64_t> counts(classes.size(), 0);
  for (int label : labels) ++counts[static_cast<std::size_t>(label)];
  return counts;
}

std::int64_t LabelledDataset::excluded() const {
  std::int64_t n = 0;
  for (const auto& f : files) n += f.excluded;
  return n;
}

std::int64_t LabelledDataset::unlabelled() const {
  std::int64_t n = 0;
  for (const auto& f : files) n += f.unlabelled;
  return n;
}

std::int64_t LabelledDataset::unusable() const {
  std::int64_t n = 0;
  for (const auto& f : files) n += f.unusable_total();
  return n;
}

std::array<std::int64_t, 4> LabelledDataset::unusable_by_status() const {
  std::array<std::int64_t, 4> total{};
  for (const auto& f : files) {
    for (std::size_t s = 0; s < kStatusCount; ++s) total[s] += f.unusable[s];
  }
  return total;
}

namespace {

nlohmann::json per_class_json(const std::vector<std::string>& classes, const std::vector<std::int64_t>& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t c = 0; c < classes.size(); ++c) j[classes[c]] = counts[c];
  return j;
}

nlohmann::json unusable_json(const std::array<std::int64_t, 4>& by_status) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t s = 1; s < kStatusCount; ++s) {
    j[std::string(feature_status_name(static_cast<FeatureStatus>(s)))] = by_status[s];
  }
  return j;
}

}  // namespace

nlohmann::json LabelledDataset::summary() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : files) {
    nlohmann::json entry = {{"file", f.file},
                            {"rows", f.rows},
                            {"frames", per_class_json(classes, f.frames_per_class)},
                            {"excluded", f.excluded},
                            {"unlabelled", f.unlabelled},
                            {"unusable", f.unusable_total()}};
    // Only salvaged files say so: a model's metadata is otherwise unchanged.
    if (f.dropped_cut_short > 0) entry["dropped_cut_short"] = f.dropped_cut_short;
    list.push_back(std::move(entry));
  }
  return {{"files", list},
          {"frames", per_class_json(classes, frames_per_class())},
          {"excluded", excluded()},
          {"unlabelled", unlabelled()},
          {"unusable", unusable_json(unusable_by_status())}};
}

LabelledDataset load_labelled_dataset(std::span<const std::filesystem::path> files, std::string_view feature_set,
                                      const std::vector<std::string>& classes, bool salvage) {
  const FeatureExtractor extractor(feature_set);  // throws std::invalid_argument for an unknown set
  if (classes.empty()) throw std::invalid_argument("load_labelled_dataset: no classes");
  if (std::set<std::string>(classes.begin(), classes.end()).size() != classes.size()) {
    throw std::invalid_argument("load_labelled_dataset: duplicate class names in " + class_list(classes));
  }
  LabelledDataset data;
  data.feature_set = std::string(extractor.name());
  data.classes = classes;
  const std::size_t width = extractor.width();
  std::vector<float> values;  // column after column; becomes `features` at the end
  std::vector<float> scratch(width);

  for (const std::filesystem::path& path : files) {
    CaptureReader reader(path);
    reader.set_salvage(salvage);
    DatasetFileStats stats;
    stats.file = path.string();
    stats.frames_per_class.assign(classes.size(), 0);
    bool saw_active = false, saw_orientation = false;
    CaptureRow row;
    while (reader.next(row)) {
      ++stats.rows;
      if (row.frame.active) {
        saw_active = true;
        saw_orientation = saw_orientation || any_orientation_valid(row.frame);
      }
      if (row.label.empty()) {
        ++stats.unlabelled;
        continue;
      }
      if (row.label == kExcludedRowLabel) {
        ++stats.excluded;
        continue;
      }
      const auto it = std::find(classes.begin(), classes.end(), row.label);
      if (it == classes.end()) {
        throw InputError(stats.file, reader.line(),
                         "label '" + row.label + "' is neither one of the classes (" + class_list(classes) +
                             ") nor 'excluded'");
      }
      const FeatureStatus status = extractor.extract(row.frame, scratch.data());
      if (status != FeatureStatus::Ok) {
        ++stats.unusable[static_cast<std::size_t>(status)];
        continue;
      }
      const auto label = static_cast<int>(it - classes.begin());
      ++stats.frames_per_class[static_cast<std::size_t>(label)];
      data.labels.push_back(label);
      values.insert(values.end(), scratch.begin(), scratch.end());
      data.finger_flexion.push_back(long_finger_flexion(row.frame));
    }
    if (extractor.info().needs_orientations && saw_active && !saw_orientation) {
      throw InputError(stats.file, 0,
                       "positions only (no joint orientation on any row), but feature set '" + data.feature_set +
                           "' needs orientations; use a model of a feature set that does not (" +
                           position_only_sets() + ")");
    }
    stats.dropped_cut_short = reader.dropped_rows();
    data.files.push_back(std::move(stats));
  }
  data.features = Eigen::Map<const Eigen::MatrixXf>(values.data(), static_cast<Eigen::Index>(width),
                                                    static_cast<Eigen::Index>(data.labels.size()));
  return data;
}

std::string describe(const LabelledDataset& data) {
  const std::vector<std::int64_t> counts = data.frames_per_class();
  std::string s = std::to_string(data.frames()) + " frames (";
  for (std::size_t c = 0; c < data.classes.size(); ++c) {
    s += (c ? ", " : "") + data.classes[c] + " " + std::to_string(counts[c]);
  }
  s += "); skipped: " + std::to_string(data.excluded()) + " excluded, " + std::to_string(data.unlabelled()) +
       " unlabelled, " + std::to_string(data.unusable()) + " unusable";
  if (data.unusable() > 0) {
    const auto by_status = data.unusable_by_status();
    std::string reasons;
    for (std::size_t st = 1; st < kStatusCount; ++st) {
      if (by_status[st] == 0) continue;
      std::string name(feature_status_name(static_cast<FeatureStatus>(st)));
      std::replace(name.begin(), name.end(), '_', ' ');
      reasons += (reasons.empty() ? "" : ", ") + name + " " + std::to_string(by_status[st]);
    }
    s += " (" + reasons + ")";
  }
  std::int64_t cut = 0;
  for (const DatasetFileStats& f : data.files) cut += f.dropped_cut_short;
  if (cut > 0) s += "; salvage dropped " + std::to_string(cut) + " cut-short last line(s)";
  return s;
}

}  // namespace handloco
