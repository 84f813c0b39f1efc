// Choosing the gesture filter's parameters by measurement; see filter_sweep.hpp.

#include "handloco/replay/filter_sweep.hpp"

#include <algorithm>
#include <tuple>

#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/pipeline.hpp"

namespace handloco {

std::vector<LabelledSession> classify_captures(const std::vector<std::filesystem::path>& captures,
                                               const GestureModel& model_in, Hand hand,
                                               bool untracked_wrist_is_low_confidence,
                                               const std::vector<std::filesystem::path>& events,
                                               const InterlockParams& interlock) {
  if (!events.empty() && events.size() != captures.size()) {
    throw InputError(events.front().string(), 0,
                     "one events file per capture is needed: " + std::to_string(events.size()) + " events files for " +
                         std::to_string(captures.size()) + " captures");
  }
  GestureModel model = model_in;  // predict() uses the model's scratch
  const GestureClasses classes = GestureClasses::of(model, "model");
  const FeatureExtractor features(model.feature_set);
  std::vector<float> feature_buffer(features.width());
  std::vector<float> probabilities(model.classes.size());
  std::vector<LabelledSession> sessions;
  for (std::size_t c = 0; c < captures.size(); ++c) {
    const auto& path = captures[c];
    CaptureReader reader(path);
    LabelledSession labelled;
    labelled.interlock_dwell_ms = interlock.dwell_ms;
    if (!events.empty()) labelled.onsets = read_gesture_onsets(events[c], hand);
    std::vector<LabelledEvidence>& session = labelled.frames;
    CaptureRow row;
    while (reader.next(row)) {
      if (row.frame.hand != hand) continue;
      LabelledEvidence e;
      if (auto kind = label_kind_from_name(row.label)) {
        e.label = *kind;
      } else if (model.class_index(row.label) >= 0) {
        e.label = LabelKind::Unknown;
      } else {
        throw InputError(path.string(), reader.line(),
                         "label '" + row.label + "' is neither one of the model's classes nor 'excluded'");
      }
      GestureEvidence& g = e.evidence;
      g.t_ns = row.frame.t_ns;
      g.features = features.extract(row.frame, feature_buffer.data());
      if (g.features == FeatureStatus::Ok) {
        model.predict(feature_buffer.data(), probabilities.data());
        const auto best = std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin();
        g.probabilities = {probabilities[static_cast<std::size_t>(classes.fist)],
                           probabilities[static_cast<std::size_t>(classes.pointing)],
                           probabilities[static_cast<std::size_t>(classes.unknown)]};
        g.argmax = mode_for_gesture(static_cast<int>(best), classes);
      }
      const std::uint32_t tracked = location_flags::kPositionTracked | location_flags::kOrientationTracked;
      g.low_confidence = untracked_wrist_is_low_confidence && (row.frame[Joint::Wrist].flags & tracked) != tracked;
      if (interlock.enabled) e.interlock = interlock_verdict(row.frame, interlock);
      session.push_back(e);
    }
    sessions.push_back(std::move(labelled));
  }
  return sessions;
}

GestureMetricsSummary measure_filter(const std::vector<LabelledSession>& sessions, const GestureFilterParams& params,
                                     double max_frame_gap_ms, bool apply_interlock) {
  GestureMetrics metrics;
  // Sessions one after another, a second apart; their onsets moved with them.
  const bool with_onsets =
      !sessions.empty() && std::all_of(sessions.begin(), sessions.end(), [](const LabelledSession& s) { return s.onsets.has_value(); });
  if (with_onsets) {
    std::vector<GestureOnset> all;
    std::int64_t offset = 0;
    for (const auto& s : sessions) {
      if (s.frames.empty()) continue;
      const std::int64_t start = s.frames.front().evidence.t_ns;
      for (GestureOnset o : *s.onsets) {
        o.onset_ns += offset - start;
        o.end_ns += offset - start;
        all.push_back(o);
      }
      offset += s.frames.back().evidence.t_ns - start + 1'000'000'000;
    }
    metrics.set_onsets(std::move(all));
  }
  std::int64_t offset = 0;
  for (const auto& labelled : sessions) {
    const std::vector<LabelledEvidence>& session = labelled.frames;
    if (session.empty()) continue;
    GestureFilter filter(params, max_frame_gap_ms);
    const std::int64_t start = session.front().evidence.t_ns;
    std::int64_t last = offset;
    OnsetHold hold(labelled.interlock_dwell_ms, max_frame_gap_ms);  // as the pipe's channels
    for (const LabelledEvidence& e : session) {
      const GestureDecision& d = filter.update(e.evidence);
      const bool gated = d.state == FilterState::Gated;
      const InterlockVerdict* fingers = apply_interlock && e.interlock ? &*e.interlock : nullptr;
      const Mode applied = hold.apply(d.mode, e.evidence.t_ns, gated, fingers);
      last = offset + (e.evidence.t_ns - start);
      metrics.add(last, e.label, applied, !gated);
    }
    metrics.end_session(last);
    offset = last + 1'000'000'000;
  }
  return metrics.summary();
}

std::vector<FilterTrial> sweep_filter(const std::vector<LabelledSession>& sessions,
                                      const GestureFilterParams& base, const FilterGrid& grid,
                                      double max_frame_gap_ms, bool apply_interlock) {
  std::vector<FilterTrial> trials;
  for (double enter : grid.enter_probability) {
    for (double exit : grid.exit_probability) {
      if (exit > enter) continue;
      for (double dwell : grid.dwell_ms) {
        for (double exit_dwell : grid.exit_dwell_ms) {
          for (double tau : grid.probability_time_constant_ms) {
            FilterTrial t;
            t.params = base;
            t.params.enabled = true;
            t.params.enter_probability = enter;
            t.params.exit_probability = exit;
            t.params.dwell_ms = dwell;
            t.params.exit_dwell_ms = exit_dwell;
            t.params.probability_time_constant_ms = tau;
            t.metrics = measure_filter(sessions, t.params, max_frame_gap_ms, apply_interlock);
            const GestureMetricsSummary& m = t.metrics;
            t.meets_targets = m.latency_median_ms && *m.latency_median_ms <= 70.0 && m.missed_activations == 0 &&
                              m.false_activations_per_min.value_or(0.0) <= 0.1 && m.flicker_changes == 0;
            trials.push_back(t);
          }
        }
      }
    }
  }
  return trials;
}

const FilterTrial* best_trial(const std::vector<FilterTrial>& trials) {
  const FilterTrial* best = nullptr;
  const auto key = [](const FilterTrial& t) {
    const GestureMetricsSummary& m = t.metrics;
    return std::make_tuple(!t.meets_targets,
                           t.meets_targets ? 0.0 : static_cast<double>(m.false_activations + m.flicker_changes),
                           m.missed_activations, m.latency_p95_ms.value_or(1e300), m.latency_median_ms.value_or(1e300),
                           m.false_activations);
  };
  for (const FilterTrial& t : trials) {
    if (best == nullptr || key(t) < key(*best)) best = &t;
  }
  return best;
}

}  // namespace handloco
