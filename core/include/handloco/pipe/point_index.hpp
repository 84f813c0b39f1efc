#pragma once
// A spatial index over a map's points, built once per map: the nearest point
// to a query and every point within a radius, both exact. The collision stage
// (collision.hpp) asks it, per frame, for the points near the eye;
// bench/bench_collision.cpp measures build and query on 10 M points.
//
// The index is nanoflann's static k-d tree (Debian's libnanoflann-dev, header
// only), kept out of this header so that nothing that includes it needs
// nanoflann. Why a k-d tree and not a voxel grid: the clearance (distance to
// the nearest point) must be exact however far the eye is from the map, and a
// grid's search grows with the cube of that distance, while the tree's stays
// logarithmic in the number of points whatever the spacing.
//
// Memory: the points as float (12 B/point) plus the tree's index and nodes
// (about 5 B/point with leaves of kLeafSize points). Distances are computed in
// double from the float points. Queries allocate nothing.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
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
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  std::size_t size() const { return points().size(); }
  const PointBounds& bounds() const { return bounds_; }
  // The points, as given.
  const std::vector<Eigen::Vector3f>& points() const;

  // The nearest point to `query`, if one lies within max_distance (default: any).
  std::optional<NearestPoint> nearest(const Eigen::Vector3d& query,
                                      double max_distance = std::numeric_limits<double>::infinity()) const;

  // Calls visit(const Eigen::Vector3f& point) for every point within `radius` of `center`.
  template <typename Visit>
  void visit_within(const Eigen::Vector3d& center, double radius, Visit&& visit) const {
    visit_within_erased(center, radius, &visit, [](void* context, const Eigen::Vector3f& point) {
      (*static_cast<std::remove_reference_t<Visit>*>(context))(point);
    });
  }

 private:
  struct Tree;  // nanoflann's, in point_index.cpp
  // visit_within without the template: the callback through a context pointer (no allocation).
  void visit_within_erased(const Eigen::Vector3d& center, double radius, void* context,
                           void (*visit)(void*, const Eigen::Vector3f&)) const;

  std::unique_ptr<Tree> tree_;
  PointBounds bounds_;
};

}  // namespace handloco
