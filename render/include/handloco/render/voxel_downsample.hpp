#pragma once
// Voxel-grid downsampling: one point per occupied voxel.

#include <memory>

#include "handloco/render/point_cloud.hpp"

namespace handloco::render {

// Voxels are the cubes [i, i+1) * voxel_size on each axis, anchored at the
// origin (so a voxel's contents do not depend on the rest of the cloud). Each
// occupied voxel gives one point: the centroid of its points, their mean
// colour and alpha (rounded), their mean normal renormalised (zero where they
// cancel), their mean curvature. The output is ordered by voxel (z, then y,
// then x index) and, like the sums, independent of thread count or hashing:
// the same input gives the same bytes. Throws std::invalid_argument unless
// voxel_size > 0 and the cloud spans fewer than 2^21 voxels per axis.
PointCloud voxel_downsample(const PointCloud& cloud, float voxel_size);

// A cloud already read whole as load_point_cloud(path, {voxel_size}) would give it:
// voxel-downsampled when voxel_size > 0, else `cloud` itself (shared, not copied). For
// a map read once and used twice (the collision index and the drawn copy).
std::shared_ptr<const PointCloud> voxel_downsampled(std::shared_ptr<const PointCloud> cloud, float voxel_size);

}  // namespace handloco::render
