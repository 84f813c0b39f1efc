#pragma once
// What `handloco replay` reports in summary.json: time per mode, mode switches,
// where the capture carries labels accuracy and the confusion matrix, and the
// stable-gesture and comfort measures (docs/comfort.md defines each):
//   activation_latency_ms {median, p95}, false_activations_per_min,
//   mode_flicker_per_s     label-based, for the applied mode; the same for the
//                          raw per-frame (argmax) mode under "gesture_metrics"
//   max_linear_speed_mps   the pivot's (head's) world speed from consecutive
//   max_angular_speed_dps  displayed views, over distinct timestamps
//   translation_jitter_mm  RMS of the view position's second difference over
//                          runs of three frames inside one translation engagement
//   collision_limited_frames  frames whose view collision or tether changed
//   collisions             collision events: each run of consecutive
//                          collision-limited frames counts once
//   min_clearance_m        the smallest eye-to-map distance seen (null: no map)
// and the operator measures:
//   arm_raised_s           seconds with StepResult::arm_raised (a mode engaged,
//                          the wrist above the head minus 0.2 m: "gorilla arm"),
//                          each interval credited to the frame that starts it,
//                          as seconds_per_mode is
//   false_activations      the count behind false_activations_per_min (null
//                          without gesture labels, like the other label-based keys)
//   homes                  frames on which the home gesture fired
//   teleports              frames on which a teleport landed the eye
//   ground_followed_frames frames whose eye height followed the floor (locomotion.ground)
//   orbit_targets          targets turned about (rotation_pivot pointed): each
//                          new picked point counts once, a glitch inside its
//                          engagement does not count it again

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "handloco/replay/gesture_metrics.hpp"
#include "handloco/pipe/pipeline.hpp"

namespace handloco {

class ReplayMetrics {
 public:
  explicit ReplayMetrics(std::vector<std::string> class_names);

  // `label` is the index of the frame's true class, or nullopt when unlabelled
  // or excluded; `kind` is the label for the gesture measures. Frames labelled
  // `excluded` are also counted with add_excluded().
  void add(std::int64_t t_ns, const StepResult& step, std::optional<int> label, LabelKind kind);
  void add(std::int64_t t_ns, const StepResult& step, std::optional<int> label) {
    add(t_ns, step, label, LabelKind::None);
  }
  void add_excluded() { ++excluded_; }
  // Latencies from these exact onsets instead of label stretches (before the first add()).
  void set_onsets(const std::vector<GestureOnset>& onsets) {
    applied_.set_onsets(onsets);
    raw_.set_onsets(onsets);
    onsets_given_ = true;
  }

  nlohmann::json summary() const;

 private:
  void add_motion(std::int64_t t_ns, const StepResult& step);

  std::vector<std::string> class_names_;
  std::size_t frames_ = 0;
  std::size_t classified_ = 0;
  std::array<std::size_t, 4> unclassified_{};  // by FeatureStatus
  std::array<double, 3> seconds_per_mode_{};
  std::size_t mode_switches_ = 0;
  double arm_raised_s_ = 0.0;
  bool previous_arm_raised_ = false;
  std::size_t homes_ = 0;
  std::size_t teleports_ = 0;
  std::size_t ground_frames_ = 0;
  std::size_t orbit_targets_ = 0;
  std::optional<Eigen::Vector3d> last_orbit_target_;
  std::optional<std::int64_t> previous_t_ns_;
  Mode previous_mode_ = Mode::Fixed;
  std::int64_t first_t_ns_ = 0;
  std::size_t excluded_ = 0;
  std::size_t labelled_ = 0;
  std::size_t labelled_unclassified_ = 0;
  std::size_t correct_ = 0;
  std::vector<std::vector<std::size_t>> confusion_;  // rows: true class, columns: predicted
  // Stable gestures: the applied mode and the raw per-frame mode.
  GestureMetrics applied_;
  GestureMetrics raw_;
  bool any_gesture_label_ = false;
  bool onsets_given_ = false;
  // Motion: the last view at an earlier timestamp, speeds and jitter.
  std::optional<std::int64_t> motion_t_ns_;
  Pose motion_view_;
  double max_linear_speed_mps_ = 0.0;
  double max_angular_speed_dps_ = 0.0;
  double max_vignette_ = 0.0;
  std::size_t comfort_limited_frames_ = 0;
  std::size_t collision_limited_frames_ = 0;
  std::size_t collisions_ = 0;  // runs of collision-limited frames
  bool previous_collision_limited_ = false;
  std::optional<double> min_clearance_m_;  // nullopt: no collision map
  std::size_t reanchors_ = 0;
  std::size_t translation_run_ = 0;  // consecutive translation frames without an onset
  Eigen::Vector3d p1_ = Eigen::Vector3d::Zero(), p2_ = Eigen::Vector3d::Zero();  // the last two positions
  double jitter_sum_sq_mm_ = 0.0;
  std::size_t jitter_samples_ = 0;
};

}  // namespace handloco
