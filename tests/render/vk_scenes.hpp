#pragma once
// Synthetic clouds for the renderer's tests, generated (not loaded) so each test knows
// exactly what is where: a checkered floor and three coloured cubes.

#include <cmath>
#include <cstdint>

#include "handloco/render/point_cloud.hpp"

namespace handloco::vulkan::testing {

inline void add_point(render::PointCloud& cloud, float x, float y, float z, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  cloud.vertices.emplace_back(x, y, z, r, g, b);
}

// A cube's six faces sampled on a grid of `step` metres.
inline void add_cube(render::PointCloud& cloud, float cx, float cy, float cz, float half, float step, std::uint8_t r,
                     std::uint8_t g, std::uint8_t b) {
  const int n = static_cast<int>(std::lround(2.0f * half / step));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const float u = -half + static_cast<float>(i) * step, v = -half + static_cast<float>(j) * step;
      for (float s : {-half, half}) {
        add_point(cloud, cx + s, cy + u, cz + v, r, g, b);
        add_point(cloud, cx + u, cy + s, cz + v, static_cast<std::uint8_t>(r * 3 / 4), static_cast<std::uint8_t>(g * 3 / 4),
                  static_cast<std::uint8_t>(b * 3 / 4));
        add_point(cloud, cx + u, cy + v, cz + s, static_cast<std::uint8_t>(r / 2), static_cast<std::uint8_t>(g / 2),
                  static_cast<std::uint8_t>(b / 2));
      }
    }
  }
}

// About 40 k points: a 6 x 6 m checkered floor at y = 0 and three cubes on it.
inline render::PointCloud cube_scene() {
  render::PointCloud cloud;
  const float step = 0.04f;
  for (int i = 0; i <= 150; ++i) {
    for (int j = 0; j <= 150; ++j) {
      const float x = -3.0f + static_cast<float>(i) * step, z = -3.0f + static_cast<float>(j) * step;
      const bool dark = ((i / 25) + (j / 25)) % 2 == 0;
      const std::uint8_t grey = dark ? 90 : 200;
      add_point(cloud, x, 0.0f, z, grey, grey, static_cast<std::uint8_t>(grey - 20));
    }
  }
  add_cube(cloud, -1.0f, 0.4f, -0.5f, 0.4f, 0.03f, 230, 40, 40);
  add_cube(cloud, 0.6f, 0.3f, 0.3f, 0.3f, 0.03f, 40, 200, 60);
  add_cube(cloud, 0.2f, 0.5f, -1.6f, 0.5f, 0.03f, 50, 90, 240);
  return cloud;
}

}  // namespace handloco::vulkan::testing
