// The training side: data sets from captures, the seeded pieces of the recipe,
// backprop against central differences, and whole trainings (learning, early
// stopping, determinism down to the file's bytes, fine-tuning).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <stdexcept>

#include "core/noisy_stick_hands.hpp"
#include "handloco/learn/backprop.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/learn/trainer.hpp"
#include "support/test_output.hpp"

using namespace handloco;

namespace {

std::filesystem::path temp_dir(const std::string& name) { return handloco::test::output_dir(name); }

std::filesystem::path write_rows(const std::filesystem::path& path, const std::vector<CaptureRow>& rows) {
  CaptureMetadata metadata;
  metadata.source = "test_trainer";
  write_capture(path, metadata, rows);
  return path;
}

// Jitter small enough that the classes separate cleanly (the benchmarks use the harder default).
LabelledDataset stick_dataset(const std::string& name, std::size_t per_class, std::uint64_t seed) {
  const test::StickHandVariation variation{0.001f, 2.0f};
  const std::vector<std::filesystem::path> files{
      write_rows(temp_dir(name) / "data.capture.csv", test::noisy_stick_rows(per_class, seed, variation))};
  return load_labelled_dataset(files, "paper168", default_gesture_classes());
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TrainRecipe quick_recipe(int epochs = 25) {
  TrainRecipe r;
  r.epochs = epochs;
  r.hidden = {32, 16};
  return r;
}

}  // namespace

// ---------------------------------------------------------------- data sets

TEST(Dataset, SkipsExcludedUnlabelledAndUnusableRowsAndCountsThem) {
  std::vector<CaptureRow> rows = test::noisy_stick_rows(4, 1);  // 12 rows: 4 per class
  rows[0].label = "excluded";
  rows[1].label = "";
  rows[2].frame.active = false;  // labelled, but no hand: counted as unusable
  rows[3].frame[Joint::IndexTip].flags = 0;
  const std::string label_of_2 = rows[2].label, label_of_3 = rows[3].label;
  const auto file = write_rows(temp_dir("skips") / "a.capture.csv", rows);
  const std::vector<std::filesystem::path> files{file};
  const LabelledDataset data = load_labelled_dataset(files, "paper168", default_gesture_classes());

  EXPECT_EQ(data.frames(), 8u);
  EXPECT_EQ(data.features.rows(), 168);
  EXPECT_EQ(data.features.cols(), 8);
  EXPECT_EQ(data.excluded(), 1);
  EXPECT_EQ(data.unlabelled(), 1);
  EXPECT_EQ(data.unusable(), 2);
  EXPECT_EQ(data.unusable_by_status()[static_cast<std::size_t>(FeatureStatus::HandInactive)], 1);
  EXPECT_EQ(data.unusable_by_status()[static_cast<std::size_t>(FeatureStatus::MissingJoints)], 1);
  ASSERT_EQ(data.files.size(), 1u);
  EXPECT_EQ(data.files[0].rows, 12);
  // The used rows keep their order, labels and features.
  FeatureExtractor extractor("paper168");
  std::vector<float> expected(168);
  ASSERT_EQ(extractor.extract(rows[4].frame, expected.data()), FeatureStatus::Ok);
  for (int i = 0; i < 168; ++i) EXPECT_NEAR(data.features(i, 0), expected[static_cast<std::size_t>(i)], 1e-5f);
  EXPECT_EQ(data.classes[static_cast<std::size_t>(data.labels[0])], rows[4].label);
  const nlohmann::json summary = data.summary();
  EXPECT_EQ(summary["unusable"]["hand_inactive"].get<int>(), 1);
  EXPECT_EQ(summary["files"][0]["file"].get<std::string>(), file.string());
  const std::string text = describe(data);
  EXPECT_NE(text.find("8 frames"), std::string::npos) << text;
  EXPECT_NE(text.find("1 excluded, 1 unlabelled, 2 unusable (hand inactive 1, missing joints 1)"), std::string::npos)
      << text;
}

// The error that loading `file` as a paper168 data set must give; it names the file.
InputError paper168_dataset_error(const std::filesystem::path& file) {
  try {
    load_labelled_dataset(std::vector<std::filesystem::path>{file}, "paper168", default_gesture_classes());
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e;
  }
  ADD_FAILURE() << "no error for " << file;
  return InputError(file.string(), 0, "no error");
}

TEST(Dataset, AnUnknownLabelNamesFileAndLine) {
  std::vector<CaptureRow> rows = test::noisy_stick_rows(2, 2);
  rows[3].label = "wave";
  const InputError e = paper168_dataset_error(write_rows(temp_dir("label") / "b.capture.csv", rows));
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("'wave'"), std::string::npos) << e.what();
}

