// Home (home.hpp): the double fist's timing rules, the glide's profile under
// the comfort caps, the pipe gliding back to the start view bit for bit, and
// the measurements the issue asks for: the scripted gesture on synthetic
// hands fires through the shipped model, and the synthesizer's random
// sessions (hard negatives included) and the bundled demo never fire it.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <vector>

#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/home.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/replay/replay.hpp"
#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/script.hpp"
#include "handloco/synth/sequence.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

constexpr double kHz = 90.0;
constexpr std::int64_t kMs = 1'000'000;

// A stretch of the requested mode, the wrist moving by `travel_m` along x over it.
struct Beat {
  Mode mode;
  double ms;
  double travel_m = 0.0;
  bool gated = false;  // the filter gated these frames (mode Fixed)
  double p_fist = -1.0;  // < 0: 1 in a fist, 0 otherwise
};

// A beat's length in whole 90 Hz frames, as fire_times() plays it (ms).
double played_ms(double ms) { return static_cast<double>(std::lround(ms * kHz / 1000.0)) * 1000.0 / kHz; }

// The times (ms) at which the gesture fired over these beats at 90 Hz.
std::vector<double> fire_times(HomeGesture& gesture, const std::vector<Beat>& beats) {
  std::vector<double> fired;
  double t_ms = 0.0, x = 0.0;
  for (const Beat& b : beats) {
    const int frames = static_cast<int>(std::lround(b.ms * kHz / 1000.0));
    Beat beat = b;
    if (beat.p_fist < 0.0) beat.p_fist = b.mode == Mode::Translation ? 1.0 : 0.0;
    for (int i = 0; i < frames; ++i) {
      const Eigen::Vector3d wrist(x + b.travel_m * i / frames, 1.2, -0.3);
      const HomeEvidence e{b.mode, b.gated, beat.p_fist, &wrist, static_cast<std::int64_t>(t_ms * kMs)};
      if (gesture.update(e)) fired.push_back(t_ms);
      t_ms += 1000.0 / kHz;
    }
    x += b.travel_m;
  }
  return fired;
}

HomeParams on() {
  HomeParams p;
  p.enabled = true;
  return p;
}

constexpr Mode F = Mode::Fixed, T = Mode::Translation, R = Mode::Rotation;

TEST(HomeGesture, TwoShortStillFistsFireOnTheSecondRelease) {
  HomeGesture gesture(on());
  const auto fired = fire_times(gesture, {{F, 200}, {T, 250}, {F, 150}, {T, 250}, {F, 300}});
  ASSERT_EQ(fired.size(), 1u);
  // On the first frame after the second fist.
  EXPECT_NEAR(fired[0], played_ms(200) + 2 * played_ms(250) + played_ms(150), 1e-6);
}

TEST(HomeGesture, EachRuleOnItsOwnStopsIt) {
  struct Case {
    const char* why;
    std::vector<Beat> beats;
  };
  const Case cases[] = {
      {"one fist", {{F, 200}, {T, 250}, {F, 1000}}},
      {"first fist too long", {{F, 200}, {T, 450}, {F, 150}, {T, 250}, {F, 300}}},
      {"second fist too long", {{F, 200}, {T, 250}, {F, 150}, {T, 450}, {F, 300}}},
      {"outside the window", {{F, 200}, {T, 250}, {F, 400}, {T, 250}, {F, 300}}},
      {"wrist moves in the second fist", {{F, 200}, {T, 250}, {F, 150}, {T, 250, 0.05}, {F, 300}}},
      {"wrist moves in the first fist", {{F, 200}, {T, 250, 0.05}, {F, 150}, {T, 250}, {F, 300}}},
      {"pointing in between", {{F, 200}, {T, 250}, {R, 150}, {T, 250}, {F, 300}}},
      {"released into pointing", {{F, 200}, {T, 250}, {F, 150}, {T, 250}, {R, 300}}},
      // A hand the classifier is unsure of (p_fist 0.8): a hard negative the filter let through.
      {"an unclear first fist", {{F, 200}, {T, 250, 0.0, false, 0.8}, {F, 150}, {T, 250}, {F, 300}}},
      {"an unclear second fist", {{F, 200}, {T, 250}, {F, 150}, {T, 250, 0.0, false, 0.8}, {F, 300}}},
  };
  for (const Case& c : cases) {
    HomeGesture gesture(on());
    EXPECT_TRUE(fire_times(gesture, c.beats).empty()) << c.why;
  }
  HomeGesture off{HomeParams{}};  // disabled
  EXPECT_TRUE(fire_times(off, {{F, 200}, {T, 250}, {F, 150}, {T, 250}, {F, 300}}).empty());
}

