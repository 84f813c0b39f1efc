// The ground-following course (terrain_scene.hpp): its height profile and its scan.

#include "handloco/render/terrain_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "handloco/synth/random.hpp"

namespace handloco::render {
namespace {

constexpr float kHalfWidth = 1.5f;
constexpr float kWallHeight = 2.5f;
constexpr float kStart = 0.5f, kEnd = -16.0f;
constexpr float kJitter = 0.0015f;

struct Step {
  float z, low, high;  // the riser at z, from low up to high
};
constexpr std::array<Step, 4> kRisers{{{-8.0f, 0.375f, 0.5f}, {-8.4f, 0.25f, 0.375f}, {-8.8f, 0.125f, 0.25f},
                                       {-9.2f, 0.0f, 0.125f}}};

}  // namespace

std::optional<float> terrain_height(float z) {
  if (z > kStart || z < kEnd) return std::nullopt;
  if (z > -3.0f) return 0.0f;
  if (z > -6.0f) return 0.5f * (-3.0f - z) / 3.0f;
  if (z > -8.0f) return 0.5f;
  if (z > -8.4f) return 0.375f;
  if (z > -8.8f) return 0.25f;
  if (z > -9.2f) return 0.125f;
  if (z > -11.0f) return 0.0f;
  if (z > -11.8f) return std::nullopt;  // the gap
  return 0.0f;
}

PointCloud generate_terrain_scene(const TerrainSceneParams& params) {
  synth::Rng rng(params.seed);
  PointCloud cloud;
  const float s = params.spacing;
  const auto add = [&](float x, float y, float z, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const auto j = [&] { return static_cast<float>(rng.normal(0.0, kJitter)); };
    const auto shade = [&](std::uint8_t c) {
      return static_cast<std::uint8_t>(std::clamp(static_cast<int>(c) + static_cast<int>(rng.normal(0.0, 5.0)), 0, 255));
    };
    cloud.vertices.emplace_back(x + j(), y + j(), z + j(), shade(r), shade(g), shade(b));
  };
  const int columns = static_cast<int>(std::lround(2.0f * kHalfWidth / s));
  const int rows = static_cast<int>(std::lround((kStart - kEnd) / s));
  for (int k = 0; k <= rows; ++k) {
    const float z = kStart - static_cast<float>(k) * s;
    if (const std::optional<float> h = terrain_height(z)) {
      // A step's nose (its last 5 cm) is painted yellow, as a warehouse marks it.
      bool nose = false;
      for (const Step& step : kRisers) nose = nose || (z > step.z && z - step.z < 0.05f);
      for (int i = 0; i <= columns; ++i) {
        const float x = -kHalfWidth + static_cast<float>(i) * s;
        if (nose) {
          add(x, *h, z, 238, 196, 36);
        } else {
          add(x, *h, z, 142, 141, 136);
        }
      }
    }
    for (float y = 0.0f; y <= kWallHeight; y += s) {
      add(-kHalfWidth - 0.1f, y, z, 206, 204, 194);
      add(kHalfWidth + 0.1f, y, z, 206, 204, 194);
    }
  }
  for (const Step& step : kRisers) {
    for (float y = step.low + s; y < step.high; y += s) {
      for (int i = 0; i <= columns; ++i) add(-kHalfWidth + static_cast<float>(i) * s, y, step.z, 120, 120, 116);
    }
  }
  return cloud;
}

nlohmann::json describe_terrain_scene(const PointCloud& cloud, const TerrainSceneParams& params) {
  nlohmann::ordered_json j;
  j["scene"] = "handloco terrain course (ground following, teleport)";
  j["frame"] = "metres, +Y up; the operator starts at the origin on the floor looking down -Z";
  j["points"] = cloud.size();
  j["seed"] = params.seed;
  j["spacing_m"] = params.spacing;
  j["width_m"] = 2.0f * kHalfWidth;
  j["parts"] = nlohmann::ordered_json::array({
      {{"from_z", 0.5}, {"to_z", -3.0}, {"kind", "flat"}, {"height_m", 0.0}},
      {{"from_z", -3.0}, {"to_z", -6.0}, {"kind", "ramp"}, {"from_height_m", 0.0}, {"to_height_m", 0.5}},
      {{"from_z", -6.0}, {"to_z", -8.0}, {"kind", "flat"}, {"height_m", 0.5}},
      {{"from_z", -8.0}, {"to_z", -9.2}, {"kind", "steps down"}, {"count", 4}, {"rise_m", 0.125}, {"to_height_m", 0.0}},
      {{"from_z", -9.2}, {"to_z", -11.0}, {"kind", "flat"}, {"height_m", 0.0}},
      {{"from_z", -11.0}, {"to_z", -11.8}, {"kind", "gap"}},
      {{"from_z", -11.8}, {"to_z", -16.0}, {"kind", "flat"}, {"height_m", 0.0}},
  });
  return j;
}

}  // namespace handloco::render
