// Collision and tether (collision.hpp): the eye sphere against walls, a
// corridor, a corner and the map's edge, and in the pipe: disabled is no map,
// the blocked motion is dropped (no dead zone behind the wall), and the
// bundled demo with a 5x gain stops in front of a wall it passes without one.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "core/test_hands.hpp"
#include "core/wall_map.hpp"
#include "handloco/pipe/collision.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/replay/replay.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

constexpr double kRadius = 0.25;

// Points every `spacing` on the rectangle origin + s·u + t·v, s, t in [0, 1].
void add_plane(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
               const Eigen::Vector3d& v, double spacing) {
  const int nu = static_cast<int>(u.norm() / spacing), nv = static_cast<int>(v.norm() / spacing);
  for (int i = 0; i <= nu; ++i) {
    for (int j = 0; j <= nv; ++j) points.push_back((origin + u * i / nu + v * j / nv).cast<float>());
  }
}

std::shared_ptr<const PointIndex> map_of(std::vector<Eigen::Vector3f> points) {
  return std::make_shared<const PointIndex>(std::move(points));
}

// The wall z = 0, x in [-2, 2], y in [0, 3], 2 cm spacing.
std::shared_ptr<const PointIndex> wall() {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-2, 0, 0}, {4, 0, 0}, {0, 3, 0}, 0.02);
  return map_of(points);
}

Pose at(const Eigen::Vector3d& position) { return test::pose_at(position); }

double brute_clearance(const PointIndex& map, const Eigen::Vector3d& eye) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : map.points()) best = std::min(best, (p.cast<double>() - eye).norm());
  return best;
}

// Drives the constraint with views stepping by `step` per frame (no head: the eye is the view's origin).
std::vector<Eigen::Vector3d> walk(CollisionConstraint& c, const Eigen::Vector3d& start, const Eigen::Vector3d& step,
                                  int frames) {
  std::vector<Eigen::Vector3d> eyes;
  Pose target = at(start);
  for (int i = 0; i <= frames; ++i) {
    const CollisionOutput& out = c.update(target, nullptr);
    eyes.push_back(out.eye);
    target = out.view;  // as the pipe does: locomotion continues from the shown view
    target.position += step;
  }
  return eyes;
}

TEST(Collision, EyeMovingStraightAtAWallStopsAtItsRadiusFromIt) {
  CollisionConstraint c({true, kRadius, 1.0}, wall());
  const auto eyes = walk(c, {0.0, 1.5, 1.0}, {0.0, 0.0, -0.02}, 100);  // 2 m of motion, the wall 1 m ahead
  EXPECT_NEAR(eyes.back().z(), kRadius, 1e-4);
  EXPECT_NEAR(eyes.back().x(), 0.0, 1e-9);
  EXPECT_NEAR(eyes.back().y(), 1.5, 1e-9);
  EXPECT_TRUE(c.last().limited);
  EXPECT_NEAR(c.last().clearance_m, kRadius, 1e-4);
  for (const auto& e : eyes) EXPECT_GE(brute_clearance(c.map(), e), kRadius - 1e-6);
}

TEST(Collision, AJumpFarPastTheWallInOneFrameStopsAtItToo) {
  CollisionConstraint c({true, kRadius, 20.0}, wall());
  c.update(at({0.3, 1.5, 1.0}), nullptr);
  const CollisionOutput& out = c.update(at({0.3, 1.5, -9.0}), nullptr);  // 10 m: swept in stretches of r
  EXPECT_NEAR(out.eye.z(), kRadius, 1e-4);
  EXPECT_TRUE(out.limited);
}

TEST(Collision, ObliqueApproachSlidesAlongTheWallKeepingTheTangentialMotion) {
  CollisionConstraint c({true, kRadius, 1.0}, wall());
  // 30 degrees off the wall's normal: 1.6 cm into the wall and 1 cm along it per frame.
  const Eigen::Vector3d step(0.01, 0.0, -0.016);
  const auto eyes = walk(c, {-1.0, 1.5, 0.5}, step, 100);
  // It reaches the wall after (0.5 - r) / 0.016 = 16 frames; from there on it slides.
  EXPECT_NEAR(eyes.back().z(), kRadius, 1e-3);
  const double along = eyes.back().x() - eyes[20].x();
  EXPECT_NEAR(along, 80 * step.x(), 0.02 * 80 * step.x());  // at least 98 % of the tangential motion kept
  for (const auto& e : eyes) EXPECT_GE(brute_clearance(c.map(), e), kRadius - 1e-6);
}

