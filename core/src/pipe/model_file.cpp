#include "handloco/pipe/model_file.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "handloco/io/atomic_file.hpp"
#include "handloco/pipe/feature_sets.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/io/json_document.hpp"

namespace handloco {

using nlohmann::json;

// ---------------------------------------------------------------- GestureModel

GestureModel::GestureModel(std::string feature_set_name, Eigen::VectorXf mean_values,
                           Eigen::VectorXf stddev_values, std::vector<std::string> class_names, Mlp network,
                           nlohmann::json meta)
    : feature_set(std::move(feature_set_name)),
      mean(std::move(mean_values)),
      stddev(std::move(stddev_values)),
      classes(std::move(class_names)),
      mlp(std::move(network)),
      metadata(std::move(meta)) {
  const auto width = static_cast<Eigen::Index>(mlp.input_size());
  if (mean.size() != width || stddev.size() != width) {
    throw std::invalid_argument("GestureModel: mean has " + std::to_string(mean.size()) +
                                " values and stddev " + std::to_string(stddev.size()) +
                                ", the network takes " + std::to_string(width));
  }
  if (!(stddev.array() > 0.0f).all()) {
    throw std::invalid_argument("GestureModel: every stddev must be > 0");
  }
  if (classes.size() != mlp.output_size()) {
    throw std::invalid_argument("GestureModel: " + std::to_string(classes.size()) + " class names for " +
                                std::to_string(mlp.output_size()) + " outputs");
  }
  if (metadata.is_null()) metadata = json::object();
  if (!metadata.is_object()) throw std::invalid_argument("GestureModel: metadata must be a JSON object");
  normalized_.setZero(width);
}

void GestureModel::predict(const float* features, float* probabilities) const {
  // The fields are public (for training and inspection); changing a size after
  // construction breaks this, and only a debug build notices.
  assert(mean.size() == normalized_.size() && stddev.size() == normalized_.size());
  Eigen::Map<const Eigen::VectorXf> x(features, normalized_.size());
  normalized_.array() = (x.array() - mean.array()) / stddev.array();
  mlp.forward(normalized_.data(), probabilities);
}

int GestureModel::class_index(std::string_view name) const {
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (classes[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// ---------------------------------------------------------------- reading

namespace {

// Validation of one document: every failure names the source and the JSON
// location (`layers[1].weights`), with line 0 because nlohmann keeps no
// positions once parsed.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(source_, 0, where.empty() ? what : where + ": " + what);
  }

  static std::string member_path(const std::string& where, std::string_view key) {
    return where.empty() ? std::string(key) : where + "." + std::string(key);
  }
  static std::string index_path(const std::string& where, std::size_t i) {
    return where + "[" + std::to_string(i) + "]";
  }

  void expect_type(const json& j, const std::string& where, bool ok, const char* expected) const {
    if (!ok) fail(where, std::string("must be ") + expected + ", got " + j.type_name());
  }

  const json& member(const json& object, std::string_view key, const std::string& where) const {
    auto it = object.find(key);
    if (it == object.end()) fail(member_path(where, key), "missing");
    return *it;
  }

  // A strict key set catches typos ("activaton") that would otherwise be ignored.
  void only_keys(const json& object, const std::string& where,
                 std::initializer_list<std::string_view> allowed) const {
    for (const auto& item : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
        fail(member_path(where, item.key()), "unknown key");
      }
    }
  }

  const std::string& string(const json& j, const std::string& where) const {
    expect_type(j, where, j.is_string(), "a string");
    return j.get_ref<const std::string&>();
  }

  // in/out: the cap keeps Eigen::Index arithmetic far from overflow.
  Eigen::Index positive_int(const json& j, const std::string& where) const {
    constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
    // Parsed text gives unsigned numbers, a document built in memory signed ones.
    if (j.is_number_unsigned()) {
      const std::uint64_t value = j.get<std::uint64_t>();
      if (value >= 1 && value <= static_cast<std::uint64_t>(kMax)) return static_cast<Eigen::Index>(value);
    } else if (j.is_number_integer()) {
      const std::int64_t value = j.get<std::int64_t>();
      if (value >= 1 && value <= kMax) return static_cast<Eigen::Index>(value);
    }
    fail(where, "must be a positive integer, got " + j.dump());
  }

  float number(const json& j, const std::string& where) const {
    expect_type(j, where, j.is_number(), "a number");
    const double value = j.get<double>();
    // Checked before the cast: converting an out-of-range double to float is UB.
    if (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max()) {
      fail(where, j.dump() + " is not a finite float32 value");
    }
    return static_cast<float>(value);
  }

  Eigen::VectorXf numbers(const json& j, const std::string& where, Eigen::Index expected,
                          const std::string& expected_why) const {
    expect_type(j, where, j.is_array(), "an array of numbers");
    if (static_cast<Eigen::Index>(j.size()) != expected) {
      fail(where, "has " + std::to_string(j.size()) + " values, expected " + std::to_string(expected) +
                      expected_why);
    }
    Eigen::VectorXf values(expected);
    for (Eigen::Index i = 0; i < expected; ++i) {
      values[i] = number(j[static_cast<std::size_t>(i)], index_path(where, static_cast<std::size_t>(i)));
    }
    return values;
  }

 private:
  std::string source_;
};

std::string known_feature_sets() {
  std::string names;
  for (const auto& info : kFeatureSets) names += (names.empty() ? "" : ", ") + std::string(info.name);
  return names;
}

std::vector<std::string> read_classes(const Reader& r, const json& j) {
  const std::string where = "classes";
  r.expect_type(j, where, j.is_array(), "an array of names");
  if (j.empty()) r.fail(where, "must name at least one class");
  std::vector<std::string> classes;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string at = Reader::index_path(where, i);
    const std::string& name = r.string(j[i], at);
    if (name.empty()) r.fail(at, "empty class name");
    if (std::find(classes.begin(), classes.end(), name) != classes.end()) {
      r.fail(at, "duplicate class name \"" + name + "\"");
    }
    classes.push_back(name);
  }
  return classes;
}

Activation read_activation(const Reader& r, const json& j, const std::string& where) {
  const std::string& name = r.string(j, where);
  const std::optional<Activation> activation = parse_activation(name);
  if (!activation) r.fail(where, "unknown activation \"" + name + "\"; expected linear, relu or softmax");
  return *activation;
}

// Shapes are checked against "in"/"out" before anything is allocated, so a
// file claiming a 2^30-wide layer fails on its row count, not on memory.
DenseLayer read_layer(const Reader& r, const json& j, const std::string& where, Eigen::Index expected_in,
                      const std::string& expected_in_why, bool last) {
  r.expect_type(j, where, j.is_object(), "an object");
  r.only_keys(j, where, {"in", "out", "activation", "weights", "bias"});
  const Eigen::Index in = r.positive_int(r.member(j, "in", where), Reader::member_path(where, "in"));
  if (in != expected_in) {
    r.fail(Reader::member_path(where, "in"),
           std::to_string(in) + " does not match " + expected_in_why + " " + std::to_string(expected_in));
  }
  const Eigen::Index out = r.positive_int(r.member(j, "out", where), Reader::member_path(where, "out"));

  DenseLayer layer;
  const std::string activation_at = Reader::member_path(where, "activation");
  layer.activation = read_activation(r, r.member(j, "activation", where), activation_at);
  if (layer.activation == Activation::Softmax && !last) {
    r.fail(activation_at, "softmax is only allowed on the last layer");
  }

  const std::string weights_at = Reader::member_path(where, "weights");
  const json& weights = r.member(j, "weights", where);
  r.expect_type(weights, weights_at, weights.is_array(), "an array of rows");
  if (static_cast<Eigen::Index>(weights.size()) != out) {
    r.fail(weights_at,
           "has " + std::to_string(weights.size()) + " rows, expected " + std::to_string(out) + " (\"out\")");
  }
  for (std::size_t row = 0; row < weights.size(); ++row) {
    const json& values = weights[row];
    if (!values.is_array()) r.fail(weights_at, "row " + std::to_string(row) + " is not an array");
    if (static_cast<Eigen::Index>(values.size()) != in) {
      r.fail(weights_at, "row " + std::to_string(row) + " has " + std::to_string(values.size()) +
                             " values, expected " + std::to_string(in));
    }
  }
  layer.weights.resize(out, in);
  for (Eigen::Index row = 0; row < out; ++row) {
    const json& values = weights[static_cast<std::size_t>(row)];
    const std::string row_at = Reader::index_path(weights_at, static_cast<std::size_t>(row));
    for (Eigen::Index col = 0; col < in; ++col) {
      layer.weights(row, col) = r.number(values[static_cast<std::size_t>(col)],
                                         Reader::index_path(row_at, static_cast<std::size_t>(col)));
    }
  }
  layer.bias = r.numbers(r.member(j, "bias", where), Reader::member_path(where, "bias"), out, " (\"out\")");
  return layer;
}

}  // namespace

