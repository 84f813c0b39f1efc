// Teleport (teleport.hpp): the aim-hold-squeeze rules on their own (each
// cancel, the blink and its jump), then through the shipped model: the
// scripted session jumps once at 72 and 90 Hz over several noise seeds, within
// 5 cm of the aimed floor spot; a turning point, a working fist and an aim
// at the sky never jump; the synthesizer's random sessions and the demo,
// over a floor, never jump.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <vector>

#include "core/terrain_map.hpp"
#include "core/test_hands.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/pipe/teleport.hpp"
#include "handloco/replay/replay.hpp"
#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/locomotion_scripts.hpp"
#include "handloco/synth/script.hpp"
#include "handloco/synth/sequence.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

constexpr std::int64_t kMs = 1'000'000;

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis));
}

// ---- the rules, on evidence written out step by step (90 Hz)

struct Driver {
  std::shared_ptr<const PointIndex> map = test::corridor_map();
  Teleport teleport{[] {
    TeleportParams p;
    p.enabled = true;
    return p;
  }(), FloorParams{}};
  Pose view;
  Pose wrist = test::pose_at({0.15, 1.3, -0.4});
  // A ray from the wrist, 20 degrees down, straight ahead: the floor 3.4 m ahead.
  Ray ray{Eigen::Vector3d(0.15, 1.3, -0.5), (about(Eigen::Vector3d::UnitX(), -20.0) * -Eigen::Vector3d::UnitZ())};
  std::int64_t t_ns = 0;
  int jumps = 0, commits = 0;
  std::optional<Eigen::Vector3d> last_jump;

  const TeleportOutput& step(Mode mode, bool gated = false) {
    t_ns += 11'111'111;
    const TeleportOutput& out = teleport.update(*map, TeleportEvidence{mode, gated, &wrist, &ray, &view, t_ns});
    if (out.jump_to) {
      ++jumps;
      last_jump = out.jump_to;
    }
    commits += out.committed ? 1 : 0;
    return out;
  }
  TeleportPhase run(Mode mode, double ms, bool gated = false) {
    const int n = static_cast<int>(std::lround(ms / 11.111111));
    TeleportPhase phase = TeleportPhase::Idle;
    for (int i = 0; i < n; ++i) phase = step(mode, gated).phase;
    return phase;
  }
};

TEST(TeleportRules, AimHoldSqueezeJumpsOnceAtTheBlinksMiddle) {
  Driver d;
  EXPECT_EQ(d.run(Mode::Fixed, 300), TeleportPhase::Idle);
  EXPECT_EQ(d.run(Mode::Rotation, 500), TeleportPhase::Aiming);  // not yet the 600 ms dwell
  EXPECT_EQ(d.run(Mode::Rotation, 200), TeleportPhase::Armed);
  const TeleportOutput& armed = d.step(Mode::Rotation);
  ASSERT_TRUE(armed.marker);
  EXPECT_TRUE(armed.holds_view);
  const Eigen::Vector3d aimed = d.ray.origin + d.ray.direction * (d.ray.origin.y() / -d.ray.direction.y());
  EXPECT_LT((*armed.marker - aimed).norm(), 0.005);
  EXPECT_EQ(d.run(Mode::Fixed, 150), TeleportPhase::Released);
  EXPECT_EQ(d.run(Mode::Translation, 250), TeleportPhase::Squeezing);
  EXPECT_EQ(d.step(Mode::Fixed).phase, TeleportPhase::Blinking);
  EXPECT_EQ(d.commits, 1);
  // The jump comes at half the 300 ms blink, once; the fade peaks there.
  double darkest = 0.0;
  for (int i = 0; i < 40; ++i) darkest = std::max(darkest, d.step(Mode::Fixed).fade);
  EXPECT_EQ(d.jumps, 1);
  EXPECT_GT(darkest, 0.95);
  EXPECT_EQ(*d.last_jump, *armed.marker);
  EXPECT_EQ(d.step(Mode::Fixed).phase, TeleportPhase::Idle);
  EXPECT_FALSE(d.step(Mode::Fixed).holds_view);
}

