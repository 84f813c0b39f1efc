// The model file: round trip, determinism, atomic save, and one test per
// validation error (each message must name the file and the JSON location).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "handloco/io/input_error.hpp"
#include "handloco/pipe/model_file.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// A fresh directory per test, removed afterwards.
class ModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::output_dir(); }
  fs::path file(const std::string& name) const { return dir_ / name; }

  fs::path dir_;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// paper168 -> 16 (ReLU) -> 3 (softmax), random but fixed.
GestureModel make_model(unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  auto fill = [&](auto& m, float scale) {
    for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = scale * normal(rng);
  };
  DenseLayer hidden{Eigen::MatrixXf(16, 168), Eigen::VectorXf(16), Activation::ReLU};
  DenseLayer output{Eigen::MatrixXf(3, 16), Eigen::VectorXf(3), Activation::Softmax};
  fill(hidden.weights, 0.1f);
  fill(hidden.bias, 0.1f);
  fill(output.weights, 0.3f);
  fill(output.bias, 0.1f);
  Eigen::VectorXf mean(168);
  fill(mean, 0.5f);
  Eigen::VectorXf stddev(168);
  fill(stddev, 0.3f);
  stddev = stddev.cwiseAbs().array() + 0.1f;
  json metadata = {{"recipe", {{"epochs", 40}, {"learning_rate", 0.001}}},
                   {"metrics", {{"accuracy", 0.97}, {"confusion", {{50, 1, 0}, {2, 47, 1}, {0, 0, 49}}}}},
                   {"training_data", {"shared/captures/a.csv", "shared/captures/b.csv"}}};
  return GestureModel("paper168", mean, stddev, {"fist", "pointing", "unknown"},
                      Mlp({std::move(hidden), std::move(output)}), metadata);
}

Eigen::MatrixXf random_features(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Eigen::MatrixXf m(168, frames);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = normal(rng);
  return m;
}

// ---------------------------------------------------------------- round trip

TEST_F(ModelFileTest, RoundTripGivesIdenticalModelAndPredictions) {
  const GestureModel original = make_model();
  const fs::path path = file("model.json");
  save_model(original, path);
  const GestureModel loaded = load_model(path);

  EXPECT_EQ(loaded.feature_set, "paper168");
  EXPECT_EQ(loaded.classes, original.classes);
  EXPECT_EQ(loaded.mean, original.mean);  // exact: floats are written so they round-trip
  EXPECT_EQ(loaded.stddev, original.stddev);
  EXPECT_EQ(loaded.metadata, original.metadata);
  ASSERT_EQ(loaded.mlp.layers().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(loaded.mlp.layers()[i].weights, original.mlp.layers()[i].weights);
    EXPECT_EQ(loaded.mlp.layers()[i].bias, original.mlp.layers()[i].bias);
    EXPECT_EQ(loaded.mlp.layers()[i].activation, original.mlp.layers()[i].activation);
  }

  const Eigen::MatrixXf features = random_features(20, 3);
  for (Eigen::Index n = 0; n < features.cols(); ++n) {
    float a[3] = {};
    float b[3] = {};
    original.predict(features.col(n).data(), a);
    loaded.predict(features.col(n).data(), b);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]) << "frame " << n;
  }
}

TEST_F(ModelFileTest, ResavingALoadedModelIsByteIdentical) {
  const fs::path first = file("first.json");
  const fs::path second = file("second.json");
  save_model(make_model(), first);
  save_model(load_model(first), second);
  EXPECT_EQ(read_text(first), read_text(second));
}

TEST_F(ModelFileTest, SavingIsDeterministic) {
  save_model(make_model(5), file("a.json"));
  save_model(make_model(5), file("b.json"));
  EXPECT_EQ(read_text(file("a.json")), read_text(file("b.json")));
  save_model(make_model(6), file("c.json"));
  EXPECT_NE(read_text(file("a.json")), read_text(file("c.json")));
}

