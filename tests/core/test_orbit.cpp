// Orbit about a pointed-at target (orbit.hpp): the cone pick against brute
// force, the index finger's ray, and in the pipe: the picked target keeps its
// place in view (within 1 cm) through a turn, bare and under the comfort caps,
// while the head pivot of the reference moves it; no hit turns about the head;
// the target is released with the pointing and reported in trajectory.csv.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/pipe/orbit.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/replay/trajectory_writer.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

using test::pose_at;

std::shared_ptr<const PointIndex> map_of(std::vector<Eigen::Vector3f> points) {
  return std::make_shared<const PointIndex>(std::move(points));
}

Eigen::Quaterniond yaw(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
}

// Every point within the cone and range, nearest to the origin: what pick_target must find.
std::optional<Eigen::Vector3d> brute_pick(const std::vector<Eigen::Vector3f>& points, const Ray& ray,
                                          const OrbitParams& params) {
  const double cos_cone = std::cos(params.cone_half_angle_deg * std::numbers::pi / 180.0);
  std::optional<Eigen::Vector3d> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d v = p.cast<double>() - ray.origin;
    const double d = v.norm();
    if (d > params.max_range_m || v.dot(ray.direction) < cos_cone * d || !(d < best_d)) continue;
    best_d = d;
    best = p.cast<double>();
  }
  return best;
}

// The floor the operator stands on, y = 0, x and z in [-5, 5], 10 cm apart: with it the
// map's bounds (and the collision stage's tether) hold the eye, as a real scan's do.
std::vector<Eigen::Vector3f> with_floor(std::vector<Eigen::Vector3f> points) {
  for (int i = -50; i <= 50; ++i)
    for (int k = -50; k <= 50; ++k) points.emplace_back(0.1f * static_cast<float>(i), 0.0f, 0.1f * static_cast<float>(k));
  return points;
}

// A 5 x 5 x 5 cube of points, 1 cm apart, centred on `c`.
std::vector<Eigen::Vector3f> cube(const Eigen::Vector3d& c) {
  std::vector<Eigen::Vector3f> points;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) points.emplace_back((c + 0.01 * Eigen::Vector3d(i, j, k)).cast<float>());
  return points;
}

TEST(OrbitPick, FindsTheNearestPointInTheConeAsBruteForceDoes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-6.0f, 6.0f);
  std::vector<Eigen::Vector3f> points(20'000);
  for (auto& p : points) p = {coord(rng), coord(rng), coord(rng)};
  const PointIndex map(points);
  std::normal_distribution<double> dir(0.0, 1.0);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 300; ++trial) {
    OrbitParams params;
    params.cone_half_angle_deg = trial % 3 == 0 ? 1.0 : (trial % 3 == 1 ? 5.0 : 20.0);
    params.max_range_m = trial % 2 == 0 ? 10.0 : 3.0;
    const Ray ray{Eigen::Vector3d(coord(rng), coord(rng), coord(rng)) * 0.5,
                  Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized()};
    const auto expected = brute_pick(points, ray, params);
    const auto got = pick_target(map, ray, params);
    ASSERT_EQ(got.has_value(), expected.has_value()) << trial;
    if (got) {
      EXPECT_EQ(*got, *expected) << trial;
      ++hits;
    } else {
      ++misses;
    }
  }
  // Both outcomes happen, so the comparison means something either way.
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 10);
}

TEST(OrbitPick, TakesTheFirstSurfaceInsideTheConeAndRangeOnly) {
  const OrbitParams params;  // 5 degrees, 10 m
  std::vector<Eigen::Vector3f> points = cube({0, 0, -2});
  for (const auto& p : cube({0, 0, -4})) points.push_back(p);
  const PointIndex map(points);
  const Ray ahead{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ()};
  const auto front = pick_target(map, ahead, params);
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->z(), -1.98, 1e-6);  // the near cube's face, not the far cube
  // 4 degrees off still hits (the cone forgives a wobbling finger); 10 degrees off does not.
  for (const auto& [degrees, hit] : {std::pair{4.0, true}, std::pair{10.0, false}}) {
    const Ray off{Eigen::Vector3d::Zero(), yaw(degrees) * -Eigen::Vector3d::UnitZ()};
    EXPECT_EQ(pick_target(map, off, params).has_value(), hit) << degrees;
  }
  OrbitParams short_range = params;
  short_range.max_range_m = 1.5;
  EXPECT_FALSE(pick_target(map, ahead, short_range));
  const Ray behind{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  EXPECT_FALSE(pick_target(map, behind, params));
}

