#pragma once
// A trained gesture classifier and its file format (docs/model-format.md).
//
// The file is JSON:
//   {"format": "handloco-model/1",
//    "feature_set": "paper168",                    // a name from feature_sets.hpp
//    "classes": ["fist", "pointing", "unknown"],    // output order, unique, non-empty
//    "normalization": {"mean": [width numbers], "std": [width numbers, all > 0]},
//    "layers": [{"in": 168, "out": 128, "activation": "relu",   // linear | relu | softmax
//                "weights": [out rows of in numbers], "bias": [out numbers]}, ...],
//    "metadata": {...}}                             // optional, any object: data, recipe, metrics
// The first layer's "in" is the feature set's width; each layer's "in" is the
// previous one's "out"; the last "out" is the number of classes; softmax only
// on the last layer. Every number must be finite as a float32.
// Loading checks all of it and reports `file: json.location: what` (InputError);
// saving is deterministic (same model -> same bytes) and atomic.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/pipe/mlp.hpp"

namespace handloco {

inline constexpr std::string_view kModelFormat = "handloco-model/1";

struct GestureModel {
  // Throws std::invalid_argument unless mean and stddev are input_size() long,
  // every stddev > 0, and there is one class name per output. (Whether
  // feature_set is a known name of the right width is the file's concern:
  // model_to_json and parse_model check it.) A null metadata becomes {}.
  GestureModel(std::string feature_set, Eigen::VectorXf mean, Eigen::VectorXf stddev,
               std::vector<std::string> classes, Mlp mlp, nlohmann::json metadata = nlohmann::json::object());

  std::string feature_set;
  Eigen::VectorXf mean;
  Eigen::VectorXf stddev;
  std::vector<std::string> classes;  // names of the outputs, in order
  Mlp mlp;
  nlohmann::json metadata;  // always an object

  // features[input_size()] -> probabilities[classes.size()]: normalises
  // (x - mean) / stddev into preallocated scratch, then mlp.forward(). No heap
  // allocation. Like Mlp, one object must not predict from two threads at once.
  void predict(const float* features, float* probabilities) const;

  std::size_t input_size() const { return mlp.input_size(); }
  int class_index(std::string_view name) const;  // -1 if absent

 private:
  mutable Eigen::VectorXf normalized_;
};

// Reads and validates a model file. Throws InputError naming the file (and the
// line for JSON syntax errors, the JSON location for everything else).
GestureModel load_model(const std::filesystem::path& path);

// Validates an already-parsed document; source_name is used in the messages.
GestureModel parse_model(const nlohmann::json& document, const std::string& source_name);

// The document for a model. Throws std::invalid_argument for a model that
// load_model would reject (unknown feature set or wrong width, a non-finite
// number such as a diverged weight, duplicate or empty class names).
// (nlohmann::json keeps keys sorted; save_model writes the documented order.)
nlohmann::json model_to_json(const GestureModel& model);

// Writes the model to <path>.tmp, then renames it onto path (atomic_file.hpp),
// so path holds either what it held before or the complete new model, never
// half of one. Keys in the documented order, each array of numbers on one line
// (a weight row per line); same model -> same bytes.
// Throws std::invalid_argument as model_to_json (nothing is written), InputError
// naming the file if it cannot be written.
void save_model(const GestureModel& model, const std::filesystem::path& path);

}  // namespace handloco