TEST(TeleportRules, EachCancelStopsIt) {
  {  // the wrist turns past the limit while armed
    Driver d;
    d.run(Mode::Rotation, 700);
    d.wrist.orientation = about(Eigen::Vector3d::UnitY(), 10.0);  // low-passed: past 5 degrees within 0.3 s
    EXPECT_NE(d.run(Mode::Rotation, 300), TeleportPhase::Armed);
    d.run(Mode::Fixed, 100);
    d.run(Mode::Translation, 200);
    d.run(Mode::Fixed, 400);
    EXPECT_EQ(d.jumps, 0);
  }
  {  // turning during the dwell keeps restarting it: an ordinary pointing rotation never arms
    Driver d;
    for (int i = 0; i < 200; ++i) {
      d.wrist.orientation = about(Eigen::Vector3d::UnitY(), 0.1 * i * 90.0 / 10.0);  // 9 deg/s
      EXPECT_NE(d.step(Mode::Rotation).phase, TeleportPhase::Armed) << i;
    }
  }
  {  // a working fist: longer than the squeeze
    Driver d;
    d.run(Mode::Rotation, 700);
    d.run(Mode::Translation, 450);
    EXPECT_FALSE(d.step(Mode::Translation).holds_view);  // translating as ever
    d.run(Mode::Fixed, 300);
    EXPECT_EQ(d.jumps, 0);
  }
  {  // a moving squeeze
    Driver d;
    d.run(Mode::Rotation, 700);
    d.step(Mode::Translation);
    d.wrist.position.z() -= 0.05;
    d.run(Mode::Translation, 100);
    d.run(Mode::Fixed, 300);
    EXPECT_EQ(d.jumps, 0);
  }
  {  // no squeeze within the window: the hand opened
    Driver d;
    d.run(Mode::Rotation, 700);
    EXPECT_EQ(d.run(Mode::Fixed, 1200), TeleportPhase::Idle);
    d.run(Mode::Translation, 200);
    d.run(Mode::Fixed, 400);
    EXPECT_EQ(d.jumps, 0);
  }
  {  // aimed off the floor (up the wall, at the sky): never arms
    Driver d;
    d.ray.direction = about(Eigen::Vector3d::UnitX(), 10.0) * -Eigen::Vector3d::UnitZ();
    EXPECT_EQ(d.run(Mode::Rotation, 1500), TeleportPhase::Idle);
  }
  {  // gated frames are no evidence: the dwell's clock and the phase hold through them
    Driver d;
    d.run(Mode::Rotation, 700);
    EXPECT_EQ(d.run(Mode::Fixed, 100, true), TeleportPhase::Armed);
  }
}

