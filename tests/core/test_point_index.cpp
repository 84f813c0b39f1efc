// PointIndex, the k-d tree under collision: every query against brute force
// over the same points.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "handloco/pipe/point_index.hpp"
#include "support/allocation_counter.hpp"

namespace handloco {
namespace {

// Random points in a 10 x 3 x 10 m box, a dense cluster and duplicates: the
// shapes a scan has (open space, a surface seen up close, repeated returns).
std::vector<Eigen::Vector3f> random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-5.0f, 5.0f), y(0.0f, 3.0f), z(-5.0f, 5.0f), near(-0.05f, 0.05f);
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  for (std::size_t i = 0; i < n / 4; ++i) points.emplace_back(1.0f + near(rng), 1.5f + near(rng), near(rng));
  for (std::size_t i = 0; i < 50; ++i) points.emplace_back(-2.0f, 1.0f, 2.0f);
  return points;
}

double brute_nearest(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points) best = std::min(best, (p - q.cast<float>()).cast<double>().norm());
  return best;
}

std::vector<Eigen::Vector3d> random_queries(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  // Inside the points' box and up to 3 m beyond it.
  std::uniform_real_distribution<double> x(-8.0, 8.0), y(-3.0, 6.0), z(-8.0, 8.0);
  std::vector<Eigen::Vector3d> queries;
  for (std::size_t i = 0; i < n; ++i) queries.emplace_back(x(rng), y(rng), z(rng));
  queries.emplace_back(1.0, 1.5, 0.0);   // in the cluster
  queries.emplace_back(-2.0, 1.0, 2.0);  // on the duplicates
  return queries;
}

TEST(PointIndex, NearestMatchesBruteForceOnRandomPoints) {
  const auto points = random_points(20'000, 1);
  const PointIndex index(points);
  for (const Eigen::Vector3d& q : random_queries(400, 2)) {
    const auto nearest = index.nearest(q);
    ASSERT_TRUE(nearest.has_value());
    EXPECT_NEAR(nearest->distance, brute_nearest(points, q), 1e-6) << q.transpose();
    EXPECT_NEAR((nearest->point - q).norm(), nearest->distance, 1e-6);
  }
}

TEST(PointIndex, NearestWithinAMaximumDistanceIsNothingWhenAllAreFarther) {
  const auto points = random_points(5'000, 3);
  const PointIndex index(points);
  for (const Eigen::Vector3d& q : random_queries(200, 4)) {
    const double truth = brute_nearest(points, q);
    const auto limited = index.nearest(q, 0.3);
    EXPECT_EQ(limited.has_value(), truth <= 0.3) << q.transpose();
    if (limited) {
      EXPECT_NEAR(limited->distance, truth, 1e-6);
    }
  }
}

TEST(PointIndex, VisitWithinFindsExactlyThePointsInTheBall) {
  const auto points = random_points(20'000, 5);
  const PointIndex index(points);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> radius(0.01, 1.5);
  for (const Eigen::Vector3d& q : random_queries(200, 7)) {
    const double r = radius(rng);
    std::size_t expected = 0;
    Eigen::Vector3d expected_sum = Eigen::Vector3d::Zero();
    for (const auto& p : points) {
      if ((p - q.cast<float>()).cast<double>().squaredNorm() <= r * r) {
        ++expected;
        expected_sum += p.cast<double>();
      }
    }
    std::size_t found = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    index.visit_within(q, r, [&](const Eigen::Vector3f& p) {
      ++found;
      sum += p.cast<double>();
    });
    EXPECT_EQ(found, expected) << q.transpose() << " r " << r;
    EXPECT_NEAR((sum - expected_sum).norm(), 0.0, 1e-6);
  }
}

TEST(PointIndex, KeepsEveryPointAndItsBounds) {
  const auto points = random_points(3'000, 8);
  const PointIndex index(points);
  EXPECT_EQ(index.size(), points.size());
  Eigen::Vector3f lo = points[0], hi = points[0];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), indexed_sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    sum += p.cast<double>();
  }
  for (const auto& p : index.points()) indexed_sum += p.cast<double>();
  EXPECT_NEAR((sum - indexed_sum).norm(), 0.0, 1e-6);
  EXPECT_EQ(index.bounds().min, lo.cast<double>());
  EXPECT_EQ(index.bounds().max, hi.cast<double>());
}

TEST(PointIndex, OnePointAndManyIdenticalPoints) {
  const PointIndex one({Eigen::Vector3f(1, 2, 3)});
  EXPECT_NEAR(one.nearest(Eigen::Vector3d(1, 2, 4))->distance, 1.0, 1e-9);
  const PointIndex same(std::vector<Eigen::Vector3f>(1000, Eigen::Vector3f(0, 1, 0)));
  EXPECT_NEAR(same.nearest(Eigen::Vector3d(0, 0, 0))->distance, 1.0, 1e-9);
  std::size_t n = 0;
  same.visit_within(Eigen::Vector3d(0, 0.5, 0), 0.5, [&](const Eigen::Vector3f&) { ++n; });
  EXPECT_EQ(n, 1000u);
}

TEST(PointIndex, QueriesAllocateNothing) {
  // The collision stage asks these every frame: no heap allocation allowed there.
  const PointIndex index(random_points(20000, 9));
  const auto queries = random_queries(50, 10);
  double found = 0.0;
  long allocations = 0;
  {
    handloco::test::AllocationCounter counter;
    for (const Eigen::Vector3d& q : queries) {
      found += index.nearest(q)->distance;
      if (const auto near = index.nearest(q, 0.2)) found += near->distance;
      index.visit_within(q, 0.3, [&](const Eigen::Vector3f& p) { found += static_cast<double>(p.x()); });
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(found));
}

TEST(PointIndex, RejectsNoPointsAndNonFiniteOnes) {
  EXPECT_THROW(PointIndex({}), std::invalid_argument);
  EXPECT_THROW(PointIndex({Eigen::Vector3f(0, std::nanf(""), 0)}), std::invalid_argument);
}

}  // namespace
}  // namespace handloco
