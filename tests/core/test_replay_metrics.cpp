// summary.json's operator measures (replay_metrics.hpp) from hand-made steps:
// arm-raised seconds, collision events, homes and the false-activation count.

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "handloco/replay/replay_metrics.hpp"

using namespace handloco;

namespace {

const std::vector<std::string> kClasses{"fist", "pointing", "unknown"};
constexpr std::int64_t kDtNs = 12'500'000;  // 80 Hz: 12.5 ms is exact in binary, so are its multiples here
constexpr double kDtS = static_cast<double>(kDtNs) * 1e-9;

// `frames` steps in translation, 80 Hz from t = 0; `edit(i, step)` marks frame i.
template <typename Edit>
nlohmann::json summary_of(int frames, Edit edit) {
  ReplayMetrics metrics(kClasses);
  for (int i = 0; i < frames; ++i) {
    StepResult step;
    step.mode = Mode::Translation;
    edit(i, step);
    metrics.add(i * kDtNs, step, std::nullopt);
  }
  return metrics.summary();
}

}  // namespace

TEST(ReplayMetrics, ArmRaisedSecondsAreTheRaisedFramesIntervals) {
  // Frames 10..16 and 37..39 raised: each owns the interval to the next frame,
  // so the last frame (39) adds nothing: 7 + 2 intervals.
  const nlohmann::json s = summary_of(40, [](int i, StepResult& step) { step.arm_raised = (i >= 10 && i < 17) || i >= 37; });
  EXPECT_NEAR(s["arm_raised_s"].get<double>(), (7 + 2) * kDtS, 1e-12);
  // The arm-raised time is part of the engaged time, never more.
  EXPECT_LE(s["arm_raised_s"].get<double>(), s["seconds_per_mode"]["translation"].get<double>());

  const nlohmann::json never = summary_of(40, [](int, StepResult&) {});
  EXPECT_EQ(never["arm_raised_s"].get<double>(), 0.0);
}

TEST(ReplayMetrics, ACollisionRunCountsOnceAndSeparateRunsSeparately) {
  // Runs 5..9 and 20..22, plus the last frame alone: three contacts, nine frames.
  const auto limited = [](int i) { return (i >= 5 && i < 10) || (i >= 20 && i < 23) || i == 29; };
  const nlohmann::json s = summary_of(30, [&](int i, StepResult& step) { step.collision_limited = limited(i); });
  EXPECT_EQ(s["collisions"].get<int>(), 3);
  EXPECT_EQ(s["collision_limited_frames"].get<int>(), 9);

  const nlohmann::json two = summary_of(30, [](int i, StepResult& step) { step.collision_limited = (i >= 5 && i < 10) || i >= 20; });
  EXPECT_EQ(two["collisions"].get<int>(), 2);
  const nlohmann::json none = summary_of(30, [](int, StepResult&) {});
  EXPECT_EQ(none["collisions"].get<int>(), 0);
}

TEST(ReplayMetrics, HomesCountTheFramesTheHomeGestureFired) {
  const nlohmann::json s = summary_of(50, [](int i, StepResult& step) {
    step.homed = i == 12 || i == 40;
    step.homing = (i >= 12 && i < 20) || i >= 40;  // the glide that follows is not another home
  });
  EXPECT_EQ(s["homes"].get<int>(), 2);
  EXPECT_EQ(summary_of(50, [](int, StepResult&) {})["homes"].get<int>(), 0);
}

TEST(ReplayMetrics, TeleportsCountTheFramesATeleportLanded) {
  const nlohmann::json s = summary_of(50, [](int i, StepResult& step) {
    step.teleported = i == 9 || i == 33;
    step.fade = i >= 5 && i < 14 ? 0.5 : 0.0;  // the blink around it is no teleport
  });
  EXPECT_EQ(s["teleports"].get<int>(), 2);
  EXPECT_EQ(summary_of(50, [](int, StepResult&) {})["teleports"].get<int>(), 0);
  EXPECT_EQ(summary_of(50, [](int i, StepResult& step) { step.ground_followed = i < 30; })["ground_followed_frames"].get<int>(), 30);
}

TEST(ReplayMetrics, OrbitTargetsCountEachNewPickedPointOnce) {
  // Target A on frames 5..14 with a glitch (no target) on frame 9, then B on 20..29.
  const Eigen::Vector3d a(1, 1, -2), b(-1, 1, -3);
  const nlohmann::json s = summary_of(30, [&](int i, StepResult& step) {
    if (i >= 5 && i < 15 && i != 9) step.orbit_target = a;
    if (i >= 20) step.orbit_target = b;
  });
  EXPECT_EQ(s["orbit_targets"].get<int>(), 2);
  EXPECT_EQ(summary_of(30, [](int, StepResult&) {})["orbit_targets"].get<int>(), 0);
}

TEST(ReplayMetrics, FalseActivationsCountEngagementsInsideUnknownStretches) {
  // Labelled unknown throughout; the mode engages twice (translation at frame 10,
  // rotation at 30); going back to fixed is no activation.
  ReplayMetrics metrics(kClasses);
  for (int i = 0; i < 60; ++i) {
    StepResult step;
    step.mode = (i >= 10 && i < 15) ? Mode::Translation : (i >= 30 && i < 34) ? Mode::Rotation : Mode::Fixed;
    metrics.add(i * kDtNs, step, 2, LabelKind::Unknown);
  }
  const nlohmann::json s = metrics.summary();
  EXPECT_EQ(s["false_activations"].get<int>(), 2);
  // The per-minute figure is this count over the unknown stretch's minutes.
  EXPECT_NEAR(s["false_activations_per_min"].get<double>(), 2.0 / (59 * kDtS / 60.0), 1e-9);
}

TEST(ReplayMetrics, LabelBasedCountsAreNullWithoutLabels) {
  const nlohmann::json s = summary_of(30, [](int i, StepResult& step) { step.mode = i > 10 ? Mode::Translation : Mode::Fixed; });
  EXPECT_TRUE(s["false_activations"].is_null());
  EXPECT_TRUE(s["false_activations_per_min"].is_null());
  // The label-free measures are still there.
  EXPECT_EQ(s["homes"].get<int>(), 0);
  EXPECT_EQ(s["collisions"].get<int>(), 0);
}
