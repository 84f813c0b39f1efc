// The ground-following course (terrain_scene.hpp): deterministic from its seed,
// its floor where its profile says (the ramp, the steps, the gap), and ground
// following over the generated cloud itself keeps the eye at standing height
// on its flat parts, as over the core tests' copy of the profile.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/terrain_map.hpp"
#include "handloco/pipe/ground.hpp"
#include "handloco/render/terrain_scene.hpp"

namespace handloco::render {
namespace {

const PointCloud& course() {
  static const PointCloud cloud = generate_terrain_scene();
  return cloud;
}

TEST(TerrainScene, IsDeterministicFromItsSeed) {
  const PointCloud again = generate_terrain_scene();
  ASSERT_EQ(again.size(), course().size());
  EXPECT_TRUE(std::equal(again.vertices.begin(), again.vertices.end(), course().vertices.begin()));
  TerrainSceneParams other;
  other.seed = 2;
  const PointCloud jittered = generate_terrain_scene(other);
  ASSERT_EQ(jittered.size(), course().size());
  EXPECT_FALSE(std::equal(jittered.vertices.begin(), jittered.vertices.end(), course().vertices.begin()));
}

TEST(TerrainScene, TheFloorFollowsTheProfileAndTheGapHasNoPoints) {
  int on_floor = 0, in_gap = 0;
  for (const CloudVertex& v : course().vertices) {
    if (std::abs(v.x) > 1.45f) continue;  // the walls
    if (v.z < -11.05f && v.z > -11.75f && v.y < 0.1f) ++in_gap;
    const std::optional<double> h = test::course_height(v.z);
    const std::optional<float> mine = terrain_height(v.z);
    if (h && mine && std::abs(v.y - *mine) < 0.01f) {
      ++on_floor;
      EXPECT_NEAR(*mine, *h, 1e-6) << v.z;  // the core tests' copy of the profile is this one
    }
  }
  EXPECT_EQ(in_gap, 0);
  EXPECT_GT(on_floor, 100'000);
  EXPECT_FLOAT_EQ(*terrain_height(-7.0f), 0.5f);
  EXPECT_FLOAT_EQ(*terrain_height(-4.5f), 0.25f);
  EXPECT_FLOAT_EQ(*terrain_height(-8.6f), 0.25f);
  EXPECT_FALSE(terrain_height(-11.4f).has_value());
  EXPECT_FALSE(terrain_height(-17.0f).has_value());
}

TEST(TerrainScene, GroundFollowingOverTheGeneratedCourseKeepsStandingHeight) {
  std::vector<Eigen::Vector3f> points;
  for (const CloudVertex& v : course().vertices) points.push_back(v.position());
  const PointIndex map(std::move(points));
  GroundParams params;
  params.enabled = true;
  GroundFollower follower(params, FloorParams{});
  Pose view;
  Pose head;
  head.position = {0.0, 1.6, 0.0};
  double worst = 0.0;
  const double dt = 1.0 / 90.0, speed = 1.0;
  for (double z = 0.3; z > -15.5; z -= speed * dt) {
    view.position.z() = z;
    view.position.y() += follower.update(map, view, &head, dt).lift_m;
    const std::optional<float> floor = terrain_height(static_cast<float>(z));
    if (floor && !(z < -3.0 && z > -6.0) && !test::near_a_change(z, 0.8)) {
      worst = std::max(worst, std::abs(view.position.y() + 1.6 - *floor - params.eye_height_m));
    }
  }
  EXPECT_LT(worst, 0.03);
  EXPECT_NEAR(view.position.y(), 0.0, 0.03);  // back on the floor at 0 after the gap
  std::printf("terrain scene: worst eye height error on the flat parts %.4f m\n", worst);
}

}  // namespace
}  // namespace handloco::render