TEST(Collision, CorridorKeepsTheEyeBetweenItsWallsWhileItMovesOn) {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-0.5, 0, -10}, {0, 0, 12}, {0, 3, 0}, 0.02);
  add_plane(points, {0.5, 0, -10}, {0, 0, 12}, {0, 3, 0}, 0.02);
  CollisionConstraint c({true, kRadius, 1.0}, map_of(points));
  // Down the corridor and drifting sideways into its right wall.
  const auto eyes = walk(c, {0.0, 1.5, 0.0}, {0.01, 0.0, -0.03}, 200);
  EXPECT_NEAR(eyes.back().x(), 0.5 - kRadius, 1e-3);
  EXPECT_NEAR(eyes.back().z(), -6.0, 0.03 * 6.0);
  for (const auto& e : eyes) EXPECT_GE(brute_clearance(c.map(), e), kRadius - 1e-6);
}

TEST(Collision, CornerHoldsTheEyeOutOfBothWalls) {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-2, 0, 0}, {4, 0, 0}, {0, 3, 0}, 0.02);   // z = 0
  add_plane(points, {1, 0, 0}, {0, 0, 2}, {0, 3, 0}, 0.02);    // x = 1
  CollisionConstraint c({true, kRadius, 1.0}, map_of(points));
  const auto eyes = walk(c, {0.0, 1.5, 1.0}, {0.02, 0.0, -0.02}, 150);
  EXPECT_NEAR(eyes.back().x(), 1.0 - kRadius, 1e-3);
  EXPECT_NEAR(eyes.back().z(), kRadius, 1e-3);
  for (const auto& e : eyes) EXPECT_GE(brute_clearance(c.map(), e), kRadius - 1e-6);
}

TEST(Collision, TetherStopsTheEyeAtTheMapsBoundsPlusTheMargin) {
  // A floor patch: bounds x, z in [-1, 1], y = 0.
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-1, 0, -1}, {2, 0, 0}, {0, 0, 2}, 0.05);
  CollisionConstraint c({true, kRadius, 0.5}, map_of(points));
  const auto eyes = walk(c, {0.0, 0.3, 0.0}, {0.03, 0.02, 0.0}, 100);  // out over the edge and up
  EXPECT_DOUBLE_EQ(eyes.back().x(), 1.5);
  EXPECT_DOUBLE_EQ(eyes.back().y(), 0.5);
  EXPECT_TRUE(c.last().limited);
}

TEST(Collision, AnEyeOutsideTheTetherMayComeCloserButNotGoFarther) {
  const auto map = map_of({Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1)});
  CollisionConstraint c({true, kRadius, 0.0}, map);
  const Eigen::Vector3d start(5, 0.5, 0.5);
  EXPECT_EQ(c.update(at(start), nullptr).eye, start);  // no teleport into the box
  EXPECT_EQ(c.update(at({6, 0.5, 0.5}), nullptr).eye, start);
  EXPECT_EQ(c.update(at({4, 0.5, 0.5}), nullptr).eye, Eigen::Vector3d(4, 0.5, 0.5));
}

TEST(Collision, NothingNearIsTheTargetBitForBit) {
  CollisionConstraint c({true, kRadius, 1.0}, wall());
  Pose target;
  target.position = {0.1234567, 1.3, 1.1};
  target.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Pose head = at({0.05, 1.6, -0.02});
  for (int i = 0; i < 20; ++i) {
    target.position.z() -= 0.01;
    const CollisionOutput& out = c.update(target, &head);
    EXPECT_FALSE(out.limited);
    EXPECT_EQ(out.view.position, target.position);
    EXPECT_EQ(out.view.orientation.coeffs(), target.orientation.coeffs());
  }
}

