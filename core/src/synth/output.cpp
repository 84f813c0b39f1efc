// Metadata and precision of synthesized captures (output.hpp).

#include "handloco/synth/output.hpp"

#include <system_error>

#include "handloco/io/capture_writer.hpp"

namespace handloco::synth {

namespace {

// The float nearest to v rounded to `decimals` places, computed in double so
// that the float's shortest text form (what CaptureWriter writes) is that
// short decimal, not 0.77484995 for 0.77485.
float round_to(float v, double scale) { return static_cast<float>(std::round(static_cast<double>(v) * scale) / scale); }

}  // namespace

CaptureMetadata synth_metadata(const std::string& source,
                               const std::vector<std::pair<std::string, std::string>>& settings) {
  CaptureMetadata m;
  m.source = source;
  m.space = "stage";
  m.units = "m";
  m.labels = std::vector<std::string>{"fist", "pointing", "unknown", "excluded"};
  for (const auto& [key, value] : settings) m.extra.emplace_back("synth_" + key, value);
  return m;
}

void round_for_capture(CaptureRow& row) {
  for (JointPose& j : row.frame.joints) {
    for (int i = 0; i < 3; ++i) j.position[i] = round_to(j.position[i], 1e4);
    for (int i = 0; i < 4; ++i) j.orientation.coeffs()[i] = round_to(j.orientation.coeffs()[i], 1e5);
    if (!std::isnan(j.radius)) j.radius = round_to(j.radius, 1e4);
  }
  if (row.head) {
    for (int i = 0; i < 3; ++i) row.head->position[i] = std::round(row.head->position[i] * 1e4) / 1e4;
    for (int i = 0; i < 4; ++i) row.head->orientation.coeffs()[i] = std::round(row.head->orientation.coeffs()[i] * 1e5) / 1e5;
  }
}

CaptureCounts write_synth_capture(const std::filesystem::path& path, const CaptureMetadata& metadata,
                                  const std::function<void(const RowSink&)>& generate) {
  CaptureCounts counts;
  bool created = false;
  try {
    CaptureWriter writer(path, metadata);
    created = true;
    generate([&](const CaptureRow& row, std::optional<Family>) {
      CaptureRow rounded = row;
      round_for_capture(rounded);
      writer.write(rounded);
      ++counts.by_label[rounded.label];
      ++counts.rows;
    });
    writer.commit();
  } catch (...) {
    if (created) {
      std::error_code ignored;
      std::filesystem::remove(CaptureWriter::partial_path_for(path), ignored);
    }
    throw;
  }
  return counts;
}

}  // namespace handloco::synth
