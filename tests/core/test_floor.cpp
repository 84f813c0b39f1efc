// The floor in a map (floor.hpp): level and sloped patches, walls, gaps, a
// deck over the floor, the ray's first hit against brute force, and the
// landing spot where a ray meets the floor, to the millimetre at 15 m.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "handloco/pipe/floor.hpp"

namespace handloco {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A grid of points on y = y0 + slope_x * x over x in [x0, x1], z in [z0, z1].
void add_plane(std::vector<Eigen::Vector3f>& points, double x0, double x1, double z0, double z1, double y0,
               double slope_deg = 0.0, double spacing = 0.05) {
  const double g = std::tan(slope_deg * kDeg);
  for (double x = x0; x <= x1 + 1e-9; x += spacing)
    for (double z = z0; z <= z1 + 1e-9; z += spacing) points.emplace_back(x, y0 + g * x, z);
}

// A wall on x = x_wall from y 0 to height.
void add_wall(std::vector<Eigen::Vector3f>& points, double x_wall, double z0, double z1, double height,
              double spacing = 0.05) {
  for (double y = 0.0; y <= height + 1e-9; y += spacing)
    for (double z = z0; z <= z1 + 1e-9; z += spacing) points.emplace_back(x_wall, y, z);
}

TEST(Floor, ALevelFloorIsFloorAtItsHeight) {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, -2, 2, -2, 2, 0.3);
  const PointIndex map(points);
  const FloorSample s = floor_below(map, 0.12, -0.4, 1.5, 3.0, FloorParams{});
  ASSERT_EQ(s.kind, FloorKind::Floor);
  EXPECT_NEAR(s.height, 0.3, 1e-6);
  EXPECT_NEAR(s.slope_deg, 0.0, 1e-6);
  EXPECT_GE(s.points, 12u);
  // Above the column's top or below its depth, the floor is not seen.
  EXPECT_EQ(floor_below(map, 0.12, -0.4, 0.2, 3.0, FloorParams{}).kind, FloorKind::Gap);
  EXPECT_EQ(floor_below(map, 0.12, -0.4, 1.5, 1.0, FloorParams{}).kind, FloorKind::Gap);
  // Off the map: a gap.
  EXPECT_EQ(floor_below(map, 5.0, 0.0, 1.5, 3.0, FloorParams{}).kind, FloorKind::Gap);
}

TEST(Floor, ARampIsFloorUpToTheSlopeLimitAndItsHeightIsThePlanes) {
  for (double slope : {5.0, 10.0, 18.0, 30.0}) {
    std::vector<Eigen::Vector3f> points;
    add_plane(points, -2, 2, -2, 2, 0.0, slope, 0.03);
    const PointIndex map(points);
    const FloorSample s = floor_below(map, 0.5, 0.0, 3.0, 4.0, FloorParams{});
    if (slope <= FloorParams{}.max_slope_deg) {
      ASSERT_EQ(s.kind, FloorKind::Floor) << slope;
      EXPECT_NEAR(s.slope_deg, slope, 0.01) << slope;
      EXPECT_NEAR(s.height, 0.5 * std::tan(slope * kDeg), 1e-4) << slope;
    } else {
      EXPECT_EQ(s.kind, FloorKind::NotFloor) << slope;
    }
  }
}

TEST(Floor, AWallASparsePatchAndARoughOneAreNotFloor) {
  std::vector<Eigen::Vector3f> wall;
  add_wall(wall, 0.0, -1, 1, 2.0);
  EXPECT_EQ(floor_below(PointIndex(wall), 0.0, 0.0, 3.0, 4.0, FloorParams{}).kind, FloorKind::NotFloor);
  std::vector<Eigen::Vector3f> sparse;
  add_plane(sparse, -2, 2, -2, 2, 0.0, 0.0, 0.2);  // about 3 points in the column
  EXPECT_EQ(floor_below(PointIndex(sparse), 0.05, 0.05, 1.0, 2.0, FloorParams{}).kind, FloorKind::NotFloor);
  std::vector<Eigen::Vector3f> rough;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), h(0.0f, 0.2f);
  for (int i = 0; i < 4000; ++i) rough.emplace_back(u(rng), h(rng), u(rng));  // rubble, 20 cm deep
  EXPECT_EQ(floor_below(PointIndex(rough), 0.0, 0.0, 1.0, 2.0, FloorParams{}).kind, FloorKind::NotFloor);
}

