#pragma once
// Turns a scene of boxes into a point cloud that looks like an RTAB-Map
// export: surfaces sampled on a jittered grid at 1-2 cm, only where a sensor
// moving along a path could see them, with depth noise that grows with range,
// dropped samples and holes, and estimated-looking (noisy) normals.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "handloco/render/point_cloud.hpp"

namespace handloco::render {

// A solid, axis-aligned block of the scene (a post, a beam, a box, the floor).
struct SceneSolid {
  Aabb box;
  Eigen::Vector3f colour{200.0f, 200.0f, 200.0f};  // base RGB, 0..255
  float colour_noise = 6.0f;                     // per-point, per-channel sd
};

struct ScanParams {
  float spacing = 0.018f;              // metres between samples on a surface
  float noise_at_1m = 0.0035f;         // depth noise sd at 1 m; grows with range squared, plus a floor of 1 mm
  float normal_noise = 0.05f;          // sd added to each normal component before renormalising
  float dropout = 0.03f;               // fraction of samples lost at random
  float holes_per_square_metre = 0.3f;  // missing patches (reflections, dark spots)
  float hole_radius_min = 0.03f;
  float hole_radius_max = 0.12f;
  float max_range = 2.5f;              // metres along the path (|dz|) within which a viewpoint counts
  std::vector<Eigen::Vector3f> viewpoints;  // the sensor path
};

// Samples every face of every solid; a sample is kept if some viewpoint faces
// it and sees it unobstructed. Deterministic: the same solids, params and seed
// give the same cloud, point for point.
PointCloud simulate_scan(std::span<const SceneSolid> solids, const ScanParams& params, std::uint64_t seed);

}  // namespace handloco::render
