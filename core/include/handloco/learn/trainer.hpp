#pragma once
// The reference training recipe for the gesture MLP (handloco train):
//   - stratified split: per class, a seeded shuffle puts round(fraction x n_c)
//     frames into validation (at least 1 and at most n_c - 1 when n_c >= 2);
//   - input normalisation from the training split: mean and population std per
//     feature, the std floored at `std_floor` so a constant input (paper168's
//     14 fixed WristRoot / ForearmStub values) becomes 0, not 0/0;
//   - MLP in -> hidden... -> classes, ReLU hidden layers, softmax output,
//     categorical cross-entropy;
//   - init: He-uniform (U(+-sqrt(6/fan_in))) for ReLU layers, Glorot-uniform
//     (U(+-sqrt(6/(fan_in+fan_out)))) for the softmax layer, zero biases;
//   - Adam (PyTorch's form: bias-corrected step lr/(1-b1^t), denominator
//     sqrt(v)/sqrt(1-b2^t) + epsilon), mini-batches of `batch_size` in a fresh
//     seeded order every epoch, the last batch smaller;
//   - after each epoch: train loss/accuracy = the means over that epoch's
//     batches (as Keras reports them), validation loss/accuracy on the whole
//     validation split;
//   - early stopping: stop after `patience` epochs without a lower validation
//     loss (patience 0: never stop early) and keep the weights of the best epoch.
// Deterministic: one std::mt19937_64 seeded with `seed` drives split, init and
// shuffles through our own integer and uniform mappings (the standard
// library's distributions differ between implementations; drawing uses only
// sqrt, which IEEE rounds exactly), and the arithmetic runs single-threaded in
// a fixed order, so the same seed and data give a byte-identical model file
// with the same build. (Across compilers, CPUs or libm versions exp/log and
// Eigen's kernels may round differently: the draws agree, the weights need not.)

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "handloco/learn/dataset.hpp"
#include "handloco/learn/metrics.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco {

struct TrainRecipe {
  std::vector<int> hidden{128, 64};  // ignored when fine-tuning (the model's own)
  int epochs = 100;
  int batch_size = 32;
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;  // PyTorch's Adam default
  int patience = 10;
  double validation_fraction = 0.2;
  std::uint64_t seed = 1;
  double std_floor = 1e-3;  // features are metres and quaternion components: 1 mm / 0.001

  // Throws std::invalid_argument for a value outside its range (names the field).
  void validate() const;
  nlohmann::json to_json() const;
};

// Portable seeded randomness: mt19937_64's sequence is fixed by the standard;
// the mappings below are ours.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t next() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n >= 1, without modulo bias.
  std::uint64_t below(std::uint64_t n);
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<std::size_t>(below(i))]);
  }

 private:
  std::mt19937_64 engine_;
};

struct DataSplit {
  std::vector<std::size_t> train;       // column indices, ascending
  std::vector<std::size_t> validation;  // column indices, ascending
};

// Throws std::invalid_argument unless 0 < validation_fraction < 1 and every label is in [0, classes).
DataSplit stratified_split(std::span<const int> labels, std::size_t classes, double validation_fraction,
                           SeededRandom& random);

// Mean and floored population std of the given columns (accumulated in double).
void fit_normalization(const Eigen::MatrixXf& features, std::span<const std::size_t> columns, double std_floor,
                       Eigen::VectorXf& mean, Eigen::VectorXf& stddev);

// Fresh layers inputs -> hidden... -> outputs, initialised as described above.
std::vector<DenseLayer> initial_layers(std::size_t inputs, const std::vector<int>& hidden, std::size_t outputs,
                                       SeededRandom& random);

struct EpochRecord {
  int epoch = 0;  // 1-based
  double train_loss = 0.0;
  double train_accuracy = 0.0;
  double validation_loss = 0.0;
  double validation_accuracy = 0.0;
  double seconds = 0.0;  // since training started
};

struct TrainingResult {
  explicit TrainingResult(GestureModel trained) : model(std::move(trained)) {}

  GestureModel model;  // the best epoch's weights; metadata filled (see train_gesture_model)
  std::vector<EpochRecord> history;
  int best_epoch = 0;
  bool stopped_early = false;
  bool diverged = false;  // a loss became non-finite; the best earlier epoch was kept
  std::size_t train_frames = 0;
  std::size_t validation_frames = 0;
  double validation_loss = 0.0;       // of the kept weights
  ClassificationReport validation;    // of the kept weights, through GestureModel::predict
};

using EpochCallback = std::function<void(const EpochRecord&)>;

// Trains on `data` with `recipe`. With `init`, fine-tunes a copy of it: its
// layers, normalisation, feature set and classes are kept (they must match the
// data's, else std::invalid_argument), and recipe.hidden is ignored.
// The model's metadata: {"trainer", "feature_set", "data": data.summary(), "recipe",
// "split": {"train", "validation"}, "best_epoch", "epochs_run", "stopped_early",
// "validation": report + "loss"}, plus "fine_tuned" (the init model's metadata)
// when fine-tuning; nothing time-dependent, so the file is reproducible.
// Throws std::invalid_argument for an invalid recipe, too few frames (the split
// needs at least one training and one validation frame) or a divergence
// before any epoch finished.
TrainingResult train_gesture_model(const LabelledDataset& data, const TrainRecipe& recipe,
                                   const GestureModel* init = nullptr, const EpochCallback& on_epoch = {});

}  // namespace handloco