TEST(Collision, TheEyeIsTheHeadInTheWorldAndTurningAboutItMovesNothing) {
  CollisionConstraint c({true, kRadius, 1.0}, wall());
  const Pose head = at({0.3, 1.6, -0.2});
  Pose view = at({0.0, 0.0, 0.5});  // eye at z = 0.3: just clear of the wall
  EXPECT_FALSE(c.update(view, &head).limited);
  EXPECT_NEAR(c.last().eye.z(), 0.3, 1e-12);
  for (int deg = 5; deg <= 90; deg += 5) {
    // Turn about the head: P_v = eye − R h keeps the eye where it is.
    const Eigen::Vector3d eye = view.position + view.orientation * head.position;
    Pose turned;
    turned.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
    turned.position = eye - turned.orientation * head.position;
    const CollisionOutput& out = c.update(turned, &head);
    EXPECT_LT((out.eye - eye).norm(), 1e-9);
    EXPECT_EQ(out.view.orientation.coeffs(), turned.orientation.coeffs());
  }
}

TEST(Collision, AnEyeThatStartsInsideIsPushedOut) {
  CollisionConstraint c({true, kRadius, 1.0}, wall());
  const CollisionOutput& out = c.update(at({0.0, 1.5, 0.1}), nullptr);
  EXPECT_TRUE(out.limited);
  EXPECT_NEAR(out.eye.z(), kRadius, 1e-3);
  EXPECT_GE(brute_clearance(c.map(), out.eye), kRadius - 1e-6);
}

TEST(Collision, RejectsBadParametersAndNoMap) {
  EXPECT_THROW(CollisionConstraint({true, 0.0, 1.0}, wall()), std::invalid_argument);
  EXPECT_THROW(CollisionConstraint({true, kRadius, -1.0}, wall()), std::invalid_argument);
  EXPECT_THROW(CollisionConstraint({true, kRadius, 1.0}, nullptr), std::invalid_argument);
}

// ---- in the pipe

// A right fist whose wrist follows `wrist_z(i)` (tracking, metres) for `frames` frames, head at 1.6 m.
std::vector<Pose> pipe_views(Pipeline& pipeline, int frames, const std::function<double(int)>& wrist_z) {
  const Pose head = at({0.0, 1.6, 0.0});
  std::vector<Pose> views;
  for (int i = 0; i < frames; ++i) {
    const Pose wrist = at({0.1, 1.2, wrist_z(i)});
    views.push_back(pipeline.step(test::stick_hand(test::StickPose::Fist, wrist, i * test::kFrameNs), &head).view);
  }
  return views;
}

PipelineParams gained(double gain, PipelineParams params) {
  params.locomotion.translation_gain = gain;
  return params;
}

TEST(CollisionPipe, DisabledWithAMapIsBitIdenticalToNoMap) {
  // The fist would carry the eye 1.5 m forward, through a wall 0.6 m ahead.
  const auto forward = [](int i) { return -0.3 - 0.005 * i; };
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-2, 0, -0.6}, {4, 0, 0}, {0, 3, 0}, 0.02);
  PipelineParams off = gained(5.0, {});  // the bare pipe: every frame of the fist moves the view
  off.collision.enabled = false;
  Pipeline without(test::hand_built_model(), "hand-built", off);
  Pipeline disabled(test::hand_built_model(), "hand-built", off, Pose{}, map_of(points));
  const auto a = pipe_views(without, 60, forward);
  const auto b = pipe_views(disabled, 60, forward);
  ASSERT_LT(a.back().position.z(), -0.6 - kRadius);  // it does pass the wall
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position) << i;
    EXPECT_EQ(a[i].orientation.coeffs(), b[i].orientation.coeffs()) << i;
  }
  EXPECT_FALSE(disabled.last().collision_limited);
  EXPECT_FALSE(disabled.last().clearance_m.has_value());
}

TEST(CollisionPipe, BlockedMotionIsDroppedSoBackingOffMovesTheViewAtOnce) {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-2, 0, -0.6}, {4, 0, 0}, {0, 3, 0}, 0.02);
  // The bare pipe (no smoothing lag, no acceleration cap), gain 5.
  Pipeline pipeline(test::hand_built_model(), "hand-built", gained(5.0, {}), Pose{}, map_of(points));
  // 30 cm of wrist forward (1.5 m of view at gain 5: far into the wall), then 4 cm back.
  const auto forward_then_back = [](int i) { return i < 60 ? -0.3 - 0.005 * i : -0.595 + 0.005 * (i - 59); };
  const auto views = pipe_views(pipeline, 68, forward_then_back);
  const double at_wall = views[59].position.z();
  EXPECT_NEAR(at_wall, -0.6 + kRadius, 1e-3);  // the eye (view + head) stopped at the radius
  EXPECT_TRUE(pipeline.last().clearance_m.has_value());
  // Backing off moves the view back at once, by the gain times the wrist's way back (4 cm
  // since frame 59): no stored-up motion behind the wall to undo first.
  EXPECT_NEAR(views.back().position.z() - at_wall, 5.0 * 0.04, 1e-6);
}

