#pragma once
// Rows as the synthesizer writes them: timing, metadata and precision.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "handloco/io/capture.hpp"
#include "handloco/synth/gestures.hpp"

namespace handloco::synth {

// Frame k's time at `rate_hz`, ns from the start: round(k * 1e9 / rate), so
// any rate keeps exact, drift-free timestamps.
inline std::int64_t frame_time_ns(std::int64_t k, double rate_hz) {
  return std::llround(static_cast<double>(k) * 1e9 / rate_hz);
}

// `# space: stage`, `# units: m`, `# labels: fist,pointing,unknown,excluded`,
// the given source text, and `# synth_*` keys with what made the file.
CaptureMetadata synth_metadata(const std::string& source,
                               const std::vector<std::pair<std::string, std::string>>& settings);

// Rounds what goes into the file: positions and radii to 0.1 mm, quaternion
// components to 1e-5 (a few thousandths of a degree; |q| stays within 2e-5
// of 1). Far below tracker noise, and it keeps captures about a third
// smaller than full float precision would.
void round_for_capture(CaptureRow& row);

// Receives each synthesized row in file order, with the family that made it
// (nullopt for a lost hand).
using RowSink = std::function<void(const CaptureRow& row, std::optional<Family> family)>;

struct CaptureCounts {
  std::int64_t rows = 0;
  std::map<std::string, std::int64_t> by_label;
};

// Runs `generate` with a sink that rounds each row (round_for_capture) and
// writes it through CaptureWriter (<path>.partial, renamed on success). On an
// exception the .partial is removed: a synthetic capture is made again, not
// recovered.
CaptureCounts write_synth_capture(const std::filesystem::path& path, const CaptureMetadata& metadata,
                                  const std::function<void(const RowSink&)>& generate);

}  // namespace handloco::synth
