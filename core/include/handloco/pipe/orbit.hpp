#pragma once
// Orbit about a pointed-at target (locomotion.rotation_pivot = pointed): at
// the onset of pointing the index finger's ray picks the map point it aims at,
// and the turn pivots about that point instead of the head, so the target
// stays where it is in view while the operator looks at it from other sides
// (the cup on the shelf, the suction cup's contact angle).
//
// The ray (tracking space) starts at the index tip and runs along the finger,
// proximal joint → tip (a pointing index is straight, and its two ends are the
// steadiest joints of the finger). In the world it is V ∘ ray, V the view
// shown at the onset. The target is the map point nearest to the tip among
// those within the cone of half-angle cone_half_angle_deg about the ray and
// closer than max_range_m: the first surface the finger aims at, forgiving the
// few degrees by which a tracked finger wobbles. No point in the cone: no
// target, and the turn pivots about the head as before.
//
// The locomotion pivot p (tracking) is the target seen from the onset view,
// p = V⁻¹ · target; the rotation equation keeps V(t) · p fixed, and with the
// head still the target keeps its place in view (docs/locomotion.md, "Orbit").

#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/point_index.hpp"

namespace handloco {

enum class RotationPivot : std::uint8_t {
  Head,     // the reference: the turn pivots about the operator's head
  Pointed,  // about the map point the index finger picked at the onset
};

std::string_view rotation_pivot_name(RotationPivot pivot);  // "head", "pointed"
std::optional<RotationPivot> rotation_pivot_from_name(std::string_view name);

struct OrbitParams {
  RotationPivot pivot = RotationPivot::Head;  // config: locomotion.rotation_pivot
  double cone_half_angle_deg = 5.0;           // (0, 45]
  double max_range_m = 10.0;                  // > 0
};

// Throws std::invalid_argument for a half-angle outside (0, 45] degrees or a
// range <= 0 (or either non-finite).
void validate(const OrbitParams& params);

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // unit length
};

// The index finger's ray in the frame's space; nullopt when the tip or the
// proximal joint has no valid position or the two (nearly) coincide.
std::optional<Ray> pointing_ray(const HandFrame& frame);

// The map point nearest to ray.origin within the cone and range; nullopt: none.
// Exact (every point in the cone is considered) and allocation-free: it walks
// the ray in spheres that cover the cone, each a PointIndex radius query, and
// stops once no nearer point can follow.
std::optional<Eigen::Vector3d> pick_target(const PointIndex& map, const Ray& ray, const OrbitParams& params);

}  // namespace handloco