TEST_F(ModelFileTest, FileLayoutKeysInDocumentedOrderRowsOnOneLine) {
  const fs::path path = file("model.json");
  save_model(make_model(), path);
  const std::string text = read_text(path);
  EXPECT_THAT(text, ::testing::StartsWith(
                        "{\n  \"format\": \"handloco-model/1\",\n  \"feature_set\": \"paper168\",\n"));
  EXPECT_EQ(text.back(), '\n');
  std::size_t previous = 0;
  for (const char* key :
       {"\"format\"", "\"feature_set\"", "\"classes\"", "\"normalization\"", "\"layers\"", "\"metadata\""}) {
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_GT(at, previous) << key;
    previous = at;
  }
  EXPECT_THAT(text, HasSubstr("\"classes\": [\"fist\",\"pointing\",\"unknown\"]"));
  // One line per weight row (16 + 3), not per number (16*168 + 3*16).
  const auto lines = std::count(text.begin(), text.end(), '\n');
  EXPECT_LT(lines, 100);
}

TEST_F(ModelFileTest, ModelToJsonParsesBack) {
  const GestureModel original = make_model();
  const json doc = model_to_json(original);
  EXPECT_EQ(doc["format"], "handloco-model/1");
  EXPECT_EQ(doc["layers"][0]["in"], 168);
  EXPECT_EQ(doc["layers"][1]["activation"], "softmax");
  const GestureModel parsed = parse_model(doc, "in-memory");
  EXPECT_EQ(model_to_json(parsed), doc);
}

TEST_F(ModelFileTest, SaveReplacesAnExistingFileAndLeavesNoTemporary) {
  const fs::path path = file("model.json");
  write_text(path, "old contents");
  save_model(make_model(), path);
  EXPECT_EQ(load_model(path).classes.size(), 3u);
  EXPECT_FALSE(fs::exists(file("model.json.tmp")));
}

// ---------------------------------------------------------------- a hand-checked model

// mean 1, std 2 everywhere; one softmax layer whose rows pick features 0 and 1.
json picking_document() {
  json weights = json::array();
  for (int row = 0; row < 3; ++row) {
    json values = json::array();
    for (int col = 0; col < 168; ++col) values.push_back(row < 2 && col == row ? 1.0 : 0.0);
    weights.push_back(values);
  }
  return {
      {"format", "handloco-model/1"},
      {"feature_set", "paper168"},
      {"classes", {"fist", "pointing", "unknown"}},
      {"normalization", {{"mean", std::vector<double>(168, 1.0)}, {"std", std::vector<double>(168, 2.0)}}},
      {"layers",
       {{{"in", 168}, {"out", 3}, {"activation", "softmax"}, {"weights", weights}, {"bias", {0, 0, 0}}}}}};
}

TEST_F(ModelFileTest, PredictNormalisesThenRunsTheNetwork) {
  const GestureModel model = parse_model(picking_document(), "picking");
  EXPECT_TRUE(model.metadata.is_object());  // absent metadata -> {}
  EXPECT_TRUE(model.metadata.empty());
  // features: x0 = 3, x1 = 1, the rest 7 (ignored by the weights)
  // normalised: (3 - 1) / 2 = 1, (1 - 1) / 2 = 0 -> logits (1, 0, 0)
  // softmax: (e, 1, 1) / (e + 2) = (0.5761168848, 0.2119415576, 0.2119415576)
  std::vector<float> features(168, 7.0f);
  features[0] = 3.0f;
  features[1] = 1.0f;
  float p[3] = {};
  model.predict(features.data(), p);
  EXPECT_NEAR(p[0], 0.5761168848f, 1e-6f);
  EXPECT_NEAR(p[1], 0.2119415576f, 1e-6f);
  EXPECT_NEAR(p[2], 0.2119415576f, 1e-6f);
  EXPECT_EQ(model.input_size(), 168u);
  EXPECT_EQ(model.class_index("fist"), 0);
  EXPECT_EQ(model.class_index("unknown"), 2);
  EXPECT_EQ(model.class_index("open"), -1);
}

