#include "handloco/replay/replay_metrics.hpp"

#include <cmath>
#include <numbers>

namespace handloco {

ReplayMetrics::ReplayMetrics(std::vector<std::string> class_names)
    : class_names_(std::move(class_names)),
      confusion_(class_names_.size(), std::vector<std::size_t>(class_names_.size(), 0)) {}

void ReplayMetrics::add_motion(std::int64_t t_ns, const StepResult& step) {
  // Speeds between distinct timestamps: frames sharing a timestamp are one instant.
  const Pose& v = step.view;
  if (motion_t_ns_ && t_ns > *motion_t_ns_) {
    const double dt = static_cast<double>(t_ns - *motion_t_ns_) * 1e-9;
    const Eigen::Vector3d& p = step.pivot;
    const Eigen::Vector3d moved = (v.position + v.orientation * p) - (motion_view_.position + motion_view_.orientation * p);
    max_linear_speed_mps_ = std::max(max_linear_speed_mps_, moved.norm() / dt);
    const double turn = v.orientation.angularDistance(motion_view_.orientation);
    max_angular_speed_dps_ = std::max(max_angular_speed_dps_, turn / dt * 180.0 / std::numbers::pi);
  }
  if (!motion_t_ns_ || t_ns > *motion_t_ns_) {
    motion_t_ns_ = t_ns;
    motion_view_ = v;
  }
  max_vignette_ = std::max(max_vignette_, step.vignette);
  if (step.comfort_limited) ++comfort_limited_frames_;
  if (step.collision_limited) ++collision_limited_frames_;
  // One collision per contact: a run of limited frames is the view held against the map once.
  if (step.collision_limited && !previous_collision_limited_) ++collisions_;
  previous_collision_limited_ = step.collision_limited;
  if (step.clearance_m) min_clearance_m_ = std::min(min_clearance_m_.value_or(*step.clearance_m), *step.clearance_m);
  if (step.reanchored) ++reanchors_;
  // Jitter: the second difference of the view position inside one translation engagement.
  if (step.mode == Mode::Translation && !step.reanchored) {
    ++translation_run_;
  } else {
    translation_run_ = step.mode == Mode::Translation ? 1 : 0;
  }
  if (translation_run_ >= 3) {
    const double mm = (v.position - 2.0 * p1_ + p2_).norm() * 1e3;
    jitter_sum_sq_mm_ += mm * mm;
    ++jitter_samples_;
  }
  p2_ = p1_;
  p1_ = v.position;
}

void ReplayMetrics::add(std::int64_t t_ns, const StepResult& step, std::optional<int> label, LabelKind kind) {
  add_motion(t_ns, step);
  // The hand was usable for locomotion unless the quality gate held it.
  const bool usable = step.filter_state != FilterState::Gated;
  applied_.add(t_ns, kind, step.mode, usable);
  raw_.add(t_ns, kind, step.raw_mode, usable);
  if (kind == LabelKind::Fist || kind == LabelKind::Pointing || kind == LabelKind::Unknown) any_gesture_label_ = true;
  if (previous_t_ns_) {
    // The interval up to this frame belongs to the mode the previous frame set.
    const double dt = static_cast<double>(t_ns - *previous_t_ns_) * 1e-9;
    seconds_per_mode_[static_cast<std::size_t>(previous_mode_)] += dt;
    if (previous_arm_raised_) arm_raised_s_ += dt;
    if (step.mode != previous_mode_) ++mode_switches_;
  } else {
    first_t_ns_ = t_ns;
    if (step.mode != Mode::Fixed) ++mode_switches_;  // the session starts fixed
  }
  previous_t_ns_ = t_ns;
  previous_mode_ = step.mode;
  previous_arm_raised_ = step.arm_raised;
  if (step.homed) ++homes_;
  if (step.teleported) ++teleports_;
  if (step.ground_followed) ++ground_frames_;
  if (step.orbit_target && (!last_orbit_target_ || *last_orbit_target_ != *step.orbit_target)) {
    ++orbit_targets_;
    last_orbit_target_ = step.orbit_target;
  }
  ++frames_;
  if (step.classified) {
    ++classified_;
  } else {
    ++unclassified_[static_cast<std::size_t>(step.features)];
  }
  if (!label) return;
  ++labelled_;
  if (!step.classified) {
    ++labelled_unclassified_;
    return;
  }
  const auto truth = static_cast<std::size_t>(*label);
  const auto predicted = static_cast<std::size_t>(step.gesture);
  ++confusion_[truth][predicted];
  if (truth == predicted) ++correct_;
}

nlohmann::json ReplayMetrics::summary() const {
  nlohmann::json s;
  s["frames"] = frames_;
  s["frames_classified"] = classified_;
  s["frames_unclassified"] = {{"hand_inactive", unclassified_[static_cast<std::size_t>(FeatureStatus::HandInactive)]},
                              {"missing_joints", unclassified_[static_cast<std::size_t>(FeatureStatus::MissingJoints)]},
                              {"non_finite", unclassified_[static_cast<std::size_t>(FeatureStatus::NonFinite)]}};
  s["duration_s"] = previous_t_ns_ ? static_cast<double>(*previous_t_ns_ - first_t_ns_) * 1e-9 : 0.0;
  s["seconds_per_mode"] = {{"fixed", seconds_per_mode_[0]},
                           {"translation", seconds_per_mode_[1]},
                           {"rotation", seconds_per_mode_[2]}};
  s["mode_switches"] = mode_switches_;
  s["arm_raised_s"] = arm_raised_s_;
  s["homes"] = homes_;
  s["teleports"] = teleports_;
  s["ground_followed_frames"] = ground_frames_;
  s["orbit_targets"] = orbit_targets_;
  s["excluded_frames"] = excluded_;
  s["labelled_frames"] = labelled_;
  if (labelled_ > 0) {
    const std::size_t scored = labelled_ - labelled_unclassified_;
    nlohmann::json labels;
    labels["scored_frames"] = scored;
    labels["unclassified_frames"] = labelled_unclassified_;
    labels["accuracy"] = scored > 0 ? static_cast<double>(correct_) / static_cast<double>(scored) : 0.0;
    labels["classes"] = class_names_;
    labels["confusion"] = confusion_;
    labels["confusion_axes"] = "rows: true class, columns: predicted class";
    s["labels"] = labels;
  }

  // Stable gestures (label-based: null without labels) and comfort.
  const GestureMetricsSummary applied = applied_.summary();
  const auto number_or_null = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); };
  s["activation_latency_ms"] = {{"median", number_or_null(applied.latency_median_ms)},
                                {"p95", number_or_null(applied.latency_p95_ms)}};
  s["false_activations_per_min"] = number_or_null(applied.false_activations_per_min);
  // The count is label-based too: without gesture labels no frame is known to be a false one.
  s["false_activations"] = any_gesture_label_ ? nlohmann::json(applied.false_activations) : nlohmann::json();
  s["mode_flicker_per_s"] = number_or_null(applied.flicker_per_s);
  if (any_gesture_label_ || onsets_given_) {
    s["gesture_metrics"] = {{"applied", applied_.to_json()},
                            {"raw", raw_.to_json()},
                            {"latency_from", onsets_given_ ? "events onsets" : "label stretches"}};
  }
  s["max_linear_speed_mps"] = max_linear_speed_mps_;
  s["max_angular_speed_dps"] = max_angular_speed_dps_;
  s["max_vignette"] = max_vignette_;
  s["translation_jitter_mm"] = jitter_samples_ > 0 ? nlohmann::json(std::sqrt(jitter_sum_sq_mm_ / static_cast<double>(jitter_samples_))) : nlohmann::json();
  s["comfort_limited_frames"] = comfort_limited_frames_;
  s["collision_limited_frames"] = collision_limited_frames_;
  s["collisions"] = collisions_;
  s["min_clearance_m"] = min_clearance_m_ ? nlohmann::json(*min_clearance_m_) : nlohmann::json(nullptr);
  s["reanchors"] = reanchors_;
  return s;
}

}  // namespace handloco
