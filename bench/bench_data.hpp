#pragma once
// The benchmarks' data set: 4,312 labelled frames (the size of the reference's
// private set), from the hand-pose synthesizer (synth/frames.hpp: every
// gesture family, both hands, tracker noise) or, with BenchSource::StickHands,
// from the noisy stick hands of tests/core/noisy_stick_hands.hpp. Written as a
// capture so that `handloco train` and the benchmarks read the same file, and
// as a feature table (split, label, 168 paper168 features) for the PyTorch
// peer, with the split the trainer itself draws from the seed.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "handloco/learn/dataset.hpp"

namespace handloco::bench {

inline constexpr std::size_t kReferenceFrames = 4312;
inline constexpr std::uint64_t kDataSeed = 4312;

enum class BenchSource { Synthesizer, StickHands };

// The capture: `frames` rows, each labelled fist, pointing or unknown (the
// synthesizer's `excluded` rows and frames the features cannot use are left
// out, so every row is a training frame).
void write_bench_capture(const std::filesystem::path& path, BenchSource source = BenchSource::Synthesizer,
                         std::size_t frames = kReferenceFrames, std::uint64_t seed = kDataSeed);

LabelledDataset load_bench_dataset(const std::filesystem::path& capture);

// "split,label,f0,...,f167" with split "train" or "validation" as
// stratified_split(labels, classes, validation_fraction, SeededRandom(seed))
// gives it, i.e. what train_gesture_model uses with that seed.
void write_feature_table(const LabelledDataset& data, const std::filesystem::path& path, double validation_fraction,
                         std::uint64_t seed);

}  // namespace handloco::bench