TEST(TeleportRules, RejectsBadParameters) {
  EXPECT_NO_THROW(validate(TeleportParams{}));
  TeleportParams p;
  p.dwell_ms = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.fade_ms = -1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.fade_vignette = 1.5;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.max_slope_deg = 95.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// ---- through the shipped model, on the synthesizer's hands

const std::filesystem::path kAssets = std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets";

PipelineParams teleport_config() {
  PipelineParams p = default_config();
  p.teleport.enabled = true;
  return p;
}

struct Session {
  int teleports = 0;
  int arms = 0;                            // steps the marker appeared on
  int fist_onsets = 0;
  double land_error_m = -1.0;              // the eye's distance (x, z) from the marker shown, at the jump
  double true_aim_error_m = -1.0;          // the marker from where the noise-free index aimed when it armed
  double eye_height_change_m = 0.0;        // the eye's height over the floor, after minus before
  double view_moved_after_m = 0.0;         // the view's travel from the jump to the end
  double seconds = 0.0;
};

// The right hand's frames without tracker noise: what the script's hand does.
std::vector<HandFrame> noise_free(const synth::Sequence& seq) {
  synth::TrackerNoise none;
  none.joint_position_sd_m = 0.0f;
  none.joint_orientation_sd_deg = 0.0f;
  none.hand_position_sd_m = 0.0f;
  none.hand_orientation_sd_deg = 0.0f;
  std::vector<HandFrame> frames;
  synth::render_sequence(seq, none, 1, [&](const CaptureRow& row, std::optional<synth::Family>) {
    if (row.frame.hand == Hand::Right) frames.push_back(row.frame);
  });
  return frames;
}

Session run_session(const GestureModel& model, const synth::Sequence& seq, std::uint64_t noise_seed,
                    const std::shared_ptr<const PointIndex>& map, const PipelineParams& params = teleport_config(),
                    const std::vector<HandFrame>* truth = nullptr) {
  Pipeline pipeline(model, "gesture-pose.json", params, Pose{}, map);
  Session s;
  std::optional<Eigen::Vector3d> marker;
  std::optional<Pose> jumped_view;
  Mode previous = Mode::Fixed;
  std::size_t k = 0;
  synth::render_sequence(seq, synth::TrackerNoise{}, noise_seed, [&](const CaptureRow& row, std::optional<synth::Family>) {
    if (row.frame.hand != Hand::Right) return;
    const Pose* head = row.head ? &*row.head : nullptr;
    const Pose before = pipeline.last().view;
    const Eigen::Vector3d eye_before = eye_in_world(before, head);
    const StepResult& r = pipeline.step(row.frame, head);
    if (r.teleport_marker && !marker) {
      ++s.arms;
      // Where the noise-free index aimed on this step, through the view it aimed in: the ray meets y = 0.
      if (truth != nullptr && k < truth->size()) {
        if (const auto ray = pointing_ray((*truth)[k])) {
          const Eigen::Vector3d o = before.position + before.orientation * ray->origin;
          const Eigen::Vector3d d = before.orientation * ray->direction;
          if (d.y() < 0.0) s.true_aim_error_m = (o + d * (-o.y() / d.y()) - *r.teleport_marker).norm();
        }
      }
    }
    if (r.teleported) {
      ++s.teleports;
      const Eigen::Vector3d eye = eye_in_world(r.view, head);
      if (marker) s.land_error_m = std::hypot(eye.x() - marker->x(), eye.z() - marker->z());
      s.eye_height_change_m = eye.y() - eye_before.y();
      jumped_view = r.view;
    }
    marker = r.teleport_marker;
    if (jumped_view) s.view_moved_after_m = std::max(s.view_moved_after_m, (r.view.position - jumped_view->position).norm());
    s.fist_onsets += r.mode == Mode::Translation && previous != Mode::Translation ? 1 : 0;
    previous = r.mode;
    ++k;
  });
  s.seconds = static_cast<double>(seq.duration_ns) * 1e-9;
  return s;
}

TEST(TeleportMeasured, TheScriptedAimHoldSqueezeJumpsOnceToTheAimedSpot) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  const auto map = test::corridor_map();
  for (double rate : {72.0, 90.0}) {
    for (double distance : {3.0, 6.0}) {
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        const synth::Sequence seq = synth::teleport_sequence(rate, distance);
        const std::vector<HandFrame> truth = noise_free(seq);
        const Session s = run_session(model, seq, seed, map, teleport_config(), &truth);
        const std::string where = std::to_string(rate) + " Hz, " + std::to_string(distance) + " m, seed " + std::to_string(seed);
        EXPECT_EQ(s.teleports, 1) << where;
        EXPECT_GE(s.land_error_m, 0.0) << where;
        EXPECT_LT(s.land_error_m, 0.05) << where;
        EXPECT_LT(std::abs(s.eye_height_change_m), 0.02) << where;
        EXPECT_EQ(s.view_moved_after_m, 0.0) << "the squeeze translated: " << where;
        // The marker against the hand's true aim: the low-passed tracker noise left in it.
        EXPECT_GE(s.true_aim_error_m, 0.0) << where;
        EXPECT_LT(s.true_aim_error_m, 0.1 * distance) << where;
        std::printf("teleport %s: landed %.4f m from the marker; marker %.3f m from the true aim\n", where.c_str(),
                    s.land_error_m, s.true_aim_error_m);
      }
    }
  }
}

// The script with one change each: none of them jumps.
synth::Sequence variant(double rate, synth::WristMotion aim_motion, std::int64_t fist_ms, double pitch_sign,
                        double below_head_m = 0.3) {
  synth::Sequence seq = synth::teleport_sequence(rate);
  seq.hands.clear();
  Pose rest;
  rest.position = Eigen::Vector3d(0.18, synth::kStandingEyeHeight - 0.38, -0.36);
  Pose aim;
  aim.position = Eigen::Vector3d(0.15, synth::kStandingEyeHeight - below_head_m, -0.4);
  aim.orientation = (about(Eigen::Vector3d::UnitX(), pitch_sign * 17.0) * about(Eigen::Vector3d::UnitZ(), -80.0)).normalized();
  Pose turned = aim;
  turned.orientation = (about(Eigen::Vector3d::UnitY(), 40.0) * aim.orientation).normalized();
  const Pose aim_end = aim_motion == synth::WristMotion::Rotate ? turned : aim;
  using synth::Family;
  using synth::WristMotion;
  seq.hands.push_back(synth::scripted_track(Hand::Right, true,
                                            {{Family::Relaxed, 0, 0, 1000, WristMotion::Hold, rest, rest},
                                             {Family::Pointing, 1000, 252, 3000, aim_motion, aim, aim_end},
                                             {Family::Fist, 3000, 80, 3000 + fist_ms, WristMotion::Hold, aim_end, aim_end},
                                             {Family::Relaxed, 3000 + fist_ms, 120, 5000, WristMotion::Hold, aim_end, aim_end}}));
  return seq;
}

