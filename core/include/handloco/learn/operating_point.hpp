#pragma once
// What a model does at the gesture filter's threshold, not at argmax: a motion
// class (fist -> translation, pointing -> rotation) starts motion only when its
// probability reaches the filter's enter_probability (0.9 by default). Per
// frame, the motion it would start is the motion class with the highest
// probability among those at or above the threshold, or none.
//
// The result is a confusion matrix with the true classes as rows and the three
// outcomes fist / pointing / none as columns, and what an operator feels of it:
//   false motions  frames of a still class (unknown, or any class that is not
//                  fist or pointing) that would start a motion;
//   misses         frames of a motion class whose own class stays below the
//                  threshold (none, or the other motion);
//   wrong motions  frames of a motion class that would start the other motion.
// These are per frame, before the filter's dwell and hysteresis, which act
// over time (`handloco replay` measures them on a recording): the dwell only
// removes motion, so over short glitches this bounds false motions from above.

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace handloco {

struct OperatingPoint {
  static constexpr std::array<const char*, 3> kOutcomes{"fist", "pointing", "none"};

  double enter_probability = 0.0;
  std::vector<std::string> classes;
  std::vector<std::array<std::int64_t, 3>> outcomes;  // [true class][fist, pointing, none]
  std::int64_t still_frames = 0;
  std::int64_t false_motions = 0;
  std::int64_t motion_frames = 0;
  std::int64_t misses = 0;
  std::int64_t wrong_motions = 0;

  double false_motion_rate() const;  // false_motions / still_frames (0 without still frames)
  double miss_rate() const;          // misses / motion_frames (0 without motion frames)
};

class OperatingPointCounter {
 public:
  // `fist` and `pointing`: the motion classes' indices in `classes`. Throws
  // std::invalid_argument for an index outside `classes`, the same index
  // twice, or an enter probability outside (0, 1].
  OperatingPointCounter(std::vector<std::string> classes, int fist, int pointing, double enter_probability);

  // One frame: its true class and the model's probabilities (one per class;
  // std::invalid_argument otherwise, or for a truth outside the classes).
  void add(int truth, std::span<const float> probabilities);

  const OperatingPoint& result() const { return point_; }

 private:
  int fist_;
  int pointing_;
  OperatingPoint point_;
};

// {"enter_probability", "false_motions", "still_frames", "false_motion_rate",
//  "misses", "motion_frames", "miss_rate", "wrong_motions",
//  "outcomes": {"columns": [fist, pointing, none], "rows": {class: [n, n, n]}}}
nlohmann::json operating_point_to_json(const OperatingPoint& point);

// A few lines for a terminal: the rates, then the outcome table.
std::string format_operating_point(const OperatingPoint& point);

}  // namespace handloco