// ---------------------------------------------------------------- file-level errors

std::string load_error(const fs::path& path) {
  try {
    load_model(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.what();
  }
  ADD_FAILURE() << "load_model(" << path << ") did not throw InputError";
  return {};
}

TEST_F(ModelFileTest, MissingFileIsAnInputErrorNamingIt) {
  const fs::path path = file("nope.json");
  EXPECT_EQ(load_error(path), path.string() + ": model file not found");
}

TEST_F(ModelFileTest, DirectoryIsAnInputError) { EXPECT_THAT(load_error(dir_), HasSubstr("is a directory")); }

TEST_F(ModelFileTest, SyntaxErrorGivesLineAndColumn) {
  const fs::path path = file("broken.json");
  write_text(path, "{\n  \"format\": \"handloco-model/1\",\n  \"classes\": [\"fist\",, \"pointing\"]\n}\n");
  try {
    load_model(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    // `  "classes": ["fist",, ` : 2 spaces, "classes" (9), ':', ' ', '[', "fist" (6), ','
    // make 21 characters, so the second comma is column 22.
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ":3: invalid JSON at column 22: syntax error"));
  }
}

TEST_F(ModelFileTest, EmptyFileIsASyntaxError) {
  const fs::path path = file("empty.json");
  write_text(path, "");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ":1: invalid JSON at column 1:"));
}

TEST_F(ModelFileTest, NumberTooLargeForJsonIsAnInputError) {
  // nlohmann rejects 1e400 itself (out_of_range, not a parse_error).
  const fs::path path = file("huge.json");
  json doc = picking_document();
  std::string text = doc.dump();
  text.replace(text.find("\"bias\":[0,0,0]"), 14, "\"bias\":[0,1e400,0]");
  write_text(path, text);
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": invalid JSON: number overflow parsing '1e400'"));
}

// ---------------------------------------------------------------- one test per validation error

struct BadCase {
  const char* name;
  std::function<void(json&)> mutate;
  std::string expected;  // "location: what", after "<file>: "
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class InvalidModel : public ModelFileTest, public ::testing::WithParamInterface<BadCase> {};

TEST_P(InvalidModel, IsAnInputErrorNamingFileAndLocation) {
  json doc = model_to_json(make_model());
  GetParam().mutate(doc);
  const fs::path path = file("model.json");
  write_text(path, doc.dump(1));
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": " + GetParam().expected));
  // parse_model reports the same, under the given source name.
  try {
    parse_model(doc, "source-name");
    ADD_FAILURE() << "parse_model did not throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("source-name: " + GetParam().expected));
  }
}

json& layer0(json& d) { return d["layers"][0]; }
json& layer1(json& d) { return d["layers"][1]; }

