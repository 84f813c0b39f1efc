#pragma once
// A spatial index over a map's points (a static k-d tree), built once per map:
// the nearest point to a query and every point within a radius, both exact.
// The collision stage (collision.hpp) asks it, per frame, for the points near
// the eye; bench/bench_point_index.cpp measures build and query on 10 M points.
//
// Why a k-d tree and not a voxel grid: the clearance (distance to the nearest
// point) must be exact however far the eye is from the map, and a grid's
// search grows with the cube of that distance, while the tree's stays
// logarithmic in the number of points whatever the spacing.
//
// Build: median splits on the widest axis of each node's box (std::nth_element),
// leaves of at most kLeafSize points; the points are reordered into the tree's
// order and kept as float (12 B/point, plus about 3 B/point of nodes).
// Queries allocate nothing.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace handloco {

// The map's axis-aligned bounds.
struct PointBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

struct NearestPoint {
  Eigen::Vector3d point;
  double distance = 0.0;
};

class PointIndex {
 public:
  static constexpr std::uint32_t kLeafSize = 16;

  // Throws std::invalid_argument for no points or a non-finite coordinate
  // (the loaders drop those; a map without points cannot bound anything).
  explicit PointIndex(std::vector<Eigen::Vector3f> points);

  std::size_t size() const { return points_.size(); }
  const PointBounds& bounds() const { return bounds_; }
  // The points, in the tree's order.
  const std::vector<Eigen::Vector3f>& points() const { return points_; }

  // The nearest point to `query`, if one lies within max_distance (default: any).
  std::optional<NearestPoint> nearest(const Eigen::Vector3d& query,
                                      double max_distance = std::numeric_limits<double>::infinity()) const;

  // Calls visit(const Eigen::Vector3f& point) for every point within `radius` of `center`.
  template <typename Visit>
  void visit_within(const Eigen::Vector3d& center, double radius, Visit&& visit) const;

 private:
  struct Node {
    std::uint32_t begin = 0, end = 0;  // its points: points_[begin, end)
    std::uint32_t left = 0;            // children: left and left + 1; 0 for a leaf
    std::uint8_t axis = 0;
    float split = 0.0f;                // points_[begin, mid) <= split <= points_[mid, end)
  };
  // Depth of the tree is about log2(n / kLeafSize) + 1: 64 covers any size_t count.
  static constexpr std::size_t kMaxDepth = 64;

  void build(std::uint32_t node, int depth);

  std::vector<Eigen::Vector3f> points_;
  std::vector<Node> nodes_;
  PointBounds bounds_;
};

template <typename Visit>
void PointIndex::visit_within(const Eigen::Vector3d& center, double radius, Visit&& visit) const {
  const double radius_sq = radius * radius;
  const Eigen::Vector3f c = center.cast<float>();
  std::array<std::uint32_t, kMaxDepth> stack;
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.left == 0) {
      for (std::uint32_t i = node.begin; i < node.end; ++i) {
        if ((points_[i] - c).cast<double>().squaredNorm() <= radius_sq) visit(points_[i]);
      }
      continue;
    }
    const double offset = static_cast<double>(c[node.axis]) - static_cast<double>(node.split);
    // One side always, the other only if the ball crosses the split plane.
    if (offset <= radius) stack[top++] = node.left;
    if (offset >= -radius) stack[top++] = node.left + 1;
  }
}

}  // namespace handloco
