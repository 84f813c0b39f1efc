#pragma once
// Label-based measures of a mode stream: how quickly a labelled gesture
// engages its mode, how often a mode engages where none should, and how much
// the mode flickers where the label is steady. docs/comfort.md defines each
// precisely; in short, over the frames in time order:
//
//   stretch            a maximal run of consecutive frames with the same label.
//                      Scored stretches are labelled fist, pointing or unknown;
//                      unlabelled and excluded frames split stretches and are
//                      never scored. A stretch lasts from its first frame to the
//                      first frame after it (the last one: to its own last frame).
//   activation latency for each fist (pointing) stretch: the time from its first
//                      frame to its first frame in Translation (Rotation); 0 if
//                      that mode is already applied at the first frame; a stretch
//                      that never reaches it is a miss (counted, no latency).
//                      Reported: median (middle value, mean of the two middle
//                      ones for an even count) and p95 (nearest rank: the
//                      ceil(0.95 n)-th smallest).
//   false activations  changes INTO Translation or Rotation at frames of unknown
//                      stretches, per minute of unknown stretches.
//   wrong activations  changes into the other gesture's mode inside fist or
//                      pointing stretches (counted).
//   flicker            mode changes inside scored stretches beyond the fewest the
//                      label needs (0 if the mode on entry is already right, 1 if
//                      the entry or the expected mode is Fixed, else 2), per
//                      second of scored stretches.
// The mode on entry to the first stretch is Fixed (a session starts fixed).
// With exact onsets (set_onsets(), from `handloco synth --events`), the
// latency is measured from each fist / pointing segment's onset_ns (the
// blend's midpoint) instead: the first usable frame at or after it, before the
// segment ends, in the segment's mode; 0 if that mode was already applied on
// the last usable frame before the onset; none before the end is a miss.
// Frames on which the hand was not usable (tracking lost, low confidence: the
// quality gate held the view) are skipped by all three measures: they still
// belong to their stretch's duration, but a mode change they cause, and the
// change back, is tracking loss, not classifier flicker (counted as gated_frames).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/locomotion.hpp"

namespace handloco {

enum class LabelKind : std::uint8_t { None, Excluded, Fist, Pointing, Unknown };

// A fist or pointing segment's exact times (integer ns).
struct GestureOnset {
  std::int64_t onset_ns = 0;
  std::int64_t end_ns = 0;  // exclusive
  Mode expected = Mode::Translation;
};

// The fist and pointing segments of `hand` (nullopt: both hands) in an events
// file of `handloco synth --events` (docs/synthesizer.md: header
// kind,hand,index,family,label,start_ns,onset_ns,hold_start_ns,end_ns,motion),
// sorted by onset. InputError (file:line: what) for a malformed file.
std::vector<GestureOnset> read_gesture_onsets(const std::filesystem::path& events, std::optional<Hand> hand);

// "fist", "pointing", "unknown", "excluded"; "" is None; anything else nullopt.
std::optional<LabelKind> label_kind_from_name(std::string_view label);

struct GestureMetricsSummary {
  std::size_t gesture_onsets = 0;      // fist and pointing stretches
  std::size_t missed_activations = 0;  // ... that never reached their mode
  std::vector<double> latencies_ms;    // one per reached stretch, in stretch order
  std::optional<double> latency_median_ms;
  std::optional<double> latency_p95_ms;
  std::size_t false_activations = 0;
  double unknown_seconds = 0.0;
  std::optional<double> false_activations_per_min;  // nullopt without unknown time
  std::size_t wrong_activations = 0;
  std::size_t flicker_changes = 0;
  double scored_seconds = 0.0;
  std::optional<double> flicker_per_s;  // nullopt without scored time
  std::size_t gated_frames = 0;
};

class GestureMetrics {
 public:
  // Frames in time order (equal timestamps are allowed; time never goes back).
  // `usable`: the hand was usable on this frame (false: see above).
  void add(std::int64_t t_ns, LabelKind label, Mode mode, bool usable = true);
  // Ends a session at t_ns (its last stretch ends there); the next frame
  // starts a new one, entered in Fixed. Its timestamps must not go back.
  void end_session(std::int64_t t_ns);
  // Measure latencies from these onsets (sorted, not overlapping) rather than
  // from label stretches. Call before the first add().
  void set_onsets(std::vector<GestureOnset> onsets);
  GestureMetricsSummary summary() const;
  // The summary as JSON (null where undefined; latencies listed only as stats).
  nlohmann::json to_json() const;

 private:
  struct Stretch {
    LabelKind label = LabelKind::None;
    std::int64_t start_ns = 0;
    Mode entry = Mode::Fixed;
    std::size_t changes = 0;
    std::optional<double> latency_ms;
  };
  void close(std::int64_t end_ns);

  void add_onset_latency(std::int64_t t_ns, Mode mode, Mode before);

  std::optional<Stretch> open_;
  std::vector<GestureOnset> onsets_;
  std::vector<std::optional<double>> onset_latency_ms_;
  std::vector<bool> onset_seen_;
  std::size_t next_onset_ = 0;
  bool use_onsets_ = false;
  std::int64_t last_t_ns_ = 0;
  Mode last_mode_ = Mode::Fixed;
  bool any_ = false;
  GestureMetricsSummary totals_;
};

// The median and the nearest-rank p95 of `values` (nullopt when empty).
std::optional<double> median_of(std::vector<double> values);
std::optional<double> nearest_rank_percentile(std::vector<double> values, double percent);

}  // namespace handloco
