#include "handloco/pipe/point_index.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handloco {

PointIndex::PointIndex(std::vector<Eigen::Vector3f> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("PointIndex: a map needs at least one point");
  if (points_.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("PointIndex: more than 2^32 - 1 points");
  }
  Eigen::Vector3f lo = points_.front(), hi = points_.front();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3f& p = points_[i];
    if (!p.allFinite()) {
      throw std::invalid_argument("PointIndex: point " + std::to_string(i) + " has a non-finite coordinate");
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bounds_ = {lo.cast<double>(), hi.cast<double>()};
  // A binary tree with leaves of kLeafSize / 2 .. kLeafSize points has fewer than 4 n / kLeafSize nodes.
  nodes_.reserve(4 * points_.size() / kLeafSize + 1);
  nodes_.push_back(Node{0, static_cast<std::uint32_t>(points_.size()), 0, 0, 0.0f});
  build(0, 0);
}

void PointIndex::build(std::uint32_t index, int depth) {
  const std::uint32_t begin = nodes_[index].begin, end = nodes_[index].end;
  if (end - begin <= kLeafSize || depth + 1 >= static_cast<int>(kMaxDepth)) return;
  Eigen::Vector3f lo = points_[begin], hi = points_[begin];
  for (std::uint32_t i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(points_[i]);
    hi = hi.cwiseMax(points_[i]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  // Split by count, not by value: halves even when many points share a coordinate.
  const std::uint32_t mid = begin + (end - begin) / 2;
  const auto first = points_.begin();
  std::nth_element(first + begin, first + mid, first + end,
                   [axis](const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return a[axis] < b[axis]; });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(Node{begin, mid, 0, 0, 0.0f});
  nodes_.push_back(Node{mid, end, 0, 0, 0.0f});
  Node& node = nodes_[index];
  node.left = left;
  node.axis = static_cast<std::uint8_t>(axis);
  node.split = points_[mid][axis];
  build(left, depth + 1);
  build(left + 1, depth + 1);
}

std::optional<NearestPoint> PointIndex::nearest(const Eigen::Vector3d& query, double max_distance) const {
  const Eigen::Vector3f q = query.cast<float>();
  double best_sq = max_distance * max_distance;
  std::optional<std::uint32_t> best;
  // Depth-first, the query's side of each split first; a node is skipped when
  // the split plane alone is farther than the best point found so far.
  struct Pending {
    std::uint32_t node;
    double plane_sq;  // squared distance from the query to the plane that separates it
  };
  std::array<Pending, kMaxDepth> stack;
  std::size_t top = 0;
  stack[top++] = {0, 0.0};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.plane_sq > best_sq) continue;
    const Node& node = nodes_[pending.node];
    if (node.left == 0) {
      for (std::uint32_t i = node.begin; i < node.end; ++i) {
        const double d_sq = (points_[i] - q).cast<double>().squaredNorm();
        if (d_sq <= best_sq) {
          best_sq = d_sq;
          best = i;
        }
      }
      continue;
    }
    const double offset = static_cast<double>(q[node.axis]) - static_cast<double>(node.split);
    const std::uint32_t near_child = offset <= 0.0 ? node.left : node.left + 1;
    const std::uint32_t far_child = offset <= 0.0 ? node.left + 1 : node.left;
    stack[top++] = {far_child, offset * offset};  // popped after the near side
    stack[top++] = {near_child, 0.0};
  }
  if (!best) return std::nullopt;
  return NearestPoint{points_[*best].cast<double>(), std::sqrt(best_sq)};
}

}  // namespace handloco
