#include "handloco/learn/operating_point.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace handloco {

namespace {

constexpr std::size_t kFistColumn = 0;
constexpr std::size_t kPointingColumn = 1;
constexpr std::size_t kNoneColumn = 2;

double share(std::int64_t part, std::int64_t whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

}  // namespace

double OperatingPoint::false_motion_rate() const { return share(false_motions, still_frames); }
double OperatingPoint::miss_rate() const { return share(misses, motion_frames); }

OperatingPointCounter::OperatingPointCounter(std::vector<std::string> classes, int fist, int pointing,
                                             double enter_probability)
    : fist_(fist), pointing_(pointing) {
  const auto n = static_cast<int>(classes.size());
  if (fist < 0 || fist >= n || pointing < 0 || pointing >= n || fist == pointing) {
    throw std::invalid_argument("operating point: fist (" + std::to_string(fist) + ") and pointing (" +
                                std::to_string(pointing) + ") must be two different classes of " +
                                std::to_string(n));
  }
  if (!(enter_probability > 0.0 && enter_probability <= 1.0)) {
    throw std::invalid_argument("operating point: the enter probability must lie in (0, 1], got " +
                                std::to_string(enter_probability));
  }
  point_.enter_probability = enter_probability;
  point_.outcomes.assign(classes.size(), {0, 0, 0});
  point_.classes = std::move(classes);
}

void OperatingPointCounter::add(int truth, std::span<const float> probabilities) {
  const std::size_t n = point_.classes.size();
  if (probabilities.size() != n) {
    throw std::invalid_argument("operating point: " + std::to_string(probabilities.size()) +
                                " probabilities for " + std::to_string(n) + " classes");
  }
  if (truth < 0 || static_cast<std::size_t>(truth) >= n) {
    throw std::invalid_argument("operating point: true class " + std::to_string(truth) + " outside the " +
                                std::to_string(n) + " classes");
  }
  const double threshold = point_.enter_probability;
  const float p_fist = probabilities[static_cast<std::size_t>(fist_)];
  const float p_pointing = probabilities[static_cast<std::size_t>(pointing_)];
  const bool fist_passes = p_fist >= threshold;
  const bool pointing_passes = p_pointing >= threshold;
  std::size_t outcome = kNoneColumn;
  if (fist_passes && (!pointing_passes || p_fist >= p_pointing)) {
    outcome = kFistColumn;
  } else if (pointing_passes) {
    outcome = kPointingColumn;
  }
  ++point_.outcomes[static_cast<std::size_t>(truth)][outcome];

  const bool motion_truth = truth == fist_ || truth == pointing_;
  if (!motion_truth) {
    ++point_.still_frames;
    if (outcome != kNoneColumn) ++point_.false_motions;
    return;
  }
  ++point_.motion_frames;
  const std::size_t own = truth == fist_ ? kFistColumn : kPointingColumn;
  if (outcome != own) ++point_.misses;
  if (outcome != own && outcome != kNoneColumn) ++point_.wrong_motions;
}

nlohmann::json operating_point_to_json(const OperatingPoint& point) {
  nlohmann::json rows = nlohmann::json::object();
  for (std::size_t c = 0; c < point.classes.size(); ++c) rows[point.classes[c]] = point.outcomes[c];
  return {{"enter_probability", point.enter_probability},
          {"false_motions", point.false_motions},
          {"still_frames", point.still_frames},
          {"false_motion_rate", point.false_motion_rate()},
          {"misses", point.misses},
          {"motion_frames", point.motion_frames},
          {"miss_rate", point.miss_rate()},
          {"wrong_motions", point.wrong_motions},
          {"outcomes", {{"columns", OperatingPoint::kOutcomes}, {"rows", rows}}}};
}

std::string format_operating_point(const OperatingPoint& point) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  out << "at the filter's enter probability " << point.enter_probability
      << " (per frame, before dwell and hysteresis):\n"
      << "  false motions " << point.false_motions << " of " << point.still_frames << " still frames ("
      << 100.0 * point.false_motion_rate() << " %), misses " << point.misses << " of " << point.motion_frames
      << " motion frames (" << 100.0 * point.miss_rate() << " %), wrong motions " << point.wrong_motions << '\n';
  out << "  " << std::left << std::setw(14) << "true \\ starts" << std::right;
  for (const char* outcome : OperatingPoint::kOutcomes) out << std::setw(10) << outcome;
  out << '\n';
  for (std::size_t c = 0; c < point.classes.size(); ++c) {
    out << "  " << std::left << std::setw(14) << point.classes[c] << std::right;
    for (std::int64_t n : point.outcomes[c]) out << std::setw(10) << n;
    out << '\n';
  }
  return out.str();
}

}  // namespace handloco
