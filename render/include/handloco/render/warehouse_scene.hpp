#pragma once
// The bundled scene: a tightly packed logistics workspace (two rack rows
// either side of a narrow aisle, shelves of boxes of varied sizes and colours,
// one target box in a colour nothing else has), scanned like an RTAB-Map
// export. Frame: OpenXR conventions, metres, +Y up; the origin is on the floor
// at the aisle's entrance and the aisle runs down -Z, so an operator starting
// there looks down -Z along it. docs/point-clouds.md has the layout.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "handloco/render/point_cloud.hpp"
#include "handloco/render/scan_simulator.hpp"

namespace handloco::render {

struct WarehouseSceneParams {
  std::uint64_t seed = 1;
  int bays_per_row = 4;         // along the aisle
  float bay_length = 1.8f;      // metres along Z
  float aisle_width = 1.2f;     // clear width between the racks' fronts
  float rack_depth = 0.9f;
  float spacing = 0.02f;        // sample spacing on surfaces (RTAB-Map exports: 1-2 cm)
};

struct WarehouseScene {
  PointCloud cloud;
  std::vector<SceneSolid> solids;  // the layout the scan sampled
  Aabb target_box;                 // the box to fetch
  Eigen::Vector3f target_colour;   // its base colour (RGB 0..255)
  Aabb aisle;                      // the aisle's free volume: no solid inside
  Eigen::Vector3f start_position{0.0f, 0.0f, 0.0f};  // operator's start on the floor; view direction -Z
  float eye_height = 1.6f;
};

// Deterministic: the same params give the same scene, point for point.
WarehouseScene generate_warehouse_scene(const WarehouseSceneParams& params = {});

// The scene's layout facts (frame, start, aisle, target box, counts, params)
// as JSON, written beside the PLY so users need not read the generator.
nlohmann::json describe_scene(const WarehouseScene& scene, const WarehouseSceneParams& params);

}  // namespace handloco::render
