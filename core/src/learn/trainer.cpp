#include "handloco/learn/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "handloco/learn/backprop.hpp"

namespace handloco {

// ---------------------------------------------------------------- recipe

void TrainRecipe::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("training recipe: " + what); };
  if (hidden.empty()) fail("hidden: at least one hidden layer");
  for (int h : hidden) {
    if (h < 1) fail("hidden: every layer needs at least 1 unit");
  }
  if (epochs < 1) fail("epochs must be >= 1");
  if (batch_size < 1) fail("batch size must be >= 1");
  if (!(learning_rate > 0.0) || !std::isfinite(learning_rate)) fail("learning rate must be > 0");
  if (!(beta1 >= 0.0 && beta1 < 1.0)) fail("beta1 must be in [0, 1)");
  if (!(beta2 >= 0.0 && beta2 < 1.0)) fail("beta2 must be in [0, 1)");
  if (!(epsilon > 0.0) || !std::isfinite(epsilon)) fail("epsilon must be > 0");
  if (patience < 0) fail("patience must be >= 0");
  if (!(validation_fraction > 0.0 && validation_fraction < 1.0)) fail("validation fraction must be in (0, 1)");
  if (!(std_floor > 0.0) || !std::isfinite(std_floor)) fail("std floor must be > 0");
}

nlohmann::json TrainRecipe::to_json() const {
  return {{"hidden", hidden},
          {"activation", "relu"},
          {"output", "softmax"},
          {"loss", "categorical_cross_entropy"},
          {"init", "he_uniform (relu layers), glorot_uniform (softmax layer), zero bias"},
          {"optimizer", "adam"},
          {"learning_rate", learning_rate},
          {"beta1", beta1},
          {"beta2", beta2},
          {"epsilon", epsilon},
          {"batch_size", batch_size},
          {"epochs", epochs},
          {"early_stopping", {{"monitor", "validation_loss"}, {"patience", patience}, {"restore_best", true}}},
          {"validation_fraction", validation_fraction},
          {"split", "stratified"},
          {"normalization", {{"fit_on", "train_split"}, {"std_floor", std_floor}}},
          {"seed", seed}};
}

// ---------------------------------------------------------------- randomness

double SeededRandom::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

std::uint64_t SeededRandom::below(std::uint64_t n) {
  if (n <= 1) return 0;
  // Reject the top partial block of 2^64 so every residue is equally likely.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t r;
  do {
    r = engine_();
  } while (r >= limit);
  return r % n;
}

// ---------------------------------------------------------------- split, normalisation, init

DataSplit stratified_split(std::span<const int> labels, std::size_t classes, double validation_fraction,
                           SeededRandom& random) {
  if (!(validation_fraction > 0.0 && validation_fraction < 1.0)) {
    throw std::invalid_argument("stratified_split: validation fraction must be in (0, 1)");
  }
  std::vector<std::vector<std::size_t>> by_class(classes);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || static_cast<std::size_t>(labels[i]) >= classes) {
      throw std::invalid_argument("stratified_split: label outside the classes");
    }
    by_class[static_cast<std::size_t>(labels[i])].push_back(i);
  }
  DataSplit split;
  for (std::vector<std::size_t>& members : by_class) {
    random.shuffle(members);
    const std::size_t n = members.size();
    auto n_validation = static_cast<std::size_t>(std::llround(validation_fraction * static_cast<double>(n)));
    if (n >= 2) n_validation = std::clamp<std::size_t>(n_validation, 1, n - 1);
    split.validation.insert(split.validation.end(), members.begin(),
                            members.begin() + static_cast<std::ptrdiff_t>(n_validation));
    split.train.insert(split.train.end(), members.begin() + static_cast<std::ptrdiff_t>(n_validation),
                       members.end());
  }
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.validation.begin(), split.validation.end());
  return split;
}

void fit_normalization(const Eigen::MatrixXf& features, std::span<const std::size_t> columns, double std_floor,
                       Eigen::VectorXf& mean, Eigen::VectorXf& stddev) {
  const Eigen::Index width = features.rows();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(width);
  for (std::size_t c : columns) sum += features.col(static_cast<Eigen::Index>(c)).cast<double>();
  const double n = std::max<double>(1.0, static_cast<double>(columns.size()));
  const Eigen::VectorXd m = sum / n;
  Eigen::VectorXd squares = Eigen::VectorXd::Zero(width);
  for (std::size_t c : columns) {
    squares += (features.col(static_cast<Eigen::Index>(c)).cast<double>() - m).array().square().matrix();
  }
  mean = m.cast<float>();
  stddev = (squares / n).array().sqrt().max(std_floor).cast<float>().matrix();
}

