#pragma once
// The floor in a scanned map: where a person could stand. Teleport
// (teleport.hpp) offers a landing spot only on it; ground following
// (ground.hpp) keeps the eye a standing height above it.
//
// A map is a cloud of surface samples, with no labels. A spot counts as floor
// when the highest surface in a vertical column about it (radius
// patch_radius_m) is a floor-like patch: at least min_points points, a plane
// fitted to them (least squares, y on x and z) no steeper than max_slope_deg
// from level and within plane_tolerance_m of its points; and, for a landing
// spot, head room: no more than a stray point or two in the column from
// kStepClearanceM above the floor up to head_room_m. Up is +Y (the project's
// frames, docs/point-clouds.md).
//
// Why the highest surface in the column and not any: under a shelf deck the
// floor is there, but no one stands under a deck; and the top of a box is a
// surface, not a floor, unless it is level, wide and free above like one.
//
// All queries are PointIndex sphere queries stacked along the column (or the
// ray), so they are exact and allocate nothing.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "handloco/pipe/orbit.hpp"
#include "handloco/pipe/point_index.hpp"

namespace handloco {

struct FloorParams {
  double patch_radius_m = 0.2;      // (0, 2]: the column's radius
  double min_points = 12.0;         // >= 3: points a patch needs (12 in r 0.2 m: a scan down to 10 cm spacing)
  double max_slope_deg = 20.0;      // [0, 89]: steeper is a wall or a ramp no one walks
  double plane_tolerance_m = 0.03;  // > 0: the RMS distance of the patch's points from its plane
  double head_room_m = 1.9;         // > 0: free height above a landing spot
};

// Throws std::invalid_argument for a value out of the ranges above.
void validate(const FloorParams& params);

// Above this height over the floor a point in the column is no longer "the
// floor" (scan noise, a cable, a lane marking's paint) but an obstacle.
inline constexpr double kStepClearanceM = 0.15;

enum class FloorKind : std::uint8_t {
  Floor,    // a floor-like patch
  Gap,      // no point in the column at all: a hole in the scan
  NotFloor  // the highest surface is too steep, too sparse or too rough
};

struct FloorSample {
  FloorKind kind = FloorKind::Gap;
  double height = 0.0;         // the plane's height at the column's axis (Floor only)
  double slope_deg = 0.0;      // (Floor, NotFloor with enough points)
  Eigen::Vector2d gradient{0.0, 0.0};  // dy/dx, dy/dz of the plane (Floor only)
  std::uint32_t points = 0;    // in the patch
};

// The highest surface in the column at (x, z), from y_top down to y_top - depth.
FloorSample floor_below(const PointIndex& map, double x, double z, double y_top, double depth,
                        const FloorParams& params);

// Points in the column at (x, z) with y in (y_low, y_high].
std::uint32_t points_in_column(const PointIndex& map, double x, double z, double y_low, double y_high, double radius);

// The first map point within `radius` of the ray, no further than max_range
// along it; nullopt: none. (Not orbit's cone: a ray that grazes the floor
// would pick the nearest floor point in the cone, metres short of where it
// aims.)
std::optional<Eigen::Vector3d> first_hit(const PointIndex& map, const Ray& ray, double max_range, double radius);

struct LandingSpot {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the floor's plane, where the ray meets it
  double slope_deg = 0.0;
};

// Where the ray lands, if on floor a person could stand on: the first hit,
// the floor's plane fitted there, the ray's intersection with that plane
// (the exact spot aimed at, not the nearest sample) checked again as floor
// with head room. nullopt: the ray hits nothing within max_range, or what it
// hits is not floor.
std::optional<LandingSpot> landing_spot(const PointIndex& map, const Ray& ray, double max_range,
                                        const FloorParams& params);

// The ray's first hit is on floor (head room not asked): what an armed
// teleport asks of the wrist-carried ray, so that an aim drifting by a tracked
// wrist's degree toward a wall's foot does not cancel it, while one turned up
// the wall or off the map does.
bool ray_meets_floor(const PointIndex& map, const Ray& ray, double max_range, const FloorParams& params);

}  // namespace handloco
