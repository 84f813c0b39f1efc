#pragma once
// How far a classifier's confidence can be trusted: the top class's probability
// against how often the top class is right, in equal-width confidence bins
// (Guo et al. 2017, "On Calibration of Modern Neural Networks"). The gesture
// filter acts on probabilities (enter at 0.9), so a model that says 0.99 and is
// right 80 % of the time starts motion it should not.
//
//   ECE  expected calibration error: the frame-weighted mean over the bins of
//        |accuracy - mean confidence| (0: calibrated);
//   MCE  maximum calibration error: the largest such gap of a bin with frames.
//
// Bin b of n covers [b/n, (b+1)/n); the last bin includes 1.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace handloco {

struct ReliabilityBin {
  double lower = 0.0;
  double upper = 0.0;
  std::int64_t frames = 0;
  double mean_confidence = 0.0;  // 0 for an empty bin
  double accuracy = 0.0;         // share of its frames whose top class was right; 0 for an empty bin
};

struct Calibration {
  std::vector<ReliabilityBin> bins;
  std::int64_t frames = 0;
  double ece = 0.0;
  double mce = 0.0;
};

class CalibrationCounter {
 public:
  static constexpr int kDefaultBins = 10;

  // Throws std::invalid_argument for fewer than one bin.
  explicit CalibrationCounter(int bins = kDefaultBins);

  // `confidence`: the top class's probability, in [0, 1] (std::invalid_argument
  // otherwise, NaN included); `correct`: whether the top class is the truth.
  void add(double confidence, bool correct);

  Calibration result() const;

 private:
  std::vector<std::int64_t> frames_;
  std::vector<std::int64_t> correct_;
  std::vector<double> confidence_sum_;
};

// {"ece", "mce", "frames", "bins": [{"lower", "upper", "frames", "mean_confidence", "accuracy"}]}
nlohmann::json calibration_to_json(const Calibration& calibration);

// A short table for a terminal: ECE and MCE, then one line per bin with frames.
std::string format_calibration(const Calibration& calibration);

}  // namespace handloco