TEST(HomeGesture, GatedFramesNeitherReleaseNorStartAFist) {
  // A working fist that flickers through gated frames near its end is one long fist,
  // not a pair of short ones; the gesture itself survives a glitch in its gap.
  HomeGesture gesture(on());
  EXPECT_TRUE(fire_times(gesture, {{F, 200}, {T, 1200, 0.01}, {F, 15, 0.0, true}, {T, 200}, {F, 15, 0.0, true},
                                   {T, 150}, {F, 500}})
                  .empty());
  EXPECT_EQ(fire_times(gesture, {{F, 200}, {T, 250}, {F, 50}, {F, 30, 0.0, true}, {F, 70}, {T, 250}, {F, 300}}).size(),
            1u);
}

TEST(HomeGesture, AWorkingFistBeforeDoesNotSpoilTheNextPair) {
  HomeGesture gesture(on());
  // A 1.5 s fist moving the wrist 30 cm (translation), then the gesture, then a third short fist.
  const auto fired = fire_times(gesture, {{F, 200}, {T, 1500, 0.3}, {F, 300}, {T, 250}, {F, 150}, {T, 250},
                                          {F, 150}, {T, 250}, {F, 1000}});
  ASSERT_EQ(fired.size(), 1u);  // the third fist starts a new pair that never completes
  EXPECT_NEAR(fired[0], played_ms(200) + played_ms(1500) + played_ms(300) + 2 * played_ms(250) + played_ms(150), 1e-6);
}

TEST(HomeGesture, RejectsBadParameters) {
  for (double HomeParams::*field : {&HomeParams::max_fist_ms, &HomeParams::window_ms, &HomeParams::max_wrist_travel_m,
                                    &HomeParams::glide_ms, &HomeParams::min_median_fist_probability}) {
    for (double bad : {0.0, -1.0, std::nan("")}) {
      HomeParams p = on();
      p.*field = bad;
      EXPECT_THROW(validate(p), std::invalid_argument);
    }
  }
  HomeParams p = on();
  p.min_median_fist_probability = 1.5;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// ---- the glide

Eigen::Vector3d eye_of(const Pose& view, const Eigen::Vector3d& head) { return view.position + view.orientation * head; }

TEST(HomeGlide, EndsAtHomeBitForBitWithinTheComfortCaps) {
  const Eigen::Vector3d head(0.0, 1.6, 0.0);
  const Pose away = test::pose_at({2.5, 0.3, -4.0}, Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY())));
  const Pose home = test::pose_at({0.1, 0.0, 0.2});
  ComfortParams caps;
  caps.enabled = true;  // 1.4 m/s, 5 m/s², 60 degrees/s
  HomeGlide glide;
  glide.start(away, home, &head, on(), caps);
  // 4.7 m and 115 degrees: the caps, not glide_ms, set the duration.
  EXPECT_GT(glide.duration_s(), on().glide_ms * 1e-3);
  const double dt = 1.0 / kHz;
  std::vector<Pose> views{away};
  while (glide.active()) views.push_back(glide.advance(dt));
  EXPECT_EQ(views.back().position, home.position);
  EXPECT_EQ(views.back().orientation.coeffs(), home.orientation.coeffs());
  double peak_speed = 0.0, peak_acceleration = 0.0, peak_turn = 0.0, previous_speed = 0.0;
  for (std::size_t i = 1; i < views.size(); ++i) {
    const Eigen::Vector3d v = (eye_of(views[i], head) - eye_of(views[i - 1], head)) / dt;
    peak_speed = std::max(peak_speed, v.norm());
    peak_acceleration = std::max(peak_acceleration, std::abs(v.norm() - previous_speed) / dt);
    previous_speed = v.norm();
    peak_turn = std::max(peak_turn, views[i - 1].orientation.angularDistance(views[i].orientation) / dt);
  }
  EXPECT_LE(peak_speed, caps.max_linear_speed_mps);
  EXPECT_LE(peak_acceleration, caps.max_linear_acceleration_mps2);
  EXPECT_LE(peak_turn * 180.0 / std::numbers::pi, caps.max_angular_speed_dps);
  EXPECT_GT(peak_speed, 0.5 * caps.max_linear_speed_mps);  // ... and not needlessly slow
  // The eye travels a straight line.
  const Eigen::Vector3d a = eye_of(away, head), b = eye_of(home, head);
  for (const Pose& v : views) {
    const Eigen::Vector3d e = eye_of(v, head) - a;
    EXPECT_LT((e - e.dot((b - a).normalized()) * (b - a).normalized()).norm(), 1e-9);
  }
  // Without caps the glide takes glide_ms.
  HomeGlide uncapped;
  uncapped.start(away, home, &head, on(), ComfortParams{});
  EXPECT_DOUBLE_EQ(uncapped.duration_s(), on().glide_ms * 1e-3);
}

