// Bounding box and consistency of a PointCloud.

#include "handloco/render/point_cloud.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace handloco::render {

Aabb bounding_box(const PointCloud& cloud) {
  Aabb box;
  if (cloud.empty()) return box;
  // Plain floats: Eigen's cwiseMin per point is slower for 10 M points.
  float lo[3] = {cloud.vertices[0].x, cloud.vertices[0].y, cloud.vertices[0].z};
  float hi[3] = {lo[0], lo[1], lo[2]};
  for (const CloudVertex& v : cloud.vertices) {
    lo[0] = std::min(lo[0], v.x);
    lo[1] = std::min(lo[1], v.y);
    lo[2] = std::min(lo[2], v.z);
    hi[0] = std::max(hi[0], v.x);
    hi[1] = std::max(hi[1], v.y);
    hi[2] = std::max(hi[2], v.z);
  }
  box.min = {lo[0], lo[1], lo[2]};
  box.max = {hi[0], hi[1], hi[2]};
  return box;
}

void check_consistent(const PointCloud& cloud) {
  if (!cloud.normals.empty() && cloud.normals.size() != cloud.vertices.size()) {
    throw std::invalid_argument("PointCloud: " + std::to_string(cloud.normals.size()) + " normals for " +
                                std::to_string(cloud.vertices.size()) + " vertices");
  }
  if (!cloud.curvature.empty() && cloud.curvature.size() != cloud.vertices.size()) {
    throw std::invalid_argument("PointCloud: " + std::to_string(cloud.curvature.size()) + " curvature values for " +
                                std::to_string(cloud.vertices.size()) + " vertices");
  }
}

}  // namespace handloco::render
