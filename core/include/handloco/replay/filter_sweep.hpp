#pragma once
// Choosing the gesture filter's parameters by measurement: classify labelled
// captures once, then run the filter with every combination of a grid of
// parameters over the same per-frame evidence and score each with the
// label-based measures (gesture_metrics.hpp). `handloco tune-filter` drives it.
//
// Only the mode stream matters to those measures, so the sweep runs the
// classifier (and the interlock's finger-state check, when the config enables
// it) once per frame and the (cheap) filter once per frame and trial, holding
// onsets the interlock refuses as the pipe does; smoothing, locomotion and
// comfort do not take part.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "handloco/pipe/gesture_filter.hpp"
#include "handloco/pipe/interlock.hpp"
#include "handloco/replay/gesture_metrics.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco {

struct LabelledEvidence {
  GestureEvidence evidence;
  LabelKind label = LabelKind::None;
  // The interlock's verdict on the frame; nullopt when it was not asked for.
  std::optional<InterlockVerdict> interlock;
};

struct LabelledSession {
  std::vector<LabelledEvidence> frames;
  std::optional<std::vector<GestureOnset>> onsets;  // exact onsets, if an events file came with it
  // The interlock's dwell the frames' verdicts are held over (SteadyVerdict).
  double interlock_dwell_ms = 0.0;
};

// One session per capture: the frames of `hand`, classified by `model`; with
// `events` (empty, or one per capture) the exact onsets of `hand`'s gestures.
// A label the model does not know (and that is not `excluded`) is an
// InputError (file:line), as in `handloco replay`; model classes other than
// fist and pointing count as unknown. With `interlock.enabled` each frame also
// gets the interlock's verdict (its own frame's), and each session the
// interlock's dwell.
std::vector<LabelledSession> classify_captures(const std::vector<std::filesystem::path>& captures,
                                               const GestureModel& model, Hand hand,
                                               bool untracked_wrist_is_low_confidence = false,
                                               const std::vector<std::filesystem::path>& events = {},
                                               const InterlockParams& interlock = {});

// The measures of one filter setting over all sessions (each starts a fresh
// filter; latencies from the exact onsets where every session has them). With
// `apply_interlock`, onsets are held until the frames' verdicts have allowed
// them for the session's interlock_dwell_ms (OnsetHold, as in the pipe);
// frames without a verdict hold nothing.
GestureMetricsSummary measure_filter(const std::vector<LabelledSession>& sessions, const GestureFilterParams& params,
                                     double max_frame_gap_ms, bool apply_interlock = true);

struct FilterGrid {
  std::vector<double> enter_probability{0.6, 0.7, 0.75, 0.8, 0.9};
  std::vector<double> exit_probability{0.3, 0.4, 0.5};
  std::vector<double> dwell_ms{0, 20, 30, 40, 60};
  std::vector<double> exit_dwell_ms{0, 30};
  std::vector<double> probability_time_constant_ms{0, 20};
};

struct FilterTrial {
  GestureFilterParams params;
  GestureMetricsSummary metrics;
  // The targets: median latency <= 70 ms, <= 0.1 false activations per
  // minute, no flicker, and no missed activation.
  bool meets_targets = false;
};

// Every combination with exit <= enter (`base` supplies the other fields and
// is enabled), in grid order.
std::vector<FilterTrial> sweep_filter(const std::vector<LabelledSession>& sessions,
                                      const GestureFilterParams& base, const FilterGrid& grid,
                                      double max_frame_gap_ms, bool apply_interlock = true);

// The trial to recommend: among those that meet the targets, the lowest p95
// latency (then median, then fewer false activations); if none does, the
// fewest false activations plus flicker. nullptr only for an empty list.
const FilterTrial* best_trial(const std::vector<FilterTrial>& trials);

}  // namespace handloco