GestureModel parse_model(const json& document, const std::string& source_name) {
  const Reader r(source_name);
  r.expect_type(document, "", document.is_object(), "a JSON object at the top level");
  // The version first: a newer file should say so, not fail on some renamed field.
  {
    auto it = document.find("format");
    if (it == document.end()) r.fail("format", "missing; expected \"" + std::string(kModelFormat) + "\"");
    const std::string& format = r.string(*it, "format");
    if (format != kModelFormat) {
      r.fail("format",
             "unsupported \"" + format + "\"; this build reads \"" + std::string(kModelFormat) + "\"");
    }
  }
  r.only_keys(document, "", {"format", "feature_set", "classes", "normalization", "layers", "metadata"});

  const std::string& feature_set = r.string(r.member(document, "feature_set", ""), "feature_set");
  const FeatureSetInfo* info = find_feature_set(feature_set);
  if (info == nullptr) {
    r.fail("feature_set", "unknown feature set \"" + feature_set + "\"; known: " + known_feature_sets());
  }
  const auto width = static_cast<Eigen::Index>(info->width);
  const std::string width_why = " (the width of feature set \"" + feature_set + "\")";

  std::vector<std::string> classes = read_classes(r, r.member(document, "classes", ""));

  const json& normalization = r.member(document, "normalization", "");
  r.expect_type(normalization, "normalization", normalization.is_object(), "an object");
  r.only_keys(normalization, "normalization", {"mean", "std"});
  Eigen::VectorXf mean =
      r.numbers(r.member(normalization, "mean", "normalization"), "normalization.mean", width, width_why);
  Eigen::VectorXf stddev =
      r.numbers(r.member(normalization, "std", "normalization"), "normalization.std", width, width_why);
  for (Eigen::Index i = 0; i < stddev.size(); ++i) {
    if (!(stddev[i] > 0.0f)) {
      r.fail(Reader::index_path("normalization.std", static_cast<std::size_t>(i)),
             "must be > 0, got " + normalization["std"][static_cast<std::size_t>(i)].dump());
    }
  }

  const json& layers_json = r.member(document, "layers", "");
  r.expect_type(layers_json, "layers", layers_json.is_array(), "an array of layers");
  if (layers_json.empty()) r.fail("layers", "must hold at least one layer");
  std::vector<DenseLayer> layers;
  for (std::size_t i = 0; i < layers_json.size(); ++i) {
    const std::string at = Reader::index_path("layers", i);
    const bool first = i == 0;
    const Eigen::Index expected_in = first ? width : layers.back().out();
    const std::string why = first ? "the width of feature set \"" + feature_set + "\""
                                  : Reader::index_path("layers", i - 1) + ".out";
    layers.push_back(read_layer(r, layers_json[i], at, expected_in, why, i + 1 == layers_json.size()));
  }
  if (static_cast<std::size_t>(layers.back().out()) != classes.size()) {
    r.fail(Reader::index_path("layers", layers.size() - 1) + ".out",
           std::to_string(layers.back().out()) + " does not match the " + std::to_string(classes.size()) +
               " classes");
  }

  json metadata = json::object();
  if (auto it = document.find("metadata"); it != document.end()) {
    r.expect_type(*it, "metadata", it->is_object(), "an object");
    metadata = *it;
  }

  // Everything the constructors check has been checked above with better
  // messages; this catch is only a backstop.
  try {
    return GestureModel(feature_set, std::move(mean), std::move(stddev), std::move(classes),
                        Mlp(std::move(layers)), std::move(metadata));
  } catch (const std::invalid_argument& e) {
    r.fail("", e.what());
  }
}

