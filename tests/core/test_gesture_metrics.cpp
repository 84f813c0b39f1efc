// Label-based measures of a mode stream (latency, false activations, flicker)
// on streams worked out by hand, then the measurement itself: raw per-frame
// classification vs the gesture filter on labelled stick-hand sequences
// (tests/core/gesture_sequences.hpp, with the filter set for the hand-built
// model: test::hand_built_config()), through `run_replay`'s summary.

#include "handloco/replay/gesture_metrics.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "core/gesture_sequences.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/replay/filter_sweep.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/replay/replay.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

constexpr std::int64_t kMs = 1'000'000;
using L = LabelKind;
using M = Mode;

// Adds `frames` frames 10 ms apart from `t` with one label and mode.
void run(GestureMetrics& m, std::int64_t& t, int frames, L label, M mode, bool usable = true) {
  for (int i = 0; i < frames; ++i, t += 10 * kMs) m.add(t, label, mode, usable);
}

TEST(GestureMetrics, LatencyIsFromTheLabelsOnsetToTheMode) {
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 10, L::Unknown, M::Fixed);         // 0..90 ms
  run(m, t, 4, L::Fist, M::Fixed);             // fist from 100 ms; fixed until 130
  run(m, t, 20, L::Fist, M::Translation);      // translation at 140 ms: latency 40
  run(m, t, 5, L::Excluded, M::Translation);
  run(m, t, 10, L::Pointing, M::Fixed);        // pointing from 390 ms; exit first
  run(m, t, 10, L::Pointing, M::Rotation);     // rotation at 490: latency 100
  run(m, t, 10, L::Unknown, M::Fixed);
  run(m, t, 10, L::Fist, M::Fixed);            // never engages: a miss
  const GestureMetricsSummary s = m.summary();
  EXPECT_EQ(s.gesture_onsets, 3u);
  EXPECT_EQ(s.missed_activations, 1u);
  ASSERT_EQ(s.latencies_ms.size(), 2u);
  EXPECT_DOUBLE_EQ(s.latencies_ms[0], 40.0);
  EXPECT_DOUBLE_EQ(s.latencies_ms[1], 100.0);
  EXPECT_DOUBLE_EQ(*s.latency_median_ms, 70.0);
  EXPECT_DOUBLE_EQ(*s.latency_p95_ms, 100.0);
}

TEST(GestureMetrics, AlreadyEngagedAtTheOnsetIsZeroLatency) {
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 5, L::Excluded, M::Translation);  // engaged during the transition
  run(m, t, 5, L::Fist, M::Translation);
  EXPECT_DOUBLE_EQ(*m.summary().latency_median_ms, 0.0);
}

TEST(GestureMetrics, FalseActivationsAreEngagementsInUnknownStretches) {
  // 60 s of unknown in which the mode engages twice (once translation, once
  // rotation); a mode left over from a fist stretch that ENDS in the unknown
  // stretch is not an activation.
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 100, L::Fist, M::Translation);
  run(m, t, 2, L::Unknown, M::Translation);  // exit latency: not an activation
  run(m, t, 2000, L::Unknown, M::Fixed);
  run(m, t, 5, L::Unknown, M::Translation);
  run(m, t, 1000, L::Unknown, M::Fixed);
  run(m, t, 5, L::Unknown, M::Rotation);
  run(m, t, 2988, L::Unknown, M::Fixed);
  run(m, t, 1, L::Fist, M::Fixed);  // ends the unknown stretch at exactly 61 s
  const GestureMetricsSummary s = m.summary();
  EXPECT_EQ(s.false_activations, 2u);
  EXPECT_DOUBLE_EQ(s.unknown_seconds, 60.0);
  EXPECT_DOUBLE_EQ(*s.false_activations_per_min, 2.0);
}

TEST(GestureMetrics, FlickerIsChangesBeyondTheNeededOnes) {
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 10, L::Fist, M::Fixed);
  run(m, t, 10, L::Fist, M::Translation);  // 1 change: needed
  run(m, t, 1, L::Fist, M::Fixed);         // dip: 2 more changes = flicker 2
  run(m, t, 79, L::Fist, M::Translation);  // the fist stretch lasts 1 s
  run(m, t, 10, L::Unknown, M::Translation);
  run(m, t, 90, L::Unknown, M::Fixed);     // 1 change: needed; 1 s
  run(m, t, 1, L::Pointing, M::Fixed);     // closes the unknown stretch
  const GestureMetricsSummary s = m.summary();
  EXPECT_EQ(s.flicker_changes, 2u);
  EXPECT_DOUBLE_EQ(s.scored_seconds, 2.0);  // the last 1-frame stretch lasts 0 s
  EXPECT_DOUBLE_EQ(*s.flicker_per_s, 1.0);
  EXPECT_EQ(s.missed_activations, 1u);      // that pointing frame never rotated
}