std::vector<DenseLayer> initial_layers(std::size_t inputs, const std::vector<int>& hidden, std::size_t outputs,
                                       SeededRandom& random) {
  std::vector<Eigen::Index> widths{static_cast<Eigen::Index>(inputs)};
  for (int h : hidden) widths.push_back(h);
  widths.push_back(static_cast<Eigen::Index>(outputs));
  std::vector<DenseLayer> layers;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    const Eigen::Index in = widths[i], out = widths[i + 1];
    const bool last = i + 2 == widths.size();
    const double limit = last ? std::sqrt(6.0 / static_cast<double>(in + out)) : std::sqrt(6.0 / static_cast<double>(in));
    DenseLayer layer{Eigen::MatrixXf(out, in), Eigen::VectorXf::Zero(out), last ? Activation::Softmax : Activation::ReLU};
    // Row by row, so the draw order reads like the file.
    for (Eigen::Index r = 0; r < out; ++r) {
      for (Eigen::Index c = 0; c < in; ++c) layer.weights(r, c) = static_cast<float>(random.uniform(-limit, limit));
    }
    layers.push_back(std::move(layer));
  }
  return layers;
}

// ---------------------------------------------------------------- training

namespace {

using Layers = std::vector<TrainableLayer<float>>;

class Adam {
 public:
  Adam(const Layers& layers, const TrainRecipe& recipe) : recipe_(recipe) {
    for (const auto& layer : layers) {
      moments_.push_back({TrainableLayer<float>::Matrix::Zero(layer.weights.rows(), layer.weights.cols()),
                          TrainableLayer<float>::Vector::Zero(layer.bias.size()), layer.activation});
      squares_.push_back(moments_.back());
    }
  }

  void step(Layers& layers, const Layers& gradients) {
    ++t_;
    const double correction1 = 1.0 - std::pow(recipe_.beta1, static_cast<double>(t_));
    const double correction2 = 1.0 - std::pow(recipe_.beta2, static_cast<double>(t_));
    const auto step_size = static_cast<float>(recipe_.learning_rate / correction1);
    const auto root_correction2 = static_cast<float>(std::sqrt(correction2));
    const auto b1 = static_cast<float>(recipe_.beta1), b2 = static_cast<float>(recipe_.beta2);
    const auto eps = static_cast<float>(recipe_.epsilon);
    const auto update = [&](auto param, auto grad, auto m, auto v) {
      m = b1 * m + (1.0f - b1) * grad;
      v = b2 * v + (1.0f - b2) * grad.square();
      param -= step_size * m / (v.sqrt() / root_correction2 + eps);
    };
    for (std::size_t i = 0; i < layers.size(); ++i) {
      update(layers[i].weights.array(), gradients[i].weights.array(), moments_[i].weights.array(),
             squares_[i].weights.array());
      update(layers[i].bias.array(), gradients[i].bias.array(), moments_[i].bias.array(), squares_[i].bias.array());
    }
  }

 private:
  const TrainRecipe& recipe_;
  Layers moments_;
  Layers squares_;
  long t_ = 0;
};

Eigen::MatrixXf normalized_columns(const Eigen::MatrixXf& features, std::span<const std::size_t> columns,
                                   const Eigen::VectorXf& mean, const Eigen::VectorXf& stddev) {
  Eigen::MatrixXf out(features.rows(), static_cast<Eigen::Index>(columns.size()));
  const Eigen::ArrayXf inverse = stddev.array().inverse();
  for (std::size_t j = 0; j < columns.size(); ++j) {
    out.col(static_cast<Eigen::Index>(j)) =
        ((features.col(static_cast<Eigen::Index>(columns[j])).array() - mean.array()) * inverse).matrix();
  }
  return out;
}

std::vector<int> labels_of(const std::vector<int>& labels, std::span<const std::size_t> columns) {
  std::vector<int> out;
  out.reserve(columns.size());
  for (std::size_t c : columns) out.push_back(labels[c]);
  return out;
}

bool same_classes(const GestureModel& model, const LabelledDataset& data) { return model.classes == data.classes; }

}  // namespace