GestureModel load_model(const std::filesystem::path& path) {
  const JsonDocument document = read_json_document(path, "model");
  return parse_model(document.json, path.string());
}

// ---------------------------------------------------------------- writing

namespace {

void require_finite(const Eigen::Ref<const Eigen::MatrixXf>& values, const std::string& what) {
  if (!values.allFinite()) throw std::invalid_argument("model_to_json: " + what + " has a non-finite value");
}

// What parse_model would reject, reported before anything is written.
void check_savable(const GestureModel& model) {
  const FeatureSetInfo* info = find_feature_set(model.feature_set);
  if (info == nullptr)
    throw std::invalid_argument("model_to_json: unknown feature set \"" + model.feature_set + "\"");
  const auto width = static_cast<Eigen::Index>(info->width);
  if (model.input_size() != info->width || model.mean.size() != width || model.stddev.size() != width) {
    throw std::invalid_argument("model_to_json: feature set \"" + model.feature_set + "\" is " +
                                std::to_string(info->width) + " wide, the model takes " +
                                std::to_string(model.input_size()));
  }
  require_finite(model.mean, "normalization mean");
  require_finite(model.stddev, "normalization std");
  if (!(model.stddev.array() > 0.0f).all()) throw std::invalid_argument("model_to_json: a std is not > 0");
  if (model.classes.size() != model.mlp.output_size()) {
    throw std::invalid_argument("model_to_json: class count does not match the network's outputs");
  }
  std::set<std::string> seen;
  for (const std::string& name : model.classes) {
    if (name.empty() || !seen.insert(name).second) {
      throw std::invalid_argument("model_to_json: class names must be non-empty and unique");
    }
  }
  for (std::size_t i = 0; i < model.mlp.layers().size(); ++i) {
    const DenseLayer& layer = model.mlp.layers()[i];
    require_finite(layer.weights, "layers[" + std::to_string(i) + "].weights");
    require_finite(layer.bias, "layers[" + std::to_string(i) + "].bias");
  }
  if (!model.metadata.is_object()) throw std::invalid_argument("model_to_json: metadata must be an object");
}

// float -> double is exact, and nlohmann prints doubles so that they parse
// back to the same double, hence to the same float.
template <class Json>
Json numbers_json(const Eigen::Ref<const Eigen::RowVectorXf>& values) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) array.push_back(static_cast<double>(values[i]));
  return array;
}

