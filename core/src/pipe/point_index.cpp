// PointIndex on nanoflann's KDTreeSingleIndexAdaptor (point_index.hpp).

#include "handloco/pipe/point_index.hpp"

#include <nanoflann.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace handloco {

namespace {

// nanoflann's view of the points: coordinates read as double, so every
// distance is computed in double.
struct PointsAdaptor {
  std::vector<Eigen::Vector3f> points;

  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::uint32_t index, std::size_t axis) const {
    return static_cast<double>(points[index][static_cast<Eigen::Index>(axis)]);
  }
  template <typename Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // nanoflann computes the bounds itself
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor, double>,
                                                   PointsAdaptor, 3, std::uint32_t>;

// A result set that hands every point within the radius to a callback and
// stores nothing (nanoflann's RadiusResultSet collects them in a vector).
class VisitResultSet {
 public:
  VisitResultSet(double radius_sq, const PointsAdaptor& points, void* context,
                 void (*visit)(void*, const Eigen::Vector3f&))
      // nanoflann keeps a point when its distance is < worstDist(): the next double
      // above r² keeps the points exactly on the sphere too.
      : bound_(std::nextafter(radius_sq, std::numeric_limits<double>::infinity())),
        points_(points),
        context_(context),
        visit_(visit) {}

  std::size_t size() const { return 0; }
  bool full() const { return true; }
  double worstDist() const { return bound_; }
  bool addPoint(double /*distance_sq*/, std::uint32_t index) {
    visit_(context_, points_.points[index]);
    return true;  // go on: every point in the ball is wanted
  }

 private:
  double bound_;
  const PointsAdaptor& points_;
  void* context_;
  void (*visit_)(void*, const Eigen::Vector3f&);
};

}  // namespace

struct PointIndex::Tree {
  explicit Tree(std::vector<Eigen::Vector3f> points)
      : adaptor{std::move(points)}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}

  PointsAdaptor adaptor;  // before `index`, which refers to it
  KdTree index;           // built by its constructor
};

PointIndex::PointIndex(std::vector<Eigen::Vector3f> points) {
  if (points.empty()) throw std::invalid_argument("PointIndex: a map needs at least one point");
  if (points.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("PointIndex: more than 2^32 - 1 points");
  }
  Eigen::Vector3f lo = points.front(), hi = points.front();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) {
      throw std::invalid_argument("PointIndex: point " + std::to_string(i) + " has a non-finite coordinate");
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bounds_ = {lo.cast<double>(), hi.cast<double>()};
  tree_ = std::make_unique<Tree>(std::move(points));
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

const std::vector<Eigen::Vector3f>& PointIndex::points() const { return tree_->adaptor.points; }

std::optional<NearestPoint> PointIndex::nearest(const Eigen::Vector3d& query, double max_distance) const {
  std::uint32_t index = 0;
  double distance_sq = 0.0;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&index, &distance_sq);
  // The result set's worst distance is its one slot: starting it at max_distance² (just above,
  // so that a point exactly that far counts) prunes every branch farther than that.
  const double limit_sq = max_distance * max_distance;
  if (std::isfinite(limit_sq)) distance_sq = std::nextafter(limit_sq, std::numeric_limits<double>::infinity());
  tree_->index.findNeighbors(result, query.data(), nanoflann::SearchParams());
  if (result.size() == 0) return std::nullopt;
  return NearestPoint{points()[index].cast<double>(), std::sqrt(distance_sq)};
}

void PointIndex::visit_within_erased(const Eigen::Vector3d& center, double radius, void* context,
                                     void (*visit)(void*, const Eigen::Vector3f&)) const {
  VisitResultSet result(radius * radius, tree_->adaptor, context, visit);
  tree_->index.findNeighbors(result, center.data(), nanoflann::SearchParams());
}

}  // namespace handloco
