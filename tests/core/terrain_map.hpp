#pragma once
// Maps for the floor-following tests, built in code: a corridor's floor with
// side walls, and the ramp-steps-gap course (the same profile as
// `handloco cloud scene --terrain`, render/src/terrain_scene.cpp), walked
// down -Z from the origin.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "handloco/pipe/point_index.hpp"

namespace handloco::test {

// The course's floor height at z; nullopt over the gap.
//   z > -3 flat 0 | ramp up to 0.5 at z = -6 (9.5 deg) | flat 0.5 to -8 |
//   four 0.125 m steps down (risers at -8, -8.4, -8.8, -9.2) to 0 | flat to -11 |
//   a 0.8 m gap | flat 0 to -16.
inline std::optional<double> course_height(double z) {
  if (z > -3.0) return 0.0;
  if (z > -6.0) return 0.5 * (-3.0 - z) / 3.0;
  if (z > -8.0) return 0.5;
  if (z > -8.4) return 0.375;
  if (z > -8.8) return 0.25;
  if (z > -9.2) return 0.125;
  if (z > -11.0) return 0.0;
  if (z > -11.8) return std::nullopt;
  return 0.0;
}

// Where the course's height changes (edges of the ramp, the steps, the gap).
inline bool near_a_change(double z, double within) {
  for (double edge : {-3.0, -6.0, -8.0, -8.4, -8.8, -9.2, -11.0, -11.8}) {
    if (std::abs(z - edge) < within) return true;
  }
  return false;
}

inline std::shared_ptr<const PointIndex> course_map(double spacing = 0.03) {
  std::vector<Eigen::Vector3f> points;
  for (double z = 1.0; z >= -16.0; z -= spacing) {
    const std::optional<double> h = course_height(z);
    for (double x = -1.5; x <= 1.5 + 1e-9; x += spacing) {
      if (h) points.emplace_back(x, *h, z);
    }
    // Side walls, 2.5 m high.
    for (double y = 0.0; y <= 2.5; y += 3 * spacing) {
      points.emplace_back(-1.6, y, z);
      points.emplace_back(1.6, y, z);
    }
  }
  // The steps' risers.
  for (auto [z, y0, y1] : {std::tuple{-8.0, 0.375, 0.5}, std::tuple{-8.4, 0.25, 0.375}, std::tuple{-8.8, 0.125, 0.25},
                           std::tuple{-9.2, 0.0, 0.125}}) {
    for (double y = y0; y < y1; y += spacing)
      for (double x = -1.5; x <= 1.5 + 1e-9; x += spacing) points.emplace_back(x, y, z);
  }
  return std::make_shared<const PointIndex>(std::move(points));
}

// A flat corridor: floor y = 0, x in [-3, 3], z in [-22, 3], 5 cm apart, walls at the sides and ends.
inline std::shared_ptr<const PointIndex> corridor_map() {
  std::vector<Eigen::Vector3f> points;
  for (double z = 3.0; z >= -22.0; z -= 0.05) {
    for (double x = -3.0; x <= 3.0 + 1e-9; x += 0.05) points.emplace_back(x, 0.0, z);
    for (double y = 0.1; y <= 3.0; y += 0.1) {
      points.emplace_back(-3.05, y, z);
      points.emplace_back(3.05, y, z);
    }
  }
  for (double x = -3.0; x <= 3.0; x += 0.1)
    for (double y = 0.1; y <= 3.0; y += 0.1) {
      points.emplace_back(x, y, 3.05);
      points.emplace_back(x, y, -22.05);
    }
  return std::make_shared<const PointIndex>(std::move(points));
}

}  // namespace handloco::test