// ---- in the pipe, with the stick hands and the hand-built model

struct PipeRun {
  std::vector<StepResult> steps;
  int homed_frames = 0;
};

// Stick-hand beats: fist (T), flat hand (F); the wrist moves by travel_m forward over a beat.
PipeRun pipe_run(Pipeline& pipeline, const std::vector<Beat>& beats) {
  const Pose head = test::pose_at({0.0, 1.6, 0.0});
  PipeRun run;
  double t_ms = 0.0, z = -0.3;
  for (const Beat& b : beats) {
    const int frames = static_cast<int>(std::lround(b.ms * kHz / 1000.0));
    for (int i = 0; i < frames; ++i) {
      const Pose wrist = test::pose_at({0.1, 1.2, z - b.travel_m * i / frames});
      const HandFrame hand = test::stick_hand(b.mode == T ? test::StickPose::Fist : test::StickPose::Flat, wrist,
                                              static_cast<std::int64_t>(t_ms * kMs));
      run.steps.push_back(pipeline.step(hand, &head));
      run.homed_frames += run.steps.back().homed ? 1 : 0;
      t_ms += 1000.0 / kHz;
    }
    z -= b.travel_m;
  }
  return run;
}

// The hand-built model's stick fist is p = 0.79 at most (test_hands.hpp): the
// clear-fist rule is set under that for these tests.
PipelineParams hand_built_home_config() {
  PipelineParams p = test::hand_built_config();
  p.home.min_median_fist_probability = 0.75;
  return p;
}

const std::vector<Beat> kAwayThenHome = {{F, 300}, {T, 1500, 0.3}, {F, 500}, {T, 250}, {F, 150},
                                         {T, 250}, {F, 3000}};