TEST(TeleportMeasured, ATurningPointAWorkingFistAndAnAimAtTheSkyNeverJump) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  const auto map = test::corridor_map();
  for (double rate : {72.0, 90.0}) {
    for (std::uint64_t seed : {1u, 2u}) {
      EXPECT_EQ(run_session(model, variant(rate, synth::WristMotion::Hold, 250, -1.0), seed, map).teleports, 1)
          << "the unchanged script, " << rate << " Hz, seed " << seed;
      EXPECT_EQ(run_session(model, variant(rate, synth::WristMotion::Rotate, 250, -1.0), seed, map).teleports, 0)
          << "turning, " << rate << " Hz, seed " << seed;
      EXPECT_EQ(run_session(model, variant(rate, synth::WristMotion::Hold, 900, -1.0), seed, map).teleports, 0)
          << "a working fist, " << rate << " Hz, seed " << seed;
      const Session sky = run_session(model, variant(rate, synth::WristMotion::Hold, 250, 1.0), seed, map);
      EXPECT_EQ(sky.teleports + sky.arms, 0) << "the sky, " << rate << " Hz, seed " << seed;
    }
  }
  // Off (the default), the script never jumps.
  EXPECT_EQ(run_session(model, synth::teleport_sequence(90.0), 1, map, default_config()).teleports, 0);
}

// A 15 m trip down the corridor: teleport hops (aimed 5 m ahead) against the
// reference's fist strokes (0.35 m each, at gains 1 and 4), on the same map and
// the same hand. Seconds until the eye is 15 m on, seconds with the arm raised
// (StepResult::arm_raised) and with a gesture held (the filter in a mode).
struct Trip {
  double seconds = -1.0;  // to 15 m; -1: never got there
  double arm_raised_s = 0.0, held_s = 0.0;
  int teleports = 0;
};
Trip trip(const GestureModel& model, const synth::Sequence& seq, const PipelineParams& params) {
  Pipeline pipeline(model, "gesture-pose.json", params, Pose{}, test::corridor_map());
  Trip t;
  std::optional<std::int64_t> start, previous;
  synth::render_sequence(seq, synth::TrackerNoise{}, 1, [&](const CaptureRow& row, std::optional<synth::Family>) {
    if (row.frame.hand != Hand::Right) return;
    const Pose* head = row.head ? &*row.head : nullptr;
    const StepResult& r = pipeline.step(row.frame, head);
    if (!start) start = row.frame.t_ns;
    const double dt = previous ? static_cast<double>(row.frame.t_ns - *previous) * 1e-9 : 0.0;
    previous = row.frame.t_ns;
    if (t.seconds < 0.0) {
      t.arm_raised_s += r.arm_raised ? dt : 0.0;
      t.held_s += r.hands[static_cast<std::size_t>(Hand::Right)].decision.mode != Mode::Fixed ? dt : 0.0;
      t.teleports += r.teleported ? 1 : 0;
      if (-eye_in_world(r.view, head).z() >= 15.0) t.seconds = static_cast<double>(row.frame.t_ns - *start) * 1e-9;
    }
  });
  return t;
}

TEST(TeleportMeasured, AFifteenMetreTripByTeleportTakesAFractionOfTheFistStrokesTime) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  const Trip hops = trip(model, synth::teleport_sequence(90.0, 5.0, 5), teleport_config());
  PipelineParams gain4 = default_config();
  gain4.locomotion.translation_gain = 4.0;
  const Trip strokes = trip(model, synth::ramp_walk_sequence(90.0, 50), default_config());
  const Trip strokes4 = trip(model, synth::ramp_walk_sequence(90.0, 20), gain4);
  std::printf("15 m trip: teleport %.1f s (%d hops, held %.1f s, arm raised %.1f s); fist strokes at gain 1 %.1f s "
              "(held %.1f s, arm raised %.1f s), at gain 4 %.1f s (held %.1f s, arm raised %.1f s)\n",
              hops.seconds, hops.teleports, hops.held_s, hops.arm_raised_s, strokes.seconds, strokes.held_s,
              strokes.arm_raised_s, strokes4.seconds, strokes4.held_s, strokes4.arm_raised_s);
  ASSERT_GT(hops.seconds, 0.0);
  ASSERT_GT(strokes.seconds, 0.0);
  ASSERT_GT(strokes4.seconds, 0.0);
  EXPECT_LT(hops.seconds, 0.5 * strokes4.seconds);
  EXPECT_LT(hops.held_s, strokes4.held_s);
}