TEST(CollisionPipe, AMapSetMidSessionActsFromTheNextStep) {
  // The live map: no map for the first 20 frames of a fist pushing forward, then the wall.
  std::vector<Eigen::Vector3f> points;
  add_plane(points, {-2, 0, -1.2}, {4, 0, 0}, {0, 3, 0}, 0.02);
  Pipeline pipeline(test::hand_built_model(), "hand-built", gained(5.0, {}));
  const Pose head = at({0.0, 1.6, 0.0});
  double nearest = 0.0;
  for (int i = 0; i < 80; ++i) {
    if (i == 20) pipeline.set_map(map_of(points));
    const Pose wrist = at({0.1, 1.2, -0.3 - 0.005 * i});
    const StepResult& s = pipeline.step(test::stick_hand(test::StickPose::Fist, wrist, i * test::kFrameNs), &head);
    EXPECT_EQ(s.clearance_m.has_value(), i >= 20) << i;
    nearest = std::min(nearest, eye_in_world(s.view, &head).z());
  }
  EXPECT_NEAR(nearest, -1.2 + kRadius, 1e-3);  // 80 frames at gain 5 would carry it 2 m: stopped at the wall
  pipeline.set_map(nullptr);
  EXPECT_FALSE(pipeline.step(test::stick_hand(test::StickPose::Fist, at({0.1, 1.2, -0.7}), 80 * test::kFrameNs), &head)
                   .clearance_m);
}

// The acceptance test: the bundled demo, translation gain 5, a wall 0.6 m in front of the start view.
TEST(CollisionPipe, DemoWithFiveTimesTheGainStopsInFrontOfTheWallAndPassesItWithoutTheMap) {
  const std::filesystem::path assets = std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets";
  const GestureModel model = load_model(assets / "models/gesture-pose.json");
  const auto replay = [&](std::shared_ptr<const PointIndex> map, const std::string& name, double* min_eye_z) {
    ReplayOptions options;
    options.capture = assets / "captures/demo.capture.csv";
    options.model = assets / "models/gesture-pose.json";
    options.out_dir = test::output_dir() / name;
    options.pipeline = gained(5.0, default_config());
    options.collision_map = std::move(map);
    *min_eye_z = std::numeric_limits<double>::infinity();
    options.on_step = [&](const ReplayStep& s) {
      *min_eye_z = std::min(*min_eye_z, eye_in_world(s.step.view, s.head).z());
    };
    return run_replay(model, options);
  };
  double with_wall = 0.0, without = 0.0;
  const auto walled = replay(map_of(test::wall_map_points()), "wall", &with_wall);
  const auto open = replay(nullptr, "open", &without);
  EXPECT_LT(without, test::kWallZ - kRadius);        // through the wall without the map
  // Stopped in front of it with the map: at the radius from its points, which lets the sphere dip
  // between the points of a 2 cm grid by up to s²/(8r) = 0.2 mm towards the wall's plane.
  EXPECT_GE(with_wall, test::kWallZ + kRadius - 0.5e-3);
  EXPECT_LT(with_wall, test::kWallZ + kRadius + 0.01);  // ... right at it, not short of it
  EXPECT_GT(walled["collision_limited_frames"].get<int>(), 0);
  EXPECT_NEAR(walled["min_clearance_m"].get<double>(), kRadius, 1e-5);
  EXPECT_GE(walled["min_clearance_m"].get<double>(), kRadius - 1e-6);
  EXPECT_EQ(open["collision_limited_frames"].get<int>(), 0);
  EXPECT_TRUE(open["min_clearance_m"].is_null());
  std::printf("demo x5: eye's nearest approach z = %.4f m with the wall at %.2f (without the map %.4f); "
              "%d collision-limited frames, min clearance %.6f m\n",
              with_wall, test::kWallZ, without, walled["collision_limited_frames"].get<int>(),
              walled["min_clearance_m"].get<double>());
}

}  // namespace
}  // namespace handloco
