// handloco_bench_data DIR [--stick]: writes DIR/bench.capture.csv (4,312
// labelled frames from the synthesizer, or noisy stick hands with --stick) and
// DIR/bench.features.csv (the PyTorch peer's input, same frames and split).

#include <cstdio>
#include <exception>
#include <string>

#include "bench_data.hpp"
#include "handloco/learn/trainer.hpp"

int main(int argc, char** argv) {
  using namespace handloco;
  const bool stick = argc == 3 && std::string(argv[2]) == "--stick";
  if (argc != 2 && !stick) {
    std::fprintf(stderr, "usage: handloco_bench_data DIR [--stick]\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    bench::write_bench_capture(dir / "bench.capture.csv",
                               stick ? bench::BenchSource::StickHands : bench::BenchSource::Synthesizer);
    const LabelledDataset data = bench::load_bench_dataset(dir / "bench.capture.csv");
    const TrainRecipe recipe;  // the reference recipe: its fraction and seed give the split
    bench::write_feature_table(data, dir / "bench.features.csv", recipe.validation_fraction, recipe.seed);
    std::printf("handloco_bench_data: %s -> %s, %s\n", describe(data).c_str(),
                (dir / "bench.capture.csv").c_str(), (dir / "bench.features.csv").c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handloco_bench_data: %s\n", e.what());
    return 1;
  }
}