TEST(OrbitPick, AllocatesNothing) {
  const PointIndex map(cube({0, 0, -2}));
  const Ray ahead{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ()};
  long allocations = 0;
  std::optional<Eigen::Vector3d> hit;
  {
    test::AllocationCounter counter;
    hit = pick_target(map, ahead, OrbitParams{});
    allocations = counter.count();
  }
  EXPECT_TRUE(hit);
  EXPECT_EQ(allocations, 0);
}

TEST(OrbitPick, RejectsBadParameters) {
  for (const auto& [cone, range] : {std::pair{0.0, 10.0}, std::pair{46.0, 10.0}, std::pair{5.0, 0.0},
                                    std::pair{std::nan(""), 10.0}}) {
    OrbitParams p;
    p.cone_half_angle_deg = cone;
    p.max_range_m = range;
    EXPECT_THROW(validate(p), std::invalid_argument) << cone << " " << range;
  }
  EXPECT_EQ(rotation_pivot_from_name("pointed"), RotationPivot::Pointed);
  EXPECT_EQ(rotation_pivot_name(RotationPivot::Head), "head");
  EXPECT_FALSE(rotation_pivot_from_name("target"));
}

TEST(PointingRay, RunsAlongTheIndexFromItsTip) {
  const Pose wrist = pose_at({0.1, 1.2, -0.3}, yaw(30.0));
  const HandFrame hand = test::stick_hand(test::StickPose::Pointing, wrist, 0);
  const auto ray = pointing_ray(hand);
  ASSERT_TRUE(ray);
  EXPECT_TRUE(ray->origin.isApprox(hand[Joint::IndexTip].position.cast<double>(), 1e-6));
  EXPECT_TRUE(ray->direction.isApprox(yaw(30.0) * -Eigen::Vector3d::UnitZ(), 1e-6));
  HandFrame lost = hand;
  lost[Joint::IndexTip].flags = 0;
  EXPECT_FALSE(pointing_ray(lost));
  HandFrame collapsed = hand;
  collapsed[Joint::IndexTip].position = collapsed[Joint::IndexProximal].position;
  EXPECT_FALSE(pointing_ray(collapsed));
}

// ---- in the pipe

const Pose kHead = pose_at({0.0, 1.6, 0.0});
const Pose kWrist = pose_at({0.1, 1.2, -0.3});

// The target the stick hand at kWrist aims at, 2 m down its index.
Eigen::Vector3d aimed_target() {
  const auto ray = pointing_ray(test::stick_hand(test::StickPose::Pointing, kWrist, 0));
  return ray->origin + 2.0 * ray->direction;
}

// The operator's view of a world point: where it is relative to the eye (head in the world).
Eigen::Vector3d in_view(const Pose& view, const Eigen::Vector3d& world_point) {
  const Eigen::Quaterniond q = view.orientation * kHead.orientation;
  const Eigen::Vector3d eye = view.position + view.orientation * kHead.position;
  return q.conjugate() * (world_point - eye);
}

struct Turn {
  std::vector<StepResult> steps;
  std::size_t turned = 0;  // the index of the last pointing frame, at the end of the turn
  const StepResult& end() const { return steps[turned]; }
};