TrainingResult train_gesture_model(const LabelledDataset& data, const TrainRecipe& recipe, const GestureModel* init,
                                   const EpochCallback& on_epoch) {
  recipe.validate();
  const auto width = static_cast<std::size_t>(data.features.rows());
  if (init != nullptr) {
    if (init->feature_set != data.feature_set) {
      throw std::invalid_argument("fine-tuning: the model's feature set is '" + init->feature_set +
                                  "', the data's '" + data.feature_set + "'");
    }
    if (!same_classes(*init, data)) throw std::invalid_argument("fine-tuning: the model's classes differ from the data's");
    if (init->input_size() != width) throw std::invalid_argument("fine-tuning: the model's input width differs");
  }
  if (data.classes.size() < 2) throw std::invalid_argument("training needs at least two classes");

  SeededRandom random(recipe.seed);
  const DataSplit split = stratified_split(data.labels, data.classes.size(), recipe.validation_fraction, random);
  if (split.train.empty() || split.validation.empty()) {
    throw std::invalid_argument("training needs at least one training and one validation frame; have " +
                                std::to_string(data.frames()) + " frames");
  }

  Eigen::VectorXf mean, stddev;
  Layers layers;
  if (init != nullptr) {
    mean = init->mean;  // the layers were fitted to this normalisation: keep it
    stddev = init->stddev;
    layers = trainable_layers<float>(init->mlp.layers());
  } else {
    fit_normalization(data.features, split.train, recipe.std_floor, mean, stddev);
    layers = trainable_layers<float>(initial_layers(width, recipe.hidden, data.classes.size(), random));
  }
  check_trainable(layers);

  const Eigen::MatrixXf train_x = normalized_columns(data.features, split.train, mean, stddev);
  const Eigen::MatrixXf validation_x = normalized_columns(data.features, split.validation, mean, stddev);
  const std::vector<int> train_y = labels_of(data.labels, split.train);
  const std::vector<int> validation_y = labels_of(data.labels, split.validation);

  TrainingResult result(GestureModel(data.feature_set, mean, stddev, data.classes, Mlp(dense_layers(layers))));
  result.train_frames = split.train.size();
  result.validation_frames = split.validation.size();

  Backprop<float> backprop;
  Adam adam(layers, recipe);
  Layers gradients;
  Layers best_layers = layers;
  double best_loss = std::numeric_limits<double>::infinity();
  int epochs_without_improvement = 0;
  const auto batch = static_cast<std::size_t>(recipe.batch_size);
  std::vector<std::size_t> order(train_y.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  Eigen::MatrixXf batch_x(static_cast<Eigen::Index>(width), static_cast<Eigen::Index>(batch));
  std::vector<int> batch_y;
  const auto start = std::chrono::steady_clock::now();

  for (int epoch = 1; epoch <= recipe.epochs; ++epoch) {
    random.shuffle(order);
    double loss_sum = 0.0;
    long correct = 0;
    for (std::size_t first = 0; first < order.size(); first += batch) {
      const std::size_t n = std::min(batch, order.size() - first);
      if (static_cast<std::size_t>(batch_x.cols()) != n) batch_x.resize(static_cast<Eigen::Index>(width), static_cast<Eigen::Index>(n));
      batch_y.resize(n);
      for (std::size_t j = 0; j < n; ++j) {
        batch_x.col(static_cast<Eigen::Index>(j)) = train_x.col(static_cast<Eigen::Index>(order[first + j]));
        batch_y[j] = train_y[order[first + j]];
      }
      const float loss = backprop.loss_and_gradients(layers, batch_x, batch_y, gradients, &correct);
      loss_sum += static_cast<double>(loss) * static_cast<double>(n);
      adam.step(layers, gradients);
    }
    long validation_correct = 0;
    const double validation_loss = backprop.loss(layers, validation_x, validation_y, &validation_correct);

    EpochRecord record;
    record.epoch = epoch;
    record.train_loss = loss_sum / static_cast<double>(order.size());
    record.train_accuracy = static_cast<double>(correct) / static_cast<double>(order.size());
    record.validation_loss = validation_loss;
    record.validation_accuracy = static_cast<double>(validation_correct) / static_cast<double>(validation_y.size());
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.history.push_back(record);
    if (on_epoch) on_epoch(record);

    if (!std::isfinite(record.train_loss) || !std::isfinite(validation_loss)) {
      result.diverged = true;
      break;
    }
    if (validation_loss < best_loss) {
      best_loss = validation_loss;
      best_layers = layers;
      result.best_epoch = epoch;
      epochs_without_improvement = 0;
    } else if (recipe.patience > 0 && ++epochs_without_improvement >= recipe.patience) {
      result.stopped_early = epoch < recipe.epochs;
      break;
    }
  }
  if (result.best_epoch == 0) {
    throw std::invalid_argument("training diverged in its first epoch (the loss is not finite): lower the learning rate");
  }

  GestureModel model(data.feature_set, mean, stddev, data.classes, Mlp(dense_layers(best_layers)));
  // The kept weights through the live path (GestureModel::predict), not the batch arithmetic.
  ConfusionMatrix confusion(data.classes.size());
  std::vector<float> probabilities(data.classes.size());
  for (std::size_t c : split.validation) {
    model.predict(data.features.col(static_cast<Eigen::Index>(c)).data(), probabilities.data());
    const auto predicted = static_cast<int>(std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin());
    confusion.add(data.labels[c], predicted);
  }
  result.validation = classification_report(confusion, data.classes);
  result.validation_loss = best_loss;

  nlohmann::json validation = report_to_json(result.validation);
  validation["loss"] = best_loss;
  nlohmann::json metadata = {{"trainer", "handloco train"},
                             {"feature_set", data.feature_set},
                             {"data", data.summary()},
                             {"recipe", recipe.to_json()},
                             {"split", {{"train", split.train.size()}, {"validation", split.validation.size()}}},
                             {"best_epoch", result.best_epoch},
                             {"epochs_run", result.history.size()},
                             {"stopped_early", result.stopped_early},
                             {"diverged", result.diverged},
                             {"validation", validation}};
  if (init != nullptr) {
    metadata["fine_tuned"] = init->metadata;
    metadata["recipe"].erase("hidden");
    metadata["recipe"]["hidden_from_init_model"] = true;
  }
  model.metadata = std::move(metadata);
  result.model = std::move(model);
  return result;
}

}  // namespace handloco