// The arm held up to aim counts as raised (StepResult::arm_raised), though the view holds.
TEST(TeleportMeasured, AnAimHeldUpCountsAsArmRaised) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  Pipeline pipeline(model, "gesture-pose.json", teleport_config(), Pose{}, test::corridor_map());
  int marked = 0, marked_and_raised = 0, teleports = 0;
  synth::render_sequence(variant(90.0, synth::WristMotion::Hold, 250, -1.0, 0.1), synth::TrackerNoise{}, 1,
                         [&](const CaptureRow& row, std::optional<synth::Family>) {
                           if (row.frame.hand != Hand::Right) return;
                           const StepResult& r = pipeline.step(row.frame, row.head ? &*row.head : nullptr);
                           if (r.teleport_marker && r.mode == Mode::Fixed) {
                             ++marked;
                             marked_and_raised += r.arm_raised ? 1 : 0;
                           }
                           teleports += r.teleported ? 1 : 0;
                         });
  EXPECT_EQ(teleports, 1);
  EXPECT_GT(marked, 40);
  // Not those between the point and the squeeze, nor the blink before the jump: the filter is in no mode there.
  EXPECT_GT(marked_and_raised, marked * 3 / 4);
}

// 20 two-minute sessions per rate (80 min in all) unless
// HANDLOCO_TELEPORT_SESSIONS_PER_RATE asks for more: docs/locomotion.md's
// figure comes from a longer run of this same test.
std::uint64_t sessions_per_rate() {
  const char* value = std::getenv("HANDLOCO_TELEPORT_SESSIONS_PER_RATE");
  if (value != nullptr) return std::max<std::uint64_t>(1, std::strtoull(value, nullptr, 10));
#if defined(__SANITIZE_ADDRESS__)  // GCC's, which the asan preset builds with
  return 5;  // the sanitizer's run checks memory, not the rate (86 s for 20 under ASan on 2 cores)
#else
  return 20;
#endif
}

TEST(TeleportMeasured, NeverJumpsOnTheSynthesizersRandomSessionsOverAFloor) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  const auto map = test::corridor_map();
  Session total;
  const auto began = std::chrono::steady_clock::now();
  for (double rate : {72.0, 90.0}) {
    for (std::uint64_t seed = 1; seed <= sessions_per_rate(); ++seed) {
      synth::SequenceOptions o;
      o.seed = seed;
      o.duration_s = 120.0;
      o.rate_hz = rate;
      const Session s = run_session(model, synth::random_sequence(o), seed + 100, map);
      EXPECT_EQ(s.teleports, 0) << rate << " Hz, seed " << seed;
      total.teleports += s.teleports;
      total.arms += s.arms;
      total.fist_onsets += s.fist_onsets;
      total.seconds += s.seconds;
    }
  }
  EXPECT_GT(total.fist_onsets, 60 * sessions_per_rate());
  std::printf("random sessions over a floor: %.2f h, %d fist onsets, %d aims armed, %d teleports (%.1f s)\n",
              total.seconds / 3600.0, total.fist_onsets, total.arms, total.teleports,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
}

TEST(TeleportMeasured, NeverJumpsOnTheBundledDemoOverAFloor) {
  const GestureModel model = load_model(kAssets / "models/gesture-pose.json");
  ReplayOptions options;
  options.capture = kAssets / "captures/demo.capture.csv";
  options.model = kAssets / "models/gesture-pose.json";
  options.out_dir = test::output_dir();
  options.pipeline = teleport_config();
  options.collision_map = test::corridor_map();
  int teleports = 0, rotations = 0;
  Mode previous = Mode::Fixed;
  options.on_step = [&](const ReplayStep& s) {
    teleports += s.step.teleported ? 1 : 0;
    rotations += s.step.mode == Mode::Rotation && previous != Mode::Rotation ? 1 : 0;
    previous = s.step.mode;
  };
  run_replay(model, options);
  EXPECT_EQ(teleports, 0);
  EXPECT_GE(rotations, 1);  // its pointing still turns the view
}

}  // namespace
}  // namespace handloco
