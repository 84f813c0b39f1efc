// handloco_bench: Google Benchmark timings of the per-frame path and of training.
//   handloco_bench [--data=CAPTURE] [Google Benchmark flags]
// Without --data, the 4,312-frame set of bench_data.hpp is generated into a
// temporary directory. bench/run-bench runs this and the PyTorch peer on the
// same file and prints the comparison.

#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "bench_data.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/pipe/interlock.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/learn/trainer.hpp"

namespace {

using namespace handloco;

std::filesystem::path g_data_path;

struct BenchData {
  LabelledDataset data;
  std::vector<HandFrame> frames;  // the labelled frames, raw, as the live path gets them
  GestureModel model;             // reference shape 168-128-64-3, seeded init (speed does not depend on weights)
};

GestureModel reference_shaped_model(const LabelledDataset& data) {
  SeededRandom random(1);
  Eigen::VectorXf mean, stddev;
  std::vector<std::size_t> all(data.frames());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  fit_normalization(data.features, all, 1e-3, mean, stddev);
  return GestureModel("paper168", mean, stddev, data.classes, Mlp(initial_layers(168, {128, 64}, 3, random)));
}

const BenchData& bench_data() {
  static const std::unique_ptr<BenchData> data = [] {
    LabelledDataset d = bench::load_bench_dataset(g_data_path);
    std::vector<HandFrame> frames;
    for (const CaptureRow& row : read_capture(g_data_path)) {
      if (!row.label.empty() && row.label != kExcludedRowLabel) frames.push_back(row.frame);
    }
    GestureModel model = reference_shaped_model(d);
    return std::make_unique<BenchData>(BenchData{std::move(d), std::move(frames), std::move(model)});
  }();
  return *data;
}

// ------------------------------------------------------------ per frame

// What the headset does every frame: HandFrame -> paper168 -> normalise -> MLP -> probabilities.
void BM_FeaturesAndInference(benchmark::State& state) {
  const BenchData& b = bench_data();
  const GestureModel model = b.model;  // own scratch
  const FeatureExtractor extractor("paper168");
  std::array<float, 168> features{};
  std::array<float, 3> probabilities{};
  std::size_t i = 0;
  for (auto _ : state) {
    const HandFrame& frame = b.frames[i];
    i = i + 1 == b.frames.size() ? 0 : i + 1;
    if (extractor.extract(frame, features.data()) == FeatureStatus::Ok) model.predict(features.data(), probabilities.data());
    benchmark::DoNotOptimize(probabilities.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FeaturesAndInference);

void BM_FeatureExtraction(benchmark::State& state) {
  const BenchData& b = bench_data();
  const FeatureExtractor extractor("paper168");
  std::array<float, 168> features{};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(extractor.extract(b.frames[i], features.data()));
    i = i + 1 == b.frames.size() ? 0 : i + 1;
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FeatureExtraction);

// The interlock's finger-state check on one raw frame (12 atan2 for the four long
// fingers' flexion, then the thresholds): what an onset costs beside the model
// (BM_FeaturesAndInference, the same frames, is the baseline in the same run).
void BM_InterlockVerdict(benchmark::State& state) {
  const BenchData& b = bench_data();
  InterlockParams params;
  params.enabled = true;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(interlock_verdict(b.frames[i], params));
    i = i + 1 == b.frames.size() ? 0 : i + 1;
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InterlockVerdict);

// GestureModel::predict alone (normalise + Mlp::forward), the part PyTorch's forward compares with.
void BM_Inference(benchmark::State& state) {
  const BenchData& b = bench_data();
  const GestureModel model = b.model;
  std::array<float, 3> probabilities{};
  Eigen::Index i = 0;
  const Eigen::Index n = b.data.features.cols();
  for (auto _ : state) {
    model.predict(b.data.features.col(i).data(), probabilities.data());
    i = i + 1 == n ? 0 : i + 1;
    benchmark::DoNotOptimize(probabilities.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Inference);

// ------------------------------------------------------------ throughput

// All 4,312 frames, extraction and inference frame by frame (offline replay / eval).
void BM_BatchFeaturesAndInference(benchmark::State& state) {
  const BenchData& b = bench_data();
  const GestureModel model = b.model;
  const FeatureExtractor extractor("paper168");
  std::array<float, 168> features{};
  std::array<float, 3> probabilities{};
  for (auto _ : state) {
    for (const HandFrame& frame : b.frames) {
      if (extractor.extract(frame, features.data()) == FeatureStatus::Ok) model.predict(features.data(), probabilities.data());
      benchmark::DoNotOptimize(probabilities.data());
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(b.frames.size()));
}
BENCHMARK(BM_BatchFeaturesAndInference)->Unit(benchmark::kMillisecond);

// Mlp::forward_batch over the normalised 168 x 4312 matrix.
void BM_BatchForward(benchmark::State& state) {
  const BenchData& b = bench_data();
  const Mlp mlp = b.model.mlp;
  const Eigen::MatrixXf x =
      ((b.data.features.colwise() - b.model.mean).array().colwise() / b.model.stddev.array()).matrix();
  Eigen::MatrixXf out;
  for (auto _ : state) {
    mlp.forward_batch(x, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * x.cols());
}
BENCHMARK(BM_BatchForward)->Unit(benchmark::kMillisecond);

// ------------------------------------------------------------ training

void report_training(benchmark::State& state, const TrainingResult& r) {
  state.counters["epochs"] = static_cast<double>(r.history.size());
  state.counters["best_epoch"] = r.best_epoch;
  state.counters["val_accuracy"] = r.validation.accuracy;
  state.counters["val_loss"] = r.validation_loss;
  state.counters["s_per_epoch"] = r.history.back().seconds / static_cast<double>(r.history.size());
}

// The reference recipe as `handloco train` runs it: up to 100 epochs, early stopping (patience 10).
void BM_TrainReferenceRecipe(benchmark::State& state) {
  const BenchData& b = bench_data();
  for (auto _ : state) {
    const TrainingResult r = train_gesture_model(b.data, TrainRecipe{});
    report_training(state, r);
  }
}
BENCHMARK(BM_TrainReferenceRecipe)->Unit(benchmark::kSecond)->Iterations(1);

// The same with early stopping off: exactly 100 epochs, equal work on both sides.
void BM_Train100Epochs(benchmark::State& state) {
  const BenchData& b = bench_data();
  TrainRecipe recipe;
  recipe.patience = 0;
  for (auto _ : state) {
    const TrainingResult r = train_gesture_model(b.data, recipe);
    report_training(state, r);
  }
}
BENCHMARK(BM_Train100Epochs)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::filesystem::path generated;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--data=", 7) == 0) {
      g_data_path = argv[i] + 7;
    } else {
      std::fprintf(stderr, "handloco_bench: unknown argument %s (only --data=CAPTURE and Google Benchmark flags)\n",
                   argv[i]);
      return 2;
    }
  }
  try {
    if (g_data_path.empty()) {
      generated = std::filesystem::temp_directory_path() / ("handloco_bench_" + std::to_string(getpid()));
      std::filesystem::create_directories(generated);
      g_data_path = generated / "bench.capture.csv";
      bench::write_bench_capture(g_data_path);
    }
    std::fprintf(stderr, "handloco_bench: data %s: %s\n", g_data_path.string().c_str(), describe(bench_data().data).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handloco_bench: %s\n", e.what());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (!generated.empty()) std::filesystem::remove_all(generated);
  return 0;
}