// Points still for kHold frames (the filter engages and picks the target),
// then turns the wrist to the left by `degrees` over `frames` frames, then
// shows a flat hand for `flat_frames`.
constexpr int kHold = 10;
// With `glitch_at` >= 0 the tracker loses the hand on that one frame (inactive).
Turn turn(Pipeline& pipeline, double degrees, int frames, int flat_frames = 10, int glitch_at = -1) {
  Turn out;
  for (int i = 0; i <= kHold + frames + flat_frames; ++i) {
    const bool pointing = i <= kHold + frames;
    Pose wrist = kWrist;
    wrist.orientation = yaw(degrees * std::clamp(i - kHold, 0, frames) / frames);
    HandFrame hand =
        test::stick_hand(pointing ? test::StickPose::Pointing : test::StickPose::Flat, wrist, i * test::kFrameNs);
    if (i == glitch_at) hand.active = false;
    out.steps.push_back(pipeline.step(hand, &kHead));
  }
  out.turned = static_cast<std::size_t>(kHold + frames);
  return out;
}

PipelineParams pointed(PipelineParams params) {
  params.orbit.pivot = RotationPivot::Pointed;
  return params;
}

// The largest drift of the target's place in view from where it was at the start, over the pointing frames.
double view_drift(const Turn& t, const Eigen::Vector3d& target) {
  const Eigen::Vector3d start = in_view(t.steps.front().view, target);
  double worst = 0.0;
  for (std::size_t i = 0; i <= t.turned; ++i) worst = std::max(worst, (in_view(t.steps[i].view, target) - start).norm());
  return worst;
}

// The acceptance test: a picked target stays fixed in view, within 1 cm, over a 60 degree turn.
TEST(OrbitPipe, PickedTargetStaysFixedInViewThroughATurn) {
  const Eigen::Vector3d target = aimed_target();
  std::vector<Eigen::Vector3f> points = cube(target);
  for (const auto& p : cube(target + Eigen::Vector3d(0, 0, -3))) points.push_back(p);  // something behind
  const auto map = map_of(with_floor(points));
  struct Case {
    const char* name;
    PipelineParams params;
    int frames;  // 60 degrees over this many 72 Hz frames
  };
  const Case cases[] = {
      {"bare pipe", pointed({}), 72},
      // 90 degrees/s: the 60 degrees/s comfort cap binds, and it turns about the same pivot.
      {"default config, capped", pointed(test::hand_built_config()), 48},
  };
  for (const Case& c : cases) {
    Pipeline pipeline(test::hand_built_model(), "hand-built", c.params, Pose{}, map);
    const Turn t = turn(pipeline, 60.0, c.frames);
    const StepResult& mid = t.end();
    ASSERT_EQ(mid.mode, Mode::Rotation) << c.name;
    ASSERT_TRUE(mid.orbit_target) << c.name;
    // The picked point is the cube's face the finger aims at.
    EXPECT_LT((*mid.orbit_target - target).norm(), 0.03) << c.name;
    EXPECT_LT(view_drift(t, *mid.orbit_target), 0.01) << c.name;
    // ... while the view really turned, and the eye swung round the target at its distance.
    EXPECT_GT(t.steps.front().view.orientation.angularDistance(mid.view.orientation), 0.5) << c.name;
    const auto eye = [](const Pose& v) { return Eigen::Vector3d(v.position + v.orientation * kHead.position); };
    EXPECT_GT((eye(mid.view) - eye(t.steps.front().view)).norm(), 0.5) << c.name;
    EXPECT_NEAR((eye(mid.view) - *mid.orbit_target).norm(), (eye(t.steps.front().view) - *mid.orbit_target).norm(),
                1e-3)
        << c.name;
    // Released with the pointing.
    EXPECT_EQ(t.steps.back().mode, Mode::Fixed) << c.name;
    EXPECT_FALSE(t.steps.back().orbit_target) << c.name;
    std::printf("%s: target drifted %.2e m in view over the turn (%.1f degrees turned)\n", c.name,
                view_drift(t, *mid.orbit_target),
                t.steps.front().view.orientation.angularDistance(mid.view.orientation) * 180.0 / std::numbers::pi);
  }
}

