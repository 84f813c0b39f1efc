#include "bench_data.hpp"

#include <charconv>
#include <stdexcept>

#include "core/noisy_stick_hands.hpp"
#include "handloco/io/atomic_file.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/synth/frames.hpp"
#include "handloco/synth/output.hpp"
#include "handloco/learn/trainer.hpp"

namespace handloco::bench {

void write_bench_capture(const std::filesystem::path& path, BenchSource source, std::size_t frames,
                         std::uint64_t seed) {
  std::vector<CaptureRow> rows;
  CaptureMetadata metadata;
  if (source == BenchSource::StickHands) {
    rows = test::noisy_stick_rows((frames + 2) / 3, seed);
    metadata.source = "handloco bench: noisy stick hands (tests/core/noisy_stick_hands.hpp), seed " + std::to_string(seed);
  } else {
    synth::FrameSynthOptions options;
    options.seed = seed;
    options.frames = static_cast<std::int64_t>(frames);  // x 2 hands: room for the excluded rows
    const FeatureExtractor extractor("paper168");
    std::vector<float> features(extractor.width());
    synth::synthesize_frames(options, [&](const CaptureRow& row, std::optional<synth::Family>) {
      if (rows.size() >= frames || row.label.empty() || row.label == kExcludedRowLabel) return;
      CaptureRow kept = row;
      synth::round_for_capture(kept);  // as the synthesizer's own captures store it
      if (extractor.extract(kept.frame, features.data()) == FeatureStatus::Ok) rows.push_back(std::move(kept));
    });
    if (rows.size() < frames) throw std::runtime_error("the synthesizer gave too few labelled frames");
    metadata = synth::synth_metadata("handloco bench: synthesizer frames (every family, both hands), seed " +
                                         std::to_string(seed),
                                     {});
  }
  rows.resize(frames);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].frame.t_ns = static_cast<std::int64_t>(i) * 11'111'111LL;
  metadata.space = "stage";
  metadata.labels = default_gesture_classes();
  write_capture(path, metadata, rows);
}

LabelledDataset load_bench_dataset(const std::filesystem::path& capture) {
  const std::vector<std::filesystem::path> files{capture};
  return load_labelled_dataset(files, "paper168", default_gesture_classes());
}

void write_feature_table(const LabelledDataset& data, const std::filesystem::path& path, double validation_fraction,
                         std::uint64_t seed) {
  SeededRandom random(seed);
  const DataSplit split = stratified_split(data.labels, data.classes.size(), validation_fraction, random);
  std::vector<bool> is_validation(data.frames(), false);
  for (std::size_t c : split.validation) is_validation[c] = true;
  std::string text = "split,label";
  for (Eigen::Index i = 0; i < data.features.rows(); ++i) text += ",f" + std::to_string(i);
  text += '\n';
  char number[32];
  for (std::size_t c = 0; c < data.frames(); ++c) {
    text += is_validation[c] ? "validation," : "train,";
    text += data.classes[static_cast<std::size_t>(data.labels[c])];
    for (Eigen::Index i = 0; i < data.features.rows(); ++i) {
      // Shortest text that reads back to the same float: both sides see the same inputs.
      const auto end = std::to_chars(number, number + sizeof number, data.features(i, static_cast<Eigen::Index>(c))).ptr;
      text += ',';
      text.append(number, end);
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

}  // namespace handloco::bench