TEST(HomePipe, TheGestureGlidesTheViewBackToTheStartBitForBit) {
  const Pose start = test::pose_at({1.0, 0.0, 2.0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY())));
  Pipeline pipeline(test::hand_built_model(), "hand-built", hand_built_home_config(), start);
  const PipeRun run = pipe_run(pipeline, kAwayThenHome);
  ASSERT_EQ(run.homed_frames, 1);
  std::size_t fired = 0;
  while (!run.steps[fired].homed) ++fired;
  EXPECT_GT((run.steps[fired].view.position - start.position).norm(), 0.25);  // the fist had moved it away
  int homing = 0;
  for (std::size_t i = fired; i < run.steps.size(); ++i) {
    const StepResult& s = run.steps[i];
    if (!s.homing) continue;
    ++homing;
    EXPECT_EQ(s.mode, Mode::Fixed) << i;  // gestures wait
    EXPECT_LE(s.linear_speed_mps, pipeline.params().comfort.max_linear_speed_mps + 1e-9) << i;
    EXPECT_FALSE(s.comfort_limited) << i;  // the glide keeps under the caps by itself
  }
  EXPECT_GE(homing, static_cast<int>(pipeline.params().home.glide_ms * kHz / 1000.0));
  // The start view as the pipe shows it (normalised once on the way in), bit for bit.
  const Pose& shown_start = run.steps.front().view;
  EXPECT_LT((shown_start.position - start.position).norm(), 1e-12);
  EXPECT_EQ(run.steps.back().view.position, shown_start.position);
  EXPECT_EQ(run.steps.back().view.orientation.coeffs(), shown_start.orientation.coeffs());
  EXPECT_FALSE(run.steps.back().homing);
}

TEST(HomePipe, ASavedHomeIsWhereItGoesAndOffMeansNever) {
  const Pose saved = test::pose_at({-2.0, 0.0, 1.0});
  Pipeline pipeline(test::hand_built_model(), "hand-built", hand_built_home_config());
  pipeline.set_home(saved);
  // 2.4 m from where the fist left it: the caps stretch the glide to about 4 s.
  std::vector<Beat> longer = kAwayThenHome;
  longer.push_back({F, 3000});
  const PipeRun run = pipe_run(pipeline, longer);
  EXPECT_EQ(run.steps.back().view.position, saved.position);

  // The same home from the config (locomotion.home.view) instead of set_home().
  PipelineParams configured = hand_built_home_config();
  configured.home.view = saved;
  Pipeline from_config(test::hand_built_model(), "hand-built", configured);
  EXPECT_EQ(pipe_run(from_config, longer).steps.back().view.position, saved.position);

  PipelineParams off = hand_built_home_config();
  off.home.enabled = false;
  Pipeline without(test::hand_built_model(), "hand-built", off);
  const PipeRun stays = pipe_run(without, kAwayThenHome);
  EXPECT_EQ(stays.homed_frames, 0);
  EXPECT_GT(stays.steps.back().view.position.norm(), 0.25);
  EXPECT_THROW(pipeline.set_home(test::pose_at({std::nan(""), 0, 0})), std::invalid_argument);
}

// ---- measured with the synthesizer and the shipped model

const std::filesystem::path kAssets = std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets";

// A fist's onset: translation after something else, and not the filter resuming it after a glitch.
bool engaged_a_fist(const StepResult& s, Mode previous) {
  return s.mode == Mode::Translation && previous != Mode::Translation && !s.hands[static_cast<std::size_t>(s.hand)].decision.resumed;
}

// Feeds every frame of the main (right) hand to a fresh default pipe; counts homes and fist onsets.
struct SessionCount {
  int homes = 0;
  int fist_onsets = 0;
  double seconds = 0.0;
};
SessionCount run_sequence(const GestureModel& model, const synth::Sequence& seq, std::uint64_t noise_seed) {
  Pipeline pipeline(model, "gesture-pose.json", default_config());
  SessionCount count;
  Mode previous = Mode::Fixed;
  synth::render_sequence(seq, synth::TrackerNoise{}, noise_seed, [&](const CaptureRow& row, std::optional<synth::Family>) {
    if (row.frame.hand != Hand::Right) return;
    const Pose* head = row.head ? &*row.head : nullptr;
    const StepResult& s = pipeline.step(row.frame, head);
    count.homes += s.homed ? 1 : 0;
    count.fist_onsets += engaged_a_fist(s, previous) ? 1 : 0;
    previous = s.mode;
  });
  count.seconds = static_cast<double>(seq.duration_ns) * 1e-9;
  return count;
}