TEST(OrbitPipe, ATrackingGlitchKeepsTheTarget) {
  // One lost frame halfway through the turn: the filter gates it and resumes the
  // rotation; the engagement, its target and the target's place in view go on.
  const Eigen::Vector3d target = aimed_target();
  Pipeline pipeline(test::hand_built_model(), "hand-built", pointed(test::hand_built_config()), Pose{},
                    map_of(with_floor(cube(target))));
  const Turn t = turn(pipeline, 40.0, 48, 10, kHold + 24);
  const StepResult& glitch = t.steps[kHold + 24];
  ASSERT_EQ(glitch.filter_state, FilterState::Gated);
  ASSERT_TRUE(t.steps[kHold + 23].orbit_target);
  ASSERT_TRUE(t.end().orbit_target);
  EXPECT_EQ(*t.end().orbit_target, *t.steps[kHold + 23].orbit_target);
  EXPECT_LT(view_drift(t, *t.end().orbit_target), 0.01);
}

TEST(OrbitPipe, TheHeadPivotMovesTheTargetInView) {
  const Eigen::Vector3d target = aimed_target();
  Pipeline head_pivot(test::hand_built_model(), "hand-built", PipelineParams{}, Pose{},
                      map_of(with_floor(cube(target))));
  const Turn t = turn(head_pivot, 60.0, 72);
  EXPECT_FALSE(t.end().orbit_target);
  EXPECT_GT(view_drift(t, target), 1.0);  // the reference turns the target out of the way
}

TEST(OrbitPipe, NoHitTurnsAboutTheHead) {
  // The only points are off to the side, far outside the finger's cone.
  Pipeline pipeline(test::hand_built_model(), "hand-built", pointed({}), Pose{},
                    map_of(with_floor(cube({3.0, 1.2, 0.0}))));
  const Turn t = turn(pipeline, 60.0, 72);
  ASSERT_EQ(t.end().mode, Mode::Rotation);
  EXPECT_FALSE(t.end().orbit_target);
  const auto eye = [](const Pose& v) { return Eigen::Vector3d(v.position + v.orientation * kHead.position); };
  EXPECT_LT((eye(t.end().view) - eye(t.steps.front().view)).norm(), 1e-9);  // the head stays put
}

TEST(OrbitPipe, WithoutAMapTheSettingTurnsAboutTheHead) {
  Pipeline with_setting(test::hand_built_model(), "hand-built", pointed({}));
  Pipeline reference(test::hand_built_model(), "hand-built", PipelineParams{});
  const Turn a = turn(with_setting, 60.0, 72);
  const Turn b = turn(reference, 60.0, 72);
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].view.position, b.steps[i].view.position) << i;
    EXPECT_EQ(a.steps[i].view.orientation.coeffs(), b.steps[i].view.orientation.coeffs()) << i;
  }
}

TEST(OrbitPipe, TrajectoryCsvReportsTheTargetWhileItIsOrbited) {
  const Eigen::Vector3d target = aimed_target();
  Pipeline pipeline(test::hand_built_model(), "hand-built", pointed({}), Pose{}, map_of(with_floor(cube(target))));
  const Turn t = turn(pipeline, 30.0, 10);
  const auto path = test::output_dir() / "trajectory.csv";
  {
    TrajectoryWriter writer(path, {"fist", "pointing", "unknown"});
    for (const StepResult& s : t.steps) writer.write(0, Hand::Right, s);
    writer.commit();
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, kTrajectoryHeader);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), t.steps.size());
  const auto tail = [](const std::string& row, int cells) {  // the last `cells` cells
    std::size_t at = row.size();
    for (int i = 0; i < cells; ++i) at = row.rfind(',', at - 1);
    return row.substr(at + 1);
  };
  // The target's three cells come before the teleport and ground flags.
  const auto target_cells = [&tail](const std::string& row) {
    const std::string last5 = tail(row, 5);
    return last5.substr(0, last5.size() - 4);
  };
  EXPECT_EQ(tail(rows.back(), 2), "0,0");      // no teleport, no ground following
  EXPECT_EQ(target_cells(rows.back()), ",,");  // flat hand: no target
  const std::string cells = target_cells(rows[t.turned]);
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(cells.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3) << cells;
  EXPECT_EQ(Eigen::Vector3d(x, y, z), *t.end().orbit_target);  // shortest round-trip digits
}

}  // namespace
}  // namespace handloco