// Built once for both key orders: nlohmann::json (sorted keys) for callers,
// ordered_json (the documented order) for the file.
template <class Json>
Json build_document(const GestureModel& model) {
  check_savable(model);
  Json doc = Json::object();
  doc["format"] = std::string(kModelFormat);
  doc["feature_set"] = model.feature_set;
  doc["classes"] = model.classes;
  Json normalization = Json::object();
  normalization["mean"] = numbers_json<Json>(model.mean.transpose());
  normalization["std"] = numbers_json<Json>(model.stddev.transpose());
  doc["normalization"] = std::move(normalization);
  Json layers = Json::array();
  for (const DenseLayer& layer : model.mlp.layers()) {
    Json entry = Json::object();
    entry["in"] = static_cast<std::int64_t>(layer.in());
    entry["out"] = static_cast<std::int64_t>(layer.out());
    entry["activation"] = std::string(activation_name(layer.activation));
    Json rows = Json::array();
    for (Eigen::Index row = 0; row < layer.out(); ++row)
      rows.push_back(numbers_json<Json>(layer.weights.row(row)));
    entry["weights"] = std::move(rows);
    entry["bias"] = numbers_json<Json>(layer.bias.transpose());
    layers.push_back(std::move(entry));
  }
  doc["layers"] = std::move(layers);
  doc["metadata"] = Json(model.metadata);
  return doc;
}

// Indented like dump(2), except that an array holding no arrays or objects
// goes on one line: a weight row per line instead of one number per line.
void write_pretty(std::string& out, const nlohmann::ordered_json& j, int depth) {
  const auto indent = [&out](int d) { out.append(static_cast<std::size_t>(2 * d), ' '); };
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (const auto& item : j.items()) {
      indent(depth + 1);
      out += nlohmann::ordered_json(item.key()).dump() + ": ";
      write_pretty(out, item.value(), depth + 1);
      out += ++i < j.size() ? ",\n" : "\n";
    }
    indent(depth);
    out += "}";
  } else if (j.is_array() &&
             std::any_of(j.begin(), j.end(), [](const auto& e) { return e.is_structured(); })) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      indent(depth + 1);
      write_pretty(out, j[i], depth + 1);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    indent(depth);
    out += "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

json model_to_json(const GestureModel& model) { return build_document<json>(model); }

void save_model(const GestureModel& model, const std::filesystem::path& path) {
  std::string text;
  write_pretty(text, build_document<nlohmann::ordered_json>(model), 0);
  text += "\n";

  // <path>.tmp, then rename: a failure leaves the old file (or none), never half a model.
  write_file_atomically(path, text);
}

}  // namespace handloco
