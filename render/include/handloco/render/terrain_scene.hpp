#pragma once
// A course for ground following and teleport (docs/locomotion.md): a 3 m wide
// floor walked down -Z from the origin, with a ramp, steps and a gap in the
// scan, between two walls. `handloco cloud scene --terrain` writes it. Frame as
// the warehouse scene's: metres, +Y up, the operator at the origin on the
// floor looking down -Z.
//
//   z  0.5 .. -3    flat, y = 0
//     -3   .. -6    a ramp up to y = 0.5 (9.5 degrees)
//     -6   .. -8    flat, y = 0.5
//     -8   .. -9.2  four steps down, 0.125 m each, 0.4 m deep, to y = 0
//     -9.2 .. -11   flat, y = 0
//    -11   .. -11.8 a gap: no floor was scanned
//    -11.8 .. -16   flat, y = 0
// Floor, risers and walls are sampled on a grid of `spacing` with a scanner's
// jitter (1.5 mm, seeded), grey concrete with the steps' edges yellow.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "handloco/render/point_cloud.hpp"

namespace handloco::render {

struct TerrainSceneParams {
  std::uint64_t seed = 1;
  float spacing = 0.02f;  // metres between samples
};

// The floor's height at z (nullopt over the gap or off the course).
std::optional<float> terrain_height(float z);

// Deterministic: the same params give the same cloud, point for point.
PointCloud generate_terrain_scene(const TerrainSceneParams& params = {});

// The course's parts and the params, written beside the PLY.
nlohmann::json describe_terrain_scene(const PointCloud& cloud, const TerrainSceneParams& params);

}  // namespace handloco::render