const BadCase kBadCases[] = {
    {"TopLevelNotObject", [](json& d) { d = json::array(); },
     "must be a JSON object at the top level, got array"},
    {"FormatMissing", [](json& d) { d.erase("format"); }, "format: missing; expected \"handloco-model/1\""},
    {"FormatUnknownVersion", [](json& d) { d["format"] = "handloco-model/2"; },
     "format: unsupported \"handloco-model/2\"; this build reads \"handloco-model/1\""},
    {"FormatNotString", [](json& d) { d["format"] = 1; }, "format: must be a string, got number"},
    {"UnknownTopLevelKey", [](json& d) { d["normalisation"] = json::object(); },
     "normalisation: unknown key"},
    {"FeatureSetMissing", [](json& d) { d.erase("feature_set"); }, "feature_set: missing"},
    {"FeatureSetUnknown", [](json& d) { d["feature_set"] = "paper999"; },
     "feature_set: unknown feature set \"paper999\"; known: paper168"},
    {"ClassesMissing", [](json& d) { d.erase("classes"); }, "classes: missing"},
    {"ClassesEmpty", [](json& d) { d["classes"] = json::array(); }, "classes: must name at least one class"},
    {"ClassNameEmpty", [](json& d) { d["classes"][1] = ""; }, "classes[1]: empty class name"},
    {"ClassNameDuplicate", [](json& d) { d["classes"][2] = "fist"; },
     "classes[2]: duplicate class name \"fist\""},
    {"ClassNameNotString", [](json& d) { d["classes"][0] = 3; }, "classes[0]: must be a string, got number"},
    {"NormalizationMissing", [](json& d) { d.erase("normalization"); }, "normalization: missing"},
    {"NormalizationUnknownKey", [](json& d) { d["normalization"]["stddev"] = 1; },
     "normalization.stddev: unknown key"},
    {"MeanTooShort", [](json& d) { d["normalization"]["mean"].erase(0); },
     "normalization.mean: has 167 values, expected 168 (the width of feature set \"paper168\")"},
    {"StdTooLong", [](json& d) { d["normalization"]["std"].push_back(1.0); },
     "normalization.std: has 169 values, expected 168"},
    {"StdZero", [](json& d) { d["normalization"]["std"][5] = 0; },
     "normalization.std[5]: must be > 0, got 0"},
    {"StdNegative", [](json& d) { d["normalization"]["std"][0] = -0.5; },
     "normalization.std[0]: must be > 0, got -0.5"},
    {"MeanNotNumber", [](json& d) { d["normalization"]["mean"][2] = "0.5"; },
     "normalization.mean[2]: must be a number, got string"},
    {"MeanOverflowsFloat", [](json& d) { d["normalization"]["mean"][3] = 1e39; },
     "normalization.mean[3]: 1e+39 is not a finite float32 value"},
    {"WeightOverflowsFloat", [](json& d) { layer0(d)["weights"][2][7] = -1e300; },
     "layers[0].weights[2][7]: -1e+300 is not a finite float32 value"},
    {"LayersMissing", [](json& d) { d.erase("layers"); }, "layers: missing"},
    {"LayersNotArray", [](json& d) { d["layers"] = json::object(); },
     "layers: must be an array of layers, got object"},
    {"LayersEmpty", [](json& d) { d["layers"] = json::array(); }, "layers: must hold at least one layer"},
    {"LayerNotObject", [](json& d) { layer1(d) = 5; }, "layers[1]: must be an object, got number"},
    {"LayerUnknownKey", [](json& d) { layer0(d)["activaton"] = "relu"; }, "layers[0].activaton: unknown key"},
    {"InMissing", [](json& d) { layer0(d).erase("in"); }, "layers[0].in: missing"},
    {"InNotPositive", [](json& d) { layer0(d)["in"] = 0; },
     "layers[0].in: must be a positive integer, got 0"},
    {"InNotInteger", [](json& d) { layer0(d)["in"] = 168.5; },
     "layers[0].in: must be a positive integer, got 168.5"},
    {"FirstInIsNotFeatureWidth", [](json& d) { layer0(d)["in"] = 100; },
     "layers[0].in: 100 does not match the width of feature set \"paper168\" 168"},
    {"InDoesNotChain", [](json& d) { layer1(d)["in"] = 15; },
     "layers[1].in: 15 does not match layers[0].out 16"},
    {"ActivationUnknown", [](json& d) { layer0(d)["activation"] = "tanh"; },
     "layers[0].activation: unknown activation \"tanh\"; expected linear, relu or softmax"},
    {"SoftmaxNotLast", [](json& d) { layer0(d)["activation"] = "softmax"; },
     "layers[0].activation: softmax is only allowed on the last layer"},
    {"WeightsMissing", [](json& d) { layer0(d).erase("weights"); }, "layers[0].weights: missing"},
    {"WeightsRowCount", [](json& d) { layer0(d)["weights"].erase(15); },
     "layers[0].weights: has 15 rows, expected 16 (\"out\")"},
    {"WeightsRowLength", [](json& d) { layer1(d)["weights"][2].erase(0); },
     "layers[1].weights: row 2 has 15 values, expected 16"},
    {"WeightsRowNotArray", [](json& d) { layer1(d)["weights"][1] = 0; },
     "layers[1].weights: row 1 is not an array"},
    {"BiasLength", [](json& d) { layer1(d)["bias"].erase(0); },
     "layers[1].bias: has 2 values, expected 3 (\"out\")"},
    {"BiasMissing", [](json& d) { layer1(d).erase("bias"); }, "layers[1].bias: missing"},
    {"LastOutIsNotClassCount", [](json& d) { d["classes"].push_back("open"); },
     "layers[1].out: 3 does not match the 4 classes"},
    {"MetadataNotObject",
     [](json& d) {
       d["metadata"] = json::array({1, 2});
     },
     "metadata: must be an object, got array"},
};