TEST(GestureMetrics, StraightBetweenModesNeedsTwoChanges) {
  // Translation -> Fixed -> Rotation in a pointing stretch is what the filter
  // does: no flicker. A wrong activation inside a fist stretch is counted.
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 10, L::Fist, M::Translation);
  run(m, t, 2, L::Pointing, M::Translation);
  run(m, t, 3, L::Pointing, M::Fixed);
  run(m, t, 10, L::Pointing, M::Rotation);
  run(m, t, 10, L::Fist, M::Rotation);   // entered in rotation: R -> T needs 2 changes
  run(m, t, 5, L::Fist, M::Fixed);
  run(m, t, 3, L::Fist, M::Rotation);    // wrong mode engaged
  run(m, t, 5, L::Fist, M::Translation);
  const GestureMetricsSummary s = m.summary();
  EXPECT_EQ(s.wrong_activations, 1u);
  EXPECT_EQ(s.flicker_changes, 1u);  // the fist stretch: R -> F -> R -> T, 3 changes, 2 needed
}

TEST(GestureMetrics, UnusableFramesAreSkipped) {
  // A dropout in a fist stretch (the gate holds the view, then the mode
  // resumes) is tracking loss, not flicker.
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 10, L::Fist, M::Translation);
  run(m, t, 30, L::Fist, M::Fixed, false);
  run(m, t, 10, L::Fist, M::Translation);
  const GestureMetricsSummary s = m.summary();
  EXPECT_EQ(s.flicker_changes, 0u);
  EXPECT_EQ(s.gated_frames, 30u);
}

TEST(GestureMetrics, NoLabelsNoNumbers) {
  GestureMetrics m;
  std::int64_t t = 0;
  run(m, t, 100, L::None, M::Translation);
  run(m, t, 100, L::Excluded, M::Fixed);
  const GestureMetricsSummary s = m.summary();
  EXPECT_FALSE(s.latency_median_ms.has_value());
  EXPECT_FALSE(s.false_activations_per_min.has_value());
  EXPECT_FALSE(s.flicker_per_s.has_value());
  EXPECT_TRUE(m.to_json()["mode_flicker_per_s"].is_null());
}

