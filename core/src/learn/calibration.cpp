#include "handloco/learn/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace handloco {

CalibrationCounter::CalibrationCounter(int bins) {
  if (bins < 1) throw std::invalid_argument("calibration: at least one bin, got " + std::to_string(bins));
  const auto n = static_cast<std::size_t>(bins);
  frames_.assign(n, 0);
  correct_.assign(n, 0);
  confidence_sum_.assign(n, 0.0);
}

void CalibrationCounter::add(double confidence, bool correct) {
  if (!(confidence >= 0.0 && confidence <= 1.0)) {
    throw std::invalid_argument("calibration: a confidence must lie in [0, 1], got " + std::to_string(confidence));
  }
  const auto n = frames_.size();
  const auto bin = std::min(static_cast<std::size_t>(confidence * static_cast<double>(n)), n - 1);
  ++frames_[bin];
  if (correct) ++correct_[bin];
  confidence_sum_[bin] += confidence;
}

Calibration CalibrationCounter::result() const {
  Calibration out;
  const auto n = frames_.size();
  for (std::size_t b = 0; b < n; ++b) {
    ReliabilityBin bin;
    bin.lower = static_cast<double>(b) / static_cast<double>(n);
    bin.upper = static_cast<double>(b + 1) / static_cast<double>(n);
    bin.frames = frames_[b];
    if (bin.frames > 0) {
      bin.mean_confidence = confidence_sum_[b] / static_cast<double>(bin.frames);
      bin.accuracy = static_cast<double>(correct_[b]) / static_cast<double>(bin.frames);
    }
    out.frames += bin.frames;
    out.bins.push_back(bin);
  }
  for (const ReliabilityBin& bin : out.bins) {
    if (bin.frames == 0) continue;
    const double gap = std::abs(bin.accuracy - bin.mean_confidence);
    out.ece += gap * static_cast<double>(bin.frames) / static_cast<double>(out.frames);
    out.mce = std::max(out.mce, gap);
  }
  return out;
}

nlohmann::json calibration_to_json(const Calibration& calibration) {
  nlohmann::json bins = nlohmann::json::array();
  for (const ReliabilityBin& bin : calibration.bins) {
    bins.push_back({{"lower", bin.lower},
                    {"upper", bin.upper},
                    {"frames", bin.frames},
                    {"mean_confidence", bin.mean_confidence},
                    {"accuracy", bin.accuracy}});
  }
  return {{"ece", calibration.ece}, {"mce", calibration.mce}, {"frames", calibration.frames}, {"bins", bins}};
}

std::string format_calibration(const Calibration& calibration) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4);
  out << "calibration (top-class confidence, " << calibration.bins.size() << " bins): ECE " << calibration.ece
      << ", MCE " << calibration.mce << '\n'
      << "  confidence       frames  mean conf.  accuracy\n";
  for (const ReliabilityBin& bin : calibration.bins) {
    if (bin.frames == 0) continue;
    out << std::setprecision(2) << "  [" << bin.lower << ", " << bin.upper << (bin.upper >= 1.0 ? ']' : ')')
        << std::setprecision(4) << std::setw(10) << bin.frames << std::setw(12) << bin.mean_confidence
        << std::setw(10) << bin.accuracy << '\n';
  }
  return out.str();
}

}  // namespace handloco
