#pragma once
// A small map for the collision tests and the CLI fixtures: a wall across the
// bundled demo's way forward and the floor it stands on.
//   wall   z = kWallZ, x in [-2, 2], y in [0, 3]
//   floor  y = 0,      x in [-2, 2], z in [kWallZ, 2]
// points every kSpacing metres. The demo's head starts at (0, 1.6, 0) looking
// along -Z, and its fist moves the view forward (-Z): with translation gain 5
// the eye would end about 1.1 m forward, through the wall.

#include <Eigen/Core>
#include <vector>

namespace handloco::test {

inline constexpr double kWallZ = -0.6;
inline constexpr double kSpacing = 0.02;

inline std::vector<Eigen::Vector3f> wall_map_points() {
  std::vector<Eigen::Vector3f> points;
  const auto steps = [](double from, double to) { return static_cast<int>((to - from) / kSpacing + 0.5); };
  for (int i = 0; i <= steps(-2.0, 2.0); ++i) {
    const double x = -2.0 + i * kSpacing;
    for (int j = 0; j <= steps(0.0, 3.0); ++j) {
      points.emplace_back(static_cast<float>(x), static_cast<float>(j * kSpacing), static_cast<float>(kWallZ));
    }
    for (int k = 1; k <= steps(kWallZ, 2.0); ++k) {
      points.emplace_back(static_cast<float>(x), 0.0f, static_cast<float>(kWallZ + k * kSpacing));
    }
  }
  return points;
}

}  // namespace handloco::test
