// The warehouse layout: racks of posts, beams and decks, boxes packed on the
// decks, walls and floor; then simulate_scan() along the aisle.

#include "handloco/render/warehouse_scene.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <stdexcept>

#include "handloco/synth/random.hpp"

namespace handloco::render {

namespace {

using Eigen::Vector3f;

// Base colours (RGB). The target's magenta is far from every other entry.
const Vector3f kConcrete{142, 141, 136};
const Vector3f kLaneYellow{238, 196, 36};
const Vector3f kUprightBlue{34, 72, 150};
const Vector3f kBeamOrange{226, 112, 26};
const Vector3f kDeckGrey{168, 170, 172};
const Vector3f kWall{206, 204, 194};
const Vector3f kTargetMagenta{236, 28, 196};
const Vector3f kPalletWood{176, 142, 96};

struct BoxKind {
  Vector3f colour;
  float noise;
  double weight;
};
const std::array<BoxKind, 7> kBoxKinds{{
    {{186, 146, 98}, 7.0f, 0.50},   // cardboard
    {{160, 120, 78}, 7.0f, 0.12},   // dark cardboard
    {{224, 222, 214}, 5.0f, 0.10},  // white carton
    {{40, 92, 168}, 5.0f, 0.09},    // blue tote
    {{104, 106, 110}, 5.0f, 0.09},  // grey tote
    {{56, 138, 78}, 5.0f, 0.05},    // green tote
    {{214, 182, 52}, 5.0f, 0.05},   // yellow crate
}};

Aabb box(float x0, float y0, float z0, float x1, float y1, float z1) {
  return Aabb::from_corners({std::min(x0, x1), std::min(y0, y1), std::min(z0, z1)},
                            {std::max(x0, x1), std::max(y0, y1), std::max(z0, z1)});
}

// Deck tops of the shelf levels (metres); the top level has no beam above it.
constexpr std::array<float, 4> kLevels{0.15f, 0.85f, 1.55f, 2.25f};
constexpr float kBeamHeight = 0.10f;
constexpr float kBeamDepth = 0.05f;
constexpr float kPost = 0.08f;
constexpr float kRackHeight = 2.60f;
constexpr float kTopClearance = 0.55f;

struct Layout {
  std::vector<SceneSolid> solids;
  Aabb target;
};

// Boxes along one deck between z_hi (nearer the start) and z_lo, fronts near
// the aisle; the z interval `reserved` (when given: high, low) is kept free for the target.
void pack_deck(Layout& layout, synth::Rng& rng, float side, float front, float depth, float deck, float clearance, float z_hi,
               float z_lo, std::optional<std::pair<float, float>> reserved) {
  std::vector<double> weights;
  for (const BoxKind& kind : kBoxKinds) weights.push_back(kind.weight);
  float z = z_hi - rng.uniformf(0.01f, 0.05f);
  while (z - z_lo > 0.18f) {
    if (rng.chance(0.10)) {  // an empty slot: the rack is never quite full
      z -= rng.uniformf(0.2f, 0.45f);
      continue;
    }
    float width = std::min(rng.uniformf(0.22f, 0.62f), z - z_lo - 0.01f);
    const float z_near = z, z_far = z - width;
    if (reserved && z_far < reserved->first && z_near > reserved->second) {
      z = reserved->second - 0.02f;  // jump over the target's slot
      continue;
    }
    const float height = rng.uniformf(0.18f, std::max(0.2f, std::min(0.55f, clearance)));
    const float box_depth = rng.uniformf(0.35f, depth - 0.06f);
    const float setback = rng.uniformf(0.015f, 0.10f);
    const BoxKind& kind = kBoxKinds[rng.weighted(weights)];
    const float x_front = side * (front + setback);
    const float x_back = side * (front + setback + box_depth);
    layout.solids.push_back({box(x_front, deck, z_far, x_back, deck + height, z_near), kind.colour * rng.uniformf(0.9f, 1.06f), kind.noise});
    // Sometimes a smaller box on top, where it fits under the next beam.
    if (clearance - height > 0.2f && rng.chance(0.3)) {
      const float top_height = rng.uniformf(0.12f, std::min(0.35f, clearance - height - 0.03f));
      const float inset = rng.uniformf(0.02f, 0.08f);
      const BoxKind& top_kind = kBoxKinds[rng.weighted(weights)];
      layout.solids.push_back({box(side * (front + setback + inset), deck + height, z_far + inset,
                                   side * (front + setback + box_depth * 0.8f), deck + height + top_height, z_near - inset),
                               top_kind.colour * rng.uniformf(0.9f, 1.06f), top_kind.noise});
    }
    z = z_far - rng.uniformf(0.01f, 0.06f);
  }
}

Layout build_layout(const WarehouseSceneParams& p, synth::Rng& rng) {
  Layout layout;
  auto add = [&](const Aabb& b, const Vector3f& colour, float noise) { layout.solids.push_back({b, colour, noise}); };
  const float half = p.aisle_width / 2;
  const float z_start = -0.3f;                                  // racks begin just ahead of the start
  const float z_end = z_start - static_cast<float>(p.bays_per_row) * p.bay_length;  // and end here
  const float x_wall = half + p.rack_depth + 0.05f;

  // Floor, lane markings, the walls behind the racks and at the aisle's end.
  add(box(-x_wall - 0.1f, -0.05f, z_end - 0.9f, x_wall + 0.1f, 0.0f, 1.0f), kConcrete, 8.0f);
  for (float s : {-1.0f, 1.0f}) {
    add(box(s * (half - 0.10f), 0.0f, z_end, s * (half - 0.04f), 0.003f, z_start + 0.5f), kLaneYellow, 6.0f);
    add(box(s * x_wall, 0.0f, z_end - 0.9f, s * (x_wall + 0.1f), 2.8f, z_start + 0.2f), kWall, 5.0f);
  }
  add(box(-x_wall, 0.0f, z_end - 0.9f, x_wall, 2.8f, z_end - 0.8f), kWall * 0.96f, 5.0f);
  // A wrapped pallet of cartons against the end wall, across the aisle's end.
  add(box(-0.55f, 0.0f, z_end - 0.8f, 0.55f, 0.14f, z_end - 0.05f), kPalletWood, 8.0f);
  add(box(-0.50f, 0.14f, z_end - 0.75f, 0.50f, 1.25f, z_end - 0.10f), kBoxKinds[0].colour, 7.0f);

  // The target: right rack, second bay, second level, at the bay's middle.
  const float target_z = z_start - 1.5f * p.bay_length;
  const float target_front = half + 0.03f;
  layout.target = box(target_front, kLevels[1], target_z + 0.2f, target_front + 0.4f, kLevels[1] + 0.3f, target_z - 0.2f);
  add(layout.target, kTargetMagenta, 5.0f);

  for (float s : {-1.0f, 1.0f}) {
    const float front = half, back = half + p.rack_depth;
    for (int k = 0; k <= p.bays_per_row; ++k) {  // upright frames: a front and a back post
      const float z = z_start - static_cast<float>(k) * p.bay_length;
      add(box(s * front, 0.0f, z + kPost / 2, s * (front + kPost), kRackHeight, z - kPost / 2), kUprightBlue, 5.0f);
      add(box(s * (back - kPost), 0.0f, z + kPost / 2, s * back, kRackHeight, z - kPost / 2), kUprightBlue, 5.0f);
    }
    for (int k = 0; k < p.bays_per_row; ++k) {
      const float z_hi = z_start - static_cast<float>(k) * p.bay_length - kPost / 2;
      const float z_lo = z_start - static_cast<float>(k + 1) * p.bay_length + kPost / 2;
      for (std::size_t level = 0; level < kLevels.size(); ++level) {
        const float deck = kLevels[level];
        add(box(s * front, deck - kBeamHeight, z_hi, s * (front + kBeamDepth), deck, z_lo), kBeamOrange, 5.0f);
        add(box(s * (back - kBeamDepth), deck - kBeamHeight, z_hi, s * back, deck, z_lo), kBeamOrange, 5.0f);
        add(box(s * (front + kBeamDepth), deck - 0.03f, z_hi, s * (back - kBeamDepth), deck, z_lo), kDeckGrey, 6.0f);
        const float clearance = level + 1 < kLevels.size() ? kLevels[level + 1] - kBeamHeight - deck - 0.04f : kTopClearance;
        const bool has_target = s > 0 && k == 1 && level == 1;
        std::optional<std::pair<float, float>> reserved;
        if (has_target) reserved = std::pair{layout.target.max.z() + 0.03f, layout.target.min.z() - 0.03f};
        pack_deck(layout, rng, s, front, p.rack_depth, deck, clearance, z_hi, z_lo, reserved);
      }
    }
  }
  return layout;
}

}  // namespace

WarehouseScene generate_warehouse_scene(const WarehouseSceneParams& params) {
  if (params.bays_per_row < 2 || params.bays_per_row > 20) throw std::invalid_argument("warehouse scene: bays_per_row must be 2 .. 20");
  if (!(params.spacing >= 0.005f && params.spacing <= 0.1f)) throw std::invalid_argument("warehouse scene: spacing must be 0.005 .. 0.1 m");
  synth::Rng layout_rng = synth::Rng::derived(params.seed, 1);
  Layout layout = build_layout(params, layout_rng);

  WarehouseScene scene;
  const float half = params.aisle_width / 2;
  const float z_end = -0.3f - static_cast<float>(params.bays_per_row) * params.bay_length;
  scene.aisle = box(-half, 0.003f, z_end, half, 2.8f, 0.5f);
  scene.target_box = layout.target;
  scene.target_colour = kTargetMagenta;

  ScanParams scan;
  scan.spacing = params.spacing;
  // The mapping run: down the aisle's middle, the sensor alternately high and low.
  int step = 0;
  for (float z = 0.5f; z >= z_end - 0.3f; z -= 0.5f, ++step) scan.viewpoints.emplace_back(0.0f, step % 2 == 0 ? 1.6f : 0.7f, z);
  scene.cloud = simulate_scan(layout.solids, scan, synth::Rng::derived(params.seed, 2).bits());
  scene.solids = std::move(layout.solids);
  return scene;
}

nlohmann::json describe_scene(const WarehouseScene& scene, const WarehouseSceneParams& params) {
  // Rounded to 0.1 mm: the file is for reading, and 0.6f printed in full is 0.6000000238418579.
  auto round = [](float value) { return std::round(static_cast<double>(value) * 1e4) / 1e4; };
  auto vec = [&](const Eigen::Vector3f& v) { return nlohmann::json::array({round(v.x()), round(v.y()), round(v.z())}); };
  auto aabb = [&](const Aabb& b) { return nlohmann::json{{"min", vec(b.min)}, {"max", vec(b.max)}}; };
  const Aabb bounds = bounding_box(scene.cloud);
  return {
      {"format", "handloco-scene/1"},
      {"frame", "OpenXR: metres, +Y up; origin on the floor at the aisle's entrance; the aisle runs down -Z"},
      {"start", {{"position", vec(scene.start_position)}, {"eye_height", round(scene.eye_height)}, {"view_direction", vec({0, 0, -1})}}},
      {"aisle", aabb(scene.aisle)},
      {"target_box", {{"box", aabb(scene.target_box)}, {"colour_rgb", vec(scene.target_colour)}}},
      {"points", scene.cloud.size()},
      {"bounds", aabb(bounds)},
      {"solids", scene.solids.size()},
      {"params",
       {{"seed", params.seed},
        {"bays_per_row", params.bays_per_row},
        {"bay_length", round(params.bay_length)},
        {"aisle_width", round(params.aisle_width)},
        {"rack_depth", round(params.rack_depth)},
        {"spacing", round(params.spacing)}}},
  };
}

}  // namespace handloco::render