// The scripted gesture on the reference hand: rest, fist 250 ms, rest 200 ms, fist 250 ms, rest.
synth::Sequence double_fist(double rate_hz, std::int64_t fist_ms, std::int64_t gap_ms) {
  synth::Sequence seq;
  seq.rate_hz = rate_hz;
  seq.duration_ns = 4000 * kMs;
  seq.head.position = Eigen::Vector3d(0.0, synth::kStandingEyeHeight, 0.0);
  Pose rest;
  rest.position = Eigen::Vector3d(0.18, synth::kStandingEyeHeight - 0.38, -0.36);
  using synth::Family;
  using synth::WristMotion;
  const std::int64_t f1 = 1000, g = f1 + fist_ms, f2 = g + gap_ms, r = f2 + fist_ms;
  seq.hands.push_back(synth::scripted_track(Hand::Right, true,
                                            {{Family::Relaxed, 0, 0, f1, WristMotion::Hold, rest, rest},
                                             {Family::Fist, f1, 80, g, WristMotion::Hold, rest, rest},
                                             {Family::Relaxed, g, 80, f2, WristMotion::Hold, rest, rest},
                                             {Family::Fist, f2, 80, r, WristMotion::Hold, rest, rest},
                                             {Family::Relaxed, r, 80, 4000, WristMotion::Hold, rest, rest}}));
  return seq;
}

TEST(HomeMeasured, TheScriptedDoubleFistFiresThroughTheShippedModel) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  for (double rate : {72.0, 90.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      EXPECT_EQ(run_sequence(model, double_fist(rate, 250, 200), seed).homes, 1) << rate << " Hz, seed " << seed;
      // Slow fists (600 ms each) are working fists, not the gesture.
      EXPECT_EQ(run_sequence(model, double_fist(rate, 600, 200), seed).homes, 0) << rate << " Hz, seed " << seed;
    }
  }
}

// 30 two-minute sessions per rate (2 h in all, about 7 s) unless
// HANDLOCO_HOME_SESSIONS_PER_RATE asks for more: docs/locomotion.md's figure
// comes from a longer run of this same test.
std::uint64_t sessions_per_rate() {
  const char* value = std::getenv("HANDLOCO_HOME_SESSIONS_PER_RATE");
  return value != nullptr ? std::max<std::uint64_t>(1, std::strtoull(value, nullptr, 10)) : 30;
}

TEST(HomeMeasured, NeverFiresOnTheSynthesizersRandomSessions) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  SessionCount total;
  const auto began = std::chrono::steady_clock::now();
  for (double rate : {72.0, 90.0}) {
    for (std::uint64_t seed = 1; seed <= sessions_per_rate(); ++seed) {
      synth::SequenceOptions o;
      o.seed = seed;
      o.duration_s = 120.0;
      o.rate_hz = rate;
      const SessionCount c = run_sequence(model, synth::random_sequence(o), seed + 100);
      EXPECT_EQ(c.homes, 0) << rate << " Hz, seed " << seed;
      total.homes += c.homes;
      total.fist_onsets += c.fist_onsets;
      total.seconds += c.seconds;
    }
  }
  EXPECT_GT(total.fist_onsets, 500);  // plenty of fists, none of them a home
  std::printf("random sessions: %.2f h, %d fist onsets, %d homes (%.1f s)\n", total.seconds / 3600.0,
              total.fist_onsets, total.homes,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
}

TEST(HomeMeasured, NeverFiresOnTheBundledDemo) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  ReplayOptions options;
  options.capture = kAssets / "captures/demo.capture.csv";
  options.model = kAssets / "models/gesture-pose.json";
  options.out_dir = test::output_dir();
  options.pipeline = default_config();
  int homes = 0, fists = 0;
  Mode previous = Mode::Fixed;
  options.on_step = [&](const ReplayStep& s) {
    homes += s.step.homed ? 1 : 0;
    fists += engaged_a_fist(s.step, previous) ? 1 : 0;
    previous = s.step.mode;
  };
  run_replay(model, options);
  EXPECT_EQ(homes, 0);
  EXPECT_EQ(fists, 1);  // its one fist, which translates for 5 s
}

}  // namespace
}  // namespace handloco