INSTANTIATE_TEST_SUITE_P(Each, InvalidModel, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

// ---------------------------------------------------------------- saving what cannot be loaded

TEST_F(ModelFileTest, SaveRefusesNonFiniteWeightsAndWritesNothing) {
  GestureModel model = make_model();
  std::vector<DenseLayer> layers = model.mlp.layers();
  layers[1].weights(0, 0) = std::numeric_limits<float>::quiet_NaN();  // a diverged training run
  model.mlp = Mlp(layers);
  const fs::path path = file("model.json");
  EXPECT_THROW(save_model(model, path), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(file("model.json.tmp")));
}

TEST_F(ModelFileTest, SaveRefusesUnknownFeatureSetOrWrongWidth) {
  GestureModel model = make_model();
  model.feature_set = "paper999";
  EXPECT_THROW(model_to_json(model), std::invalid_argument);
  Eigen::MatrixXf w = Eigen::MatrixXf::Zero(3, 2);
  const GestureModel toy("paper168", Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2), {"a", "b", "c"},
                         Mlp({DenseLayer{w, Eigen::VectorXf::Zero(3), Activation::Softmax}}));
  EXPECT_THROW(save_model(toy, file("toy.json")), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file("toy.json")));
}

TEST_F(ModelFileTest, SaveIntoMissingDirectoryIsAnInputErrorNamingThePath) {
  const fs::path path = file("no/such/dir/model.json");
  try {
    save_model(make_model(), path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));  // the temporary is <path>.tmp
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(ModelFileTest, FailedRenameLeavesNoTemporaryAndKeepsWhatWasThere) {
  // The target is a non-empty directory: the temporary is written, the rename fails.
  const fs::path path = file("model.json");
  fs::create_directories(path);
  write_text(path / "keep.txt", "kept");
  EXPECT_THROW(save_model(make_model(), path), InputError);
  EXPECT_FALSE(fs::exists(file("model.json.tmp")));
  EXPECT_EQ(read_text(path / "keep.txt"), "kept");
}

// ---------------------------------------------------------------- GestureModel invariants

TEST(GestureModel, ConstructorChecksSizes) {
  auto mlp = [] {
    return Mlp({DenseLayer{Eigen::MatrixXf::Zero(3, 2), Eigen::VectorXf::Zero(3), Activation::Softmax}});
  };
  const std::vector<std::string> three = {"a", "b", "c"};
  EXPECT_THROW(GestureModel("x", Eigen::VectorXf::Zero(3), Eigen::VectorXf::Ones(2), three, mlp()),
               std::invalid_argument);
  EXPECT_THROW(GestureModel("x", Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(3), three, mlp()),
               std::invalid_argument);
  EXPECT_THROW(GestureModel("x", Eigen::VectorXf::Zero(2), Eigen::VectorXf::Zero(2), three, mlp()),
               std::invalid_argument);
  EXPECT_THROW(GestureModel("x", Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2), {"a", "b"}, mlp()),
               std::invalid_argument);
  EXPECT_THROW(
      GestureModel("x", Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2), three, mlp(), json::array()),
      std::invalid_argument);
  const GestureModel ok("x", Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2), three, mlp(), nullptr);
  EXPECT_TRUE(ok.metadata.is_object());
}

}  // namespace
}  // namespace handloco
