// Ground following (ground.hpp): the follower on its own over the ramp, steps
// and gap course (height on the flat parts, the rise and descent rates, held
// over the gap, a crouch passed through, a step too high not climbed), and in
// the pipe: the scripted ramp walk through the shipped model keeps the eye at
// standing height with the hand's rise ignored, and off, the hand's rise
// moves the eye as it always did.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/terrain_map.hpp"
#include "core/test_hands.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/ground.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/synth/locomotion_scripts.hpp"

namespace handloco {
namespace {

constexpr double kDt = 1.0 / 90.0;

struct Walk {
  double worst_flat_error = 0.0;  // |eye - floor - eye height| on the flat parts
  double fastest_rise = 0.0;      // m/s of the feet
  double fastest_descent = 0.0;
  double gap_height_change = 0.0;  // over the gap
  double final_eye_y = 0.0;
};

// The view carried down -Z at `speed`, the follower's lift applied each step as the pipe does.
// Down the course (-Z) or back up it (+Z: the steps are then steps up).
Walk walk_the_course(const GroundParams& params, double speed, bool back = false, double head_y = 1.6) {
  const auto map = test::course_map();
  GroundFollower follower(params, FloorParams{});
  Pose view;
  const Pose head = test::pose_at({0.0, head_y, 0.0});
  Walk w;
  double previous_feet = 0.0;
  std::optional<double> gap_eye;
  bool first = true;
  for (double d = 0.0; d < 16.0; d += speed * kDt) {
    const double z = back ? -15.5 + d : 0.5 - d;
    view.position.z() = z;
    const GroundOutput& out = follower.update(*map, view, &head, kDt);
    view.position.y() += out.lift_m;
    const double eye = view.position.y() + head_y;
    if (!first) {
      w.fastest_rise = std::max(w.fastest_rise, (out.feet_m - previous_feet) / kDt);
      w.fastest_descent = std::max(w.fastest_descent, (previous_feet - out.feet_m) / kDt);
    }
    first = false;
    previous_feet = out.feet_m;
    const std::optional<double> floor = test::course_height(z);
    // Flat: the course is level here and the last change is 0.5 s of walking behind.
    const bool flat = floor && !(z < -3.0 && z > -6.0) && !test::near_a_change(z, 0.5 * speed + 0.3);
    if (flat) w.worst_flat_error = std::max(w.worst_flat_error, std::abs(eye - *floor - params.eye_height_m - (head_y - 1.6)));
    if (z < -11.25 && z > -11.55) {  // well inside the gap
      if (!gap_eye) gap_eye = eye;
      w.gap_height_change = std::max(w.gap_height_change, std::abs(eye - *gap_eye));
    }
    w.final_eye_y = eye;
  }
  return w;
}

TEST(GroundFollower, KeepsStandingHeightOnTheFlatAndTakesNoStepFasterThanItsRates) {
  GroundParams params;
  params.enabled = true;
  for (double speed : {0.7, 1.4}) {
    const Walk w = walk_the_course(params, speed);
    EXPECT_LT(w.worst_flat_error, 0.03) << speed;
    EXPECT_LE(w.fastest_rise, params.rise_rate_mps + 1e-9) << speed;
    EXPECT_LE(w.fastest_descent, params.descend_rate_mps + 1e-9) << speed;
    EXPECT_GT(w.fastest_rise, 0.9 * speed * 0.5 / 3.0) << speed;  // it followed the ramp up
    EXPECT_EQ(w.gap_height_change, 0.0) << speed;                   // held, bit for bit, over the gap
    EXPECT_NEAR(w.final_eye_y, 1.6, 0.03) << speed;
    std::printf("ground: %.1f m/s down the course: worst flat error %.4f m, fastest rise %.3f m/s, descent %.3f m/s\n",
                speed, w.worst_flat_error, w.fastest_rise, w.fastest_descent);
    // Back up it: the steps are climbed, no faster than the rise rate.
    const Walk up = walk_the_course(params, speed, true);
    EXPECT_LT(up.worst_flat_error, 0.03) << speed;
    EXPECT_LE(up.fastest_rise, params.rise_rate_mps + 1e-9) << speed;
    EXPECT_GT(up.fastest_rise, 0.99 * params.rise_rate_mps) << speed;  // a step, taken at the rate
    EXPECT_EQ(up.gap_height_change, 0.0) << speed;
    EXPECT_NEAR(up.final_eye_y, 1.6, 0.03) << speed;
    std::printf("ground: %.1f m/s up the course: worst flat error %.4f m, fastest rise %.3f m/s, descent %.3f m/s\n",
                speed, up.worst_flat_error, up.fastest_rise, up.fastest_descent);
  }
}

TEST(GroundFollower, ACrouchPassesThroughAndTheRatesAreTheConfigs) {
  GroundParams params;
  params.enabled = true;
  const auto map = test::course_map();
  GroundFollower follower(params, FloorParams{});
  Pose view;
  const Pose standing = test::pose_at({0.0, 1.7, 0.0});
  const Pose crouched = test::pose_at({0.0, 1.2, 0.0});
  // Standing at 1.7 m in tracking: the eye eases down to the set 1.6 m at the descent rate.
  for (int i = 0; i < 90; ++i) view.position.y() += follower.update(*map, view, &standing, kDt).lift_m;
  EXPECT_NEAR(view.position.y() + 1.7, 1.6, 1e-9);
  // The crouch: the eye 0.5 m lower at once, no lift against it.
  const GroundOutput& out = follower.update(*map, view, &crouched, kDt);
  EXPECT_NEAR(out.lift_m, 0.0, 1e-9);
  EXPECT_NEAR(view.position.y() + 1.2, 1.6 - 0.5, 1e-9);
}

TEST(GroundFollower, AStepHigherThanMaxStepIsAWallNotAFloor) {
  std::vector<Eigen::Vector3f> points;
  for (double z = 1.0; z >= -4.0; z -= 0.03)
    for (double x = -1.0; x <= 1.0; x += 0.03) points.emplace_back(x, z < -2.0 ? 0.6 : 0.0, z);
  const PointIndex map(points);
  GroundParams params;
  params.enabled = true;
  GroundFollower follower(params, FloorParams{});
  const Pose head = test::pose_at({0.0, 1.6, 0.0});
  Pose view;
  for (double z = 0.0; z > -3.5; z -= 0.01) {
    view.position.z() = z;
    view.position.y() += follower.update(map, view, &head, kDt).lift_m;
  }
  EXPECT_EQ(view.position.y(), 0.0);  // 0.6 m up is over max_step_m 0.3: held, not climbed
  params.max_step_m = 0.7;
  GroundFollower climber(params, FloorParams{});
  view = Pose{};
  for (double z = 0.0; z > -3.5; z -= 0.01) {
    view.position.z() = z;
    view.position.y() += climber.update(map, view, &head, kDt).lift_m;
  }
  EXPECT_NEAR(view.position.y(), 0.6, 1e-6);
}

TEST(GroundFollower, RejectsBadParameters) {
  EXPECT_NO_THROW(validate(GroundParams{}));
  GroundParams p;
  p.eye_height_m = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.max_step_m = -0.1;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.rise_rate_mps = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.descend_rate_mps = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// ---- in the pipe: the scripted ramp walk through the shipped model

const std::filesystem::path kAssets = std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets";

struct PipeWalk {
  double worst_flat_error = 0.0;
  double distance = 0.0;   // down -Z
  double eye_rise = 0.0;   // the eye's highest rise above the start, on the first flat part
  int followed = 0, frames = 0;
};

PipeWalk ramp_walk(bool ground_on, double rate_hz, std::uint64_t seed) {
  PipelineParams params = default_config();
  params.locomotion.translation_gain = 4.0;
  params.ground.enabled = ground_on;
  Pipeline pipeline(load_model(kAssets / "models/gesture-pose.json"), "gesture-pose.json", params, Pose{},
                    test::course_map());
  PipeWalk w;
  synth::render_sequence(synth::ramp_walk_sequence(rate_hz), synth::TrackerNoise{}, seed,
                         [&](const CaptureRow& row, std::optional<synth::Family>) {
                           const Pose* head = row.head ? &*row.head : nullptr;
                           const StepResult& s = pipeline.step(row.frame, head);
                           const Eigen::Vector3d eye = eye_in_world(s.view, head);
                           ++w.frames;
                           w.followed += s.ground_followed ? 1 : 0;
                           w.distance = std::max(w.distance, -eye.z());
                           if (eye.z() > -2.5) w.eye_rise = std::max(w.eye_rise, eye.y() - head->position.y());
                           const std::optional<double> floor = test::course_height(eye.z());
                           if (ground_on && floor && !(eye.z() < -3.0 && eye.z() > -6.0) &&
                               !test::near_a_change(eye.z(), 1.0)) {
                             // The head's own sway (it is the eye) passes through: compared with it.
                             const double expected = *floor + params.ground.eye_height_m + (head->position.y() - 1.6);
                             w.worst_flat_error = std::max(w.worst_flat_error, std::abs(eye.y() - expected));
                           }
                         });
  return w;
}

TEST(GroundPipe, TheScriptedRampWalkKeepsStandingHeightAndIgnoresTheHandsRise) {
  for (double rate : {72.0, 90.0}) {
    for (std::uint64_t seed : {1u, 2u}) {
      const PipeWalk on = ramp_walk(true, rate, seed);
      EXPECT_GT(on.distance, 12.0) << rate << " Hz, seed " << seed;  // across the ramp, the steps and the gap
      EXPECT_LT(on.worst_flat_error, 0.03) << rate << " Hz, seed " << seed;
      EXPECT_LT(on.eye_rise, 0.03) << rate << " Hz, seed " << seed;
      EXPECT_GT(on.followed, on.frames * 8 / 10) << rate << " Hz, seed " << seed;
      std::printf("ramp walk %.0f Hz seed %llu: %.1f m, worst flat error %.4f m, %d of %d frames followed\n", rate,
                  static_cast<unsigned long long>(seed), on.distance, on.worst_flat_error, on.followed, on.frames);
      // Off: the strokes' 6 cm rises (x4 gain) lift the eye as the reference does.
      const PipeWalk off = ramp_walk(false, rate, seed);
      EXPECT_GT(off.eye_rise, 0.15) << rate << " Hz, seed " << seed;
      EXPECT_EQ(off.followed, 0);
    }
  }
}

}  // namespace
}  // namespace handloco