TEST(Dataset, PositionsOnlyDataCannotFeedOrientationFeatures) {
  std::vector<CaptureRow> rows = test::noisy_stick_rows(3, 3);
  for (CaptureRow& row : rows) {
    for (JointPose& joint : row.frame.joints) joint.flags = location_flags::kPositionValid;
  }
  const InputError e = paper168_dataset_error(write_rows(temp_dir("positions") / "c.capture.csv", rows));
  EXPECT_NE(std::string(e.what()).find("needs orientations"), std::string::npos) << e.what();
}

TEST(Dataset, RejectsBadArguments) {
  const std::vector<std::filesystem::path> none;
  EXPECT_THROW(load_labelled_dataset(none, "no_such_set", default_gesture_classes()), std::invalid_argument);
  EXPECT_THROW(load_labelled_dataset(none, "paper168", {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(load_labelled_dataset(none, "paper168", {}), std::invalid_argument);
  const std::vector<std::filesystem::path> missing{temp_dir("missing") / "nope.capture.csv"};
  EXPECT_THROW(load_labelled_dataset(missing, "paper168", default_gesture_classes()), InputError);
}

// ---------------------------------------------------------------- seeded pieces

TEST(SeededRandom, FollowsTheStandardEngineWithOurOwnMappings) {
  std::mt19937_64 reference(7);
  SeededRandom random(7);
  // uniform() is the engine's top 53 bits scaled to [0, 1).
  const std::uint64_t first = reference();
  EXPECT_EQ(random.uniform(), static_cast<double>(first >> 11) / 9007199254740992.0);
  // The engine itself is fixed by the standard: its 10000th output from the default seed.
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ull);

  std::vector<int> hits(5, 0);
  for (int i = 0; i < 5000; ++i) ++hits[static_cast<std::size_t>(random.below(5))];
  for (int h : hits) EXPECT_NEAR(h, 1000, 150);
  std::vector<int> v{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  random.shuffle(v);
  EXPECT_EQ(std::set<int>(v.begin(), v.end()).size(), 10u);
}

TEST(StratifiedSplit, HoldsOutTheFractionOfEveryClass) {
  std::vector<int> labels;
  for (int i = 0; i < 50; ++i) labels.push_back(0);
  for (int i = 0; i < 30; ++i) labels.push_back(1);
  for (int i = 0; i < 7; ++i) labels.push_back(2);
  for (int i = 0; i < 2; ++i) labels.push_back(3);
  SeededRandom random(3);
  const DataSplit split = stratified_split(labels, 4, 0.2, random);
  std::vector<int> per_class(4, 0);
  for (std::size_t i : split.validation) ++per_class[static_cast<std::size_t>(labels[i])];
  EXPECT_EQ(per_class, (std::vector<int>{10, 6, 1, 1}));  // round(0.2 n), at least 1, at most n - 1
  std::set<std::size_t> all(split.train.begin(), split.train.end());
  for (std::size_t i : split.validation) EXPECT_TRUE(all.insert(i).second) << "in both halves: " << i;
  EXPECT_EQ(all.size(), labels.size());
  EXPECT_TRUE(std::is_sorted(split.train.begin(), split.train.end()));

  SeededRandom same(3), other(4);
  EXPECT_EQ(stratified_split(labels, 4, 0.2, same).validation, split.validation);
  EXPECT_NE(stratified_split(labels, 4, 0.2, other).validation, split.validation);
  EXPECT_THROW(stratified_split(labels, 4, 0.0, same), std::invalid_argument);
  EXPECT_THROW(stratified_split(labels, 3, 0.2, same), std::invalid_argument);  // label 3 outside
}

TEST(Normalization, FlooredStdKeepsConstantInputsAtZero) {
  Eigen::MatrixXf x(2, 4);
  x << 1, 2, 3, 4,  //
      5, 5, 5, 5;
  const std::vector<std::size_t> columns{0, 1, 2, 3};
  Eigen::VectorXf mean, stddev;
  fit_normalization(x, columns, 1e-3, mean, stddev);
  EXPECT_FLOAT_EQ(mean[0], 2.5f);
  EXPECT_FLOAT_EQ(stddev[0], std::sqrt(1.25f));  // population std
  EXPECT_FLOAT_EQ(mean[1], 5.0f);
  EXPECT_FLOAT_EQ(stddev[1], 1e-3f);
  const std::vector<std::size_t> first_two{0, 1};
  fit_normalization(x, first_two, 1e-3, mean, stddev);
  EXPECT_FLOAT_EQ(mean[0], 1.5f);
}

TEST(InitialLayers, HeAndGlorotUniformWithZeroBias) {
  SeededRandom random(5);
  const std::vector<DenseLayer> layers = initial_layers(168, {128, 64}, 3, random);
  ASSERT_EQ(layers.size(), 3u);
  EXPECT_EQ(layers[0].weights.rows(), 128);
  EXPECT_EQ(layers[0].weights.cols(), 168);
  EXPECT_EQ(layers[1].weights.cols(), 128);
  EXPECT_EQ(layers[2].weights.rows(), 3);
  EXPECT_EQ(layers[0].activation, Activation::ReLU);
  EXPECT_EQ(layers[1].activation, Activation::ReLU);
  EXPECT_EQ(layers[2].activation, Activation::Softmax);
  const double he = std::sqrt(6.0 / 168.0), glorot = std::sqrt(6.0 / (64.0 + 3.0));
  EXPECT_LE(layers[0].weights.cwiseAbs().maxCoeff(), he);
  EXPECT_GT(layers[0].weights.cwiseAbs().maxCoeff(), 0.95 * he);
  EXPECT_LE(layers[2].weights.cwiseAbs().maxCoeff(), glorot);
  // Uniform on [-a, a]: variance a^2 / 3.
  const double variance = layers[0].weights.array().square().mean();
  EXPECT_NEAR(variance, he * he / 3.0, 0.05 * he * he / 3.0);
  EXPECT_NEAR(layers[0].weights.mean(), 0.0, 0.01);
  for (const DenseLayer& layer : layers) EXPECT_EQ(layer.bias.cwiseAbs().maxCoeff(), 0.0f);
}

// ---------------------------------------------------------------- backprop

namespace {

// A small net with every kind of layer, in double, with weights drawn at random.
std::vector<TrainableLayer<double>> small_net(bool linear_middle) {
  std::mt19937_64 engine(11);
  const auto draw = [&engine] { return static_cast<double>(engine() >> 11) / 9007199254740992.0 * 2.0 - 1.0; };
  const std::vector<int> widths{5, 4, 6, 3};
  std::vector<TrainableLayer<double>> layers;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    TrainableLayer<double> layer;
    layer.weights.resize(widths[i + 1], widths[i]);
    layer.bias.resize(widths[i + 1]);
    for (Eigen::Index k = 0; k < layer.weights.size(); ++k) layer.weights.data()[k] = draw();
    for (Eigen::Index k = 0; k < layer.bias.size(); ++k) layer.bias[k] = 0.3 * draw();
    layer.activation = i + 2 == widths.size() ? Activation::Softmax
                       : (linear_middle && i == 1) ? Activation::Linear
                                                   : Activation::ReLU;
    layers.push_back(layer);
  }
  return layers;
}

void check_gradients_against_central_differences(bool linear_middle) {
  std::vector<TrainableLayer<double>> layers = small_net(linear_middle);
  check_trainable(layers);
  Eigen::MatrixXd x(5, 7);
  std::mt19937_64 engine(12);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = static_cast<double>(engine() >> 11) / 9007199254740992.0 * 4 - 2;
  const std::vector<int> labels{0, 1, 2, 2, 1, 0, 1};

  Backprop<double> backprop;
  std::vector<TrainableLayer<double>> gradients;
  backprop.loss_and_gradients(layers, x, labels, gradients);
  ASSERT_EQ(gradients.size(), layers.size());

  const double h = 1e-6;
  int checked = 0;
  const auto check = [&](double& parameter, double analytic, const std::string& where) {
    const double saved = parameter;
    parameter = saved + h;
    const double up = backprop.loss(layers, x, labels);
    parameter = saved - h;
    const double down = backprop.loss(layers, x, labels);
    parameter = saved;
    const double numeric = (up - down) / (2 * h);
    EXPECT_NEAR(analytic, numeric, 1e-7 + 1e-5 * std::abs(numeric)) << where;
    ++checked;
  };
  for (std::size_t l = 0; l < layers.size(); ++l) {
    for (Eigen::Index r = 0; r < layers[l].weights.rows(); ++r) {
      for (Eigen::Index c = 0; c < layers[l].weights.cols(); ++c) {
        check(layers[l].weights(r, c), gradients[l].weights(r, c),
              "layer " + std::to_string(l) + " weight " + std::to_string(r) + "," + std::to_string(c));
      }
      check(layers[l].bias[r], gradients[l].bias[r], "layer " + std::to_string(l) + " bias " + std::to_string(r));
    }
  }
  EXPECT_EQ(checked, 4 * 5 + 4 + 6 * 4 + 6 + 3 * 6 + 3);
  // Gradients that are all zero would pass trivially: every group must carry signal.
  for (const auto& g : gradients) {
    EXPECT_GT(g.weights.cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_GT(g.bias.cwiseAbs().maxCoeff(), 1e-4);
  }
}

}  // namespace

TEST(Backprop, GradientsMatchCentralDifferences) { check_gradients_against_central_differences(false); }
TEST(Backprop, GradientsMatchCentralDifferencesThroughALinearLayer) {
  check_gradients_against_central_differences(true);
}

TEST(Backprop, LossIsTheMeanCrossEntropyOfTheSoftmax) {
  TrainableLayer<double> layer;
  layer.weights = Eigen::MatrixXd::Identity(3, 3);
  layer.bias = Eigen::VectorXd::Zero(3);
  layer.activation = Activation::Softmax;
  Eigen::MatrixXd x(3, 2);
  x << 1, 0,  //
      0, 0,   //
      0, 1000;  // a confidently wrong frame: large, but finite
  const std::vector<int> labels{0, 0};
  Backprop<double> backprop;
  long correct = 0;
  const double loss = backprop.loss({layer}, x, labels, &correct);
  const double first = -std::log(std::exp(1.0) / (std::exp(1.0) + 2.0));
  EXPECT_NEAR(loss, (first + 1000.0) / 2.0, 1e-9);
  EXPECT_EQ(correct, 1);
  EXPECT_NEAR(backprop.probabilities().col(0).sum(), 1.0, 1e-12);
}

TEST(Backprop, RejectsNetworksItCannotTrain) {
  std::vector<TrainableLayer<float>> layers = trainable_layers<float>(
      {DenseLayer{Eigen::MatrixXf::Ones(3, 2), Eigen::VectorXf::Zero(3), Activation::ReLU}});
  EXPECT_THROW(check_trainable(layers), std::invalid_argument);  // no softmax output
}

// ---------------------------------------------------------------- whole trainings

TEST(Training, LearnsStickHandsAndGeneralises) {
  const LabelledDataset data = stick_dataset("learn", 150, 21);
  std::vector<EpochRecord> seen;
  const TrainingResult result =
      train_gesture_model(data, quick_recipe(40), nullptr, [&](const EpochRecord& r) { seen.push_back(r); });
  EXPECT_EQ(seen.size(), result.history.size());
  EXPECT_EQ(result.train_frames + result.validation_frames, data.frames());
  EXPECT_EQ(result.validation_frames, 90u);  // 0.2 x 150 per class
  EXPECT_LT(result.history.back().train_loss, result.history.front().train_loss);
  EXPECT_GT(result.validation.accuracy, 0.95);

  // Held-out frames from another seed.
  const LabelledDataset test_data = stick_dataset("learn_test", 100, 22);
  long correct = 0;
  std::vector<float> p(3);
  for (std::size_t i = 0; i < test_data.frames(); ++i) {
    result.model.predict(test_data.features.col(static_cast<Eigen::Index>(i)).data(), p.data());
    correct += (std::max_element(p.begin(), p.end()) - p.begin()) == test_data.labels[i] ? 1 : 0;
  }
  EXPECT_GT(static_cast<double>(correct) / static_cast<double>(test_data.frames()), 0.95);

  // The constant inputs (WristRoot, ForearmStub) got the std floor.
  EXPECT_FLOAT_EQ(result.model.stddev[0], 1e-3f);
  const nlohmann::json& meta = result.model.metadata;
  EXPECT_EQ(meta["best_epoch"].get<int>(), result.best_epoch);
  EXPECT_EQ(meta["recipe"]["batch_size"].get<int>(), 32);
  EXPECT_EQ(meta["data"]["frames"]["pointing"].get<int>(), 150);
  EXPECT_NEAR(meta["validation"]["accuracy"].get<double>(), result.validation.accuracy, 1e-12);
  EXPECT_TRUE(meta["validation"].contains("loss"));
}

TEST(Training, EarlyStoppingKeepsTheBestEpoch) {
  const LabelledDataset data = stick_dataset("early", 60, 23);
  TrainRecipe recipe = quick_recipe(300);
  recipe.patience = 3;
  recipe.learning_rate = 0.02;  // fast to overfit, so the validation loss turns
  const TrainingResult result = train_gesture_model(data, recipe);
  ASSERT_TRUE(result.stopped_early);
  ASSERT_LT(result.history.size(), 300u);
  // best = the epoch of the lowest validation loss; the run stopped `patience` epochs later.
  std::size_t argmin = 0;
  for (std::size_t i = 1; i < result.history.size(); ++i) {
    if (result.history[i].validation_loss < result.history[argmin].validation_loss) argmin = i;
  }
  EXPECT_EQ(result.best_epoch, static_cast<int>(argmin) + 1);
  EXPECT_EQ(result.history.size(), static_cast<std::size_t>(result.best_epoch + recipe.patience));

  // The model holds the best epoch's weights: its validation loss, recomputed
  // through the live path on the same split, is that epoch's.
  SeededRandom random(recipe.seed);
  const DataSplit split = stratified_split(data.labels, 3, recipe.validation_fraction, random);
  double loss = 0;
  std::vector<float> p(3);
  for (std::size_t c : split.validation) {
    result.model.predict(data.features.col(static_cast<Eigen::Index>(c)).data(), p.data());
    loss -= std::log(static_cast<double>(p[static_cast<std::size_t>(data.labels[c])]));
  }
  loss /= static_cast<double>(split.validation.size());
  EXPECT_NEAR(loss, result.history[argmin].validation_loss, 1e-4 + 1e-3 * loss);
  EXPECT_NEAR(result.validation_loss, result.history[argmin].validation_loss, 1e-12);
}

TEST(Training, PatienceZeroRunsEveryEpoch) {
  const LabelledDataset data = stick_dataset("all_epochs", 20, 24);
  TrainRecipe recipe = quick_recipe(12);
  recipe.patience = 0;
  const TrainingResult result = train_gesture_model(data, recipe);
  EXPECT_EQ(result.history.size(), 12u);
  EXPECT_FALSE(result.stopped_early);
}

TEST(Training, SameSeedAndDataGiveTheSameModelFileByteForByte) {
  const LabelledDataset data = stick_dataset("determinism", 40, 25);
  const auto dir = temp_dir("determinism_out");
  TrainRecipe recipe = quick_recipe(8);
  recipe.hidden = {128, 64};
  save_model(train_gesture_model(data, recipe).model, dir / "a.json");
  save_model(train_gesture_model(data, recipe).model, dir / "b.json");
  recipe.seed = 2;
  save_model(train_gesture_model(data, recipe).model, dir / "c.json");
  const std::string a = read_bytes(dir / "a.json");
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == read_bytes(dir / "b.json"));
  EXPECT_FALSE(a == read_bytes(dir / "c.json"));
  EXPECT_NO_THROW(load_model(dir / "a.json"));
}

TEST(Training, FineTuningKeepsTheModelsNormalisationAndShape) {
  const LabelledDataset data = stick_dataset("fine_base", 40, 26);
  const TrainingResult base = train_gesture_model(data, quick_recipe(5));
  const LabelledDataset more = stick_dataset("fine_more", 40, 27);
  TrainRecipe recipe = quick_recipe(5);
  recipe.hidden = {7};  // ignored: the model's layers are kept
  const TrainingResult tuned = train_gesture_model(more, recipe, &base.model);
  EXPECT_EQ(tuned.model.mean, base.model.mean);
  EXPECT_EQ(tuned.model.stddev, base.model.stddev);
  ASSERT_EQ(tuned.model.mlp.layers().size(), 3u);
  EXPECT_EQ(tuned.model.mlp.layers()[0].out(), 32);
  EXPECT_NE(tuned.model.mlp.layers()[0].weights, base.model.mlp.layers()[0].weights);
  EXPECT_TRUE(tuned.model.metadata.contains("fine_tuned"));

  LabelledDataset renamed = more;
  renamed.classes = {"fist", "point", "unknown"};
  EXPECT_THROW(train_gesture_model(renamed, recipe, &base.model), std::invalid_argument);
}

TEST(Training, RejectsBadRecipesAndTooLittleData) {
  const LabelledDataset data = stick_dataset("bad", 5, 28);
  for (auto change : std::vector<std::function<void(TrainRecipe&)>>{
           [](TrainRecipe& r) { r.epochs = 0; }, [](TrainRecipe& r) { r.batch_size = 0; },
           [](TrainRecipe& r) { r.learning_rate = -1; }, [](TrainRecipe& r) { r.beta1 = 1.0; },
           [](TrainRecipe& r) { r.beta2 = -0.1; }, [](TrainRecipe& r) { r.patience = -1; },
           [](TrainRecipe& r) { r.validation_fraction = 1.0; }, [](TrainRecipe& r) { r.hidden = {}; },
           [](TrainRecipe& r) { r.hidden = {0}; }, [](TrainRecipe& r) { r.std_floor = 0; },
           [](TrainRecipe& r) { r.epsilon = 0; }}) {
    TrainRecipe recipe = quick_recipe(2);
    change(recipe);
    EXPECT_THROW(train_gesture_model(data, recipe), std::invalid_argument);
  }
  LabelledDataset one = data;
  one.labels = {0};
  one.features = data.features.leftCols(1);
  EXPECT_THROW(train_gesture_model(one, quick_recipe(2)), std::invalid_argument);
}