TEST(Floor, TheHighestSurfaceCountsAndADeckHasNoHeadRoomUnderIt) {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, -2, 2, -3, 3, 0.0);
  add_plane(points, 0.5, 1.5, -1, 1, 0.85);  // a shelf deck
  const PointIndex map(points);
  const FloorSample on_deck = floor_below(map, 1.0, 0.0, 2.0, 3.0, FloorParams{});
  ASSERT_EQ(on_deck.kind, FloorKind::Floor);
  EXPECT_NEAR(on_deck.height, 0.85, 1e-6);
  // Aimed under the deck at the floor: no landing (the deck is in the head room).
  const Ray under{Eigen::Vector3d(1.0, 0.5, 2.5), Eigen::Vector3d(0.0, -0.2, -1.0).normalized()};
  EXPECT_FALSE(landing_spot(map, under, 20.0, FloorParams{}));
  // The same floor clear of the deck lands.
  const Ray clear{Eigen::Vector3d(-1.0, 0.5, 2.5), Eigen::Vector3d(0.0, -0.2, -1.0).normalized()};
  const auto spot = landing_spot(map, clear, 20.0, FloorParams{});
  ASSERT_TRUE(spot);
  EXPECT_NEAR(spot->point.y(), 0.0, 1e-6);
  EXPECT_NEAR(spot->point.z(), 2.5 - 0.5 / 0.2, 1e-3);
}

TEST(Floor, FirstHitIsTheBruteForceFirstPointNearTheRay) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-4.0f, 4.0f);
  std::vector<Eigen::Vector3f> points(30'000);
  for (auto& p : points) p = {coord(rng), coord(rng), coord(rng)};
  const PointIndex map(points);
  std::normal_distribution<double> dir(0.0, 1.0);
  int hits = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Ray ray{Eigen::Vector3d(coord(rng), coord(rng), coord(rng)) * 0.5,
                  Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized()};
    const double radius = 0.05, range = 3.0;
    std::optional<Eigen::Vector3d> brute;
    double best = 1e300;
    for (const auto& p : points) {
      const Eigen::Vector3d v = p.cast<double>() - ray.origin;
      const double t = v.dot(ray.direction);
      if (t < 0.0 || t >= range || (v - t * ray.direction).norm() > radius || !(t < best)) continue;
      best = t;
      brute = p.cast<double>();
    }
    const auto got = first_hit(map, ray, range, radius);
    ASSERT_EQ(got.has_value(), brute.has_value()) << trial;
    if (got) {
      EXPECT_EQ(*got, *brute) << trial;
      ++hits;
    }
  }
  EXPECT_GT(hits, 20);
}

TEST(Floor, ARayGrazingTheFloorLandsWhereItMeetsThePlane) {
  std::vector<Eigen::Vector3f> points;
  add_plane(points, -1.5, 1.5, -20, 1, 0.0, 0.0, 0.02);
  const PointIndex map(points);
  for (double distance : {2.0, 6.0, 15.0}) {
    const Eigen::Vector3d origin(0.1, 1.25, 0.0);
    const Eigen::Vector3d aimed(0.3, 0.0, -distance);
    const Ray ray{origin, (aimed - origin).normalized()};
    const auto spot = landing_spot(map, ray, 20.0, FloorParams{});
    ASSERT_TRUE(spot) << distance;
    EXPECT_LT((spot->point - aimed).norm(), 0.005) << distance;
  }
  // Past the range, above the horizon, and off the map's end: nothing.
  const Eigen::Vector3d origin(0.0, 1.25, 0.0);
  EXPECT_FALSE(landing_spot(map, Ray{origin, (Eigen::Vector3d(0, 0, -15) - origin).normalized()}, 10.0, FloorParams{}));
  EXPECT_FALSE(landing_spot(map, Ray{origin, Eigen::Vector3d(0, 0.1, -1).normalized()}, 20.0, FloorParams{}));
  EXPECT_FALSE(landing_spot(map, Ray{origin, (Eigen::Vector3d(0, 0, -25) - origin).normalized()}, 40.0, FloorParams{}));
}

TEST(Floor, ColumnCountsAreExact) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> points(20'000);
  for (auto& p : points) p = {coord(rng), coord(rng) + 1.0f, coord(rng)};
  const PointIndex map(points);
  for (double r : {0.05, 0.2, 0.5}) {
    std::uint32_t brute = 0;
    for (const auto& p : points) {
      if (std::hypot(p.x() - 0.1, p.z() + 0.2) <= r && p.y() > 0.4 && p.y() <= 1.7) ++brute;
    }
    EXPECT_EQ(points_in_column(map, 0.1, -0.2, 0.4, 1.7, r), brute) << r;
  }
}

TEST(Floor, RejectsBadParameters) {
  EXPECT_NO_THROW(validate(FloorParams{}));
  FloorParams p;
  p.patch_radius_m = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.min_points = 2.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.max_slope_deg = 90.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.head_room_m = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace handloco