TEST(GestureMetrics, Percentiles) {
  EXPECT_FALSE(median_of({}).has_value());
  EXPECT_DOUBLE_EQ(*median_of({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(*median_of({4, 1, 3, 2}), 2.5);
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i);
  EXPECT_DOUBLE_EQ(*nearest_rank_percentile(hundred, 95), 95.0);
  EXPECT_DOUBLE_EQ(*nearest_rank_percentile({5, 1}, 95), 5.0);
  EXPECT_EQ(label_kind_from_name("fist"), LabelKind::Fist);
  EXPECT_EQ(label_kind_from_name(""), LabelKind::None);
  EXPECT_FALSE(label_kind_from_name("thumbs_up").has_value());
}

// ---------------------------------------------------------------- the measurement: raw vs filtered

TEST(GestureMeasurement, FilterAgainstRawOnLabelledStickHandSequences) {
  // Four sessions of 40 holds (fist, pointing, flat, hard negatives) with
  // transitions and noise, through `run_replay` with test::hand_built_config(): its
  // summary carries the filtered ("applied") and raw measures side by side.
  const auto dir = test::output_dir();
  std::vector<CaptureRow> rows;
  std::int64_t offset = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    test::SequenceOptions o;
    o.seed = seed;
    o.dropouts = seed % 2 == 0;
    for (CaptureRow& r : test::labelled_sequence(o)) {
      r.frame.t_ns += offset;
      rows.push_back(r);
    }
    offset = rows.back().frame.t_ns + 13'888'889;
  }
  write_capture(dir / "sequences.capture.csv", {}, rows);
  ReplayOptions options;
  options.capture = dir / "sequences.capture.csv";
  options.out_dir = dir / "out";
  options.pipeline = test::hand_built_config();
  const nlohmann::json summary = run_replay(test::hand_built_model(), options);
  const nlohmann::json& raw = summary["gesture_metrics"]["raw"];
  const nlohmann::json& filtered = summary["gesture_metrics"]["applied"];
  std::cout << "[ measure  ] " << summary["duration_s"].get<double>() / 60 << " min of stick-hand sequences\n"
            << "[ measure  ] raw:      " << raw.dump() << "\n[ measure  ] filtered: " << filtered.dump() << "\n";

  // The raw argmax triggers and flickers on the hard negatives...
  EXPECT_GT(raw["false_activations_per_min"].get<double>(), 10.0);
  EXPECT_GT(raw["mode_flicker_per_s"].get<double>(), 0.5);
  // ... the filter does not, and engages fast enough (the targets).
  EXPECT_LE(filtered["false_activations_per_min"].get<double>(), 0.1);
  EXPECT_EQ(filtered["flicker_changes"], 0);
  EXPECT_LE(filtered["activation_latency_ms"]["median"].get<double>(), 70.0);
  EXPECT_EQ(filtered["activation_latency_ms"]["missed"], 0);
  // The top-level keys are the applied (filtered) ones.
  EXPECT_EQ(summary["mode_flicker_per_s"], filtered["mode_flicker_per_s"]);
  EXPECT_EQ(summary["activation_latency_ms"]["median"], filtered["activation_latency_ms"]["median"]);
}

TEST(FilterSweep, MeasuresEverySettingOnTheSameEvidence) {
  const auto dir = test::output_dir();
  std::vector<std::filesystem::path> captures;
  for (unsigned seed = 21; seed <= 22; ++seed) {
    test::SequenceOptions o;
    o.seed = seed;
    o.segments = 30;
    captures.push_back(dir / ("s" + std::to_string(seed) + ".capture.csv"));
    write_capture(captures.back(), {}, test::labelled_sequence(o));
  }
  const auto sessions = classify_captures(captures, test::hand_built_model(), Hand::Right);
  ASSERT_EQ(sessions.size(), 2u);
  EXPECT_TRUE(classify_captures(captures, test::hand_built_model(), Hand::Left)[0].frames.empty());

  // The raw argmax (filter off) against the defaults, measured the same way as replay does.
  GestureFilterParams off = test::hand_built_config().filter;
  off.enabled = false;
  const GestureMetricsSummary raw = measure_filter(sessions, off, 100.0);
  const GestureMetricsSummary filtered = measure_filter(sessions, test::hand_built_config().filter, 100.0);
  EXPECT_GT(raw.false_activations, 10u);
  EXPECT_LT(filtered.false_activations, raw.false_activations);
  EXPECT_LT(filtered.flicker_changes, raw.flicker_changes);

  FilterGrid grid;
  grid.enter_probability = {0.5, 0.75};
  grid.exit_probability = {0.4, 0.6};  // 0.6 > 0.5 is skipped for enter 0.5
  grid.dwell_ms = {0, 40};
  grid.exit_dwell_ms = {30};
  grid.probability_time_constant_ms = {0};
  const auto trials = sweep_filter(sessions, test::hand_built_config().filter, grid, 100.0);
  ASSERT_EQ(trials.size(), 6u);
  for (const FilterTrial& t : trials) EXPECT_LE(t.params.exit_probability, t.params.enter_probability);
  const FilterTrial* best = best_trial(trials);
  ASSERT_NE(best, nullptr);
  // A zero dwell lets the classifier's noise through; the best one dwells.
  EXPECT_EQ(best->params.dwell_ms, 40.0);
  EXPECT_EQ(best->meets_targets, best->metrics.false_activations_per_min.value_or(0) <= 0.1 &&
                                     best->metrics.flicker_changes == 0 && *best->metrics.latency_median_ms <= 70.0);
}

TEST(FilterSweep, AnUnknownLabelIsAnErrorWithItsLine) {
  const auto dir = test::output_dir();
  test::SequenceOptions o;
  o.segments = 2;
  auto rows = test::labelled_sequence(o);
  rows[4].label = "wave";
  write_capture(dir / "bad.capture.csv", {}, rows);
  try {
    classify_captures({dir / "bad.capture.csv"}, test::hand_built_model(), Hand::Right);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);  // format line, header, then data rows from line 3
    EXPECT_NE(std::string(e.what()).find("'wave'"), std::string::npos);
  }
}

}  // namespace
}  // namespace handloco
