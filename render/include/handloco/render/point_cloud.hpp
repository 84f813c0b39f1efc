#pragma once
// A point cloud as the renderer wants it: position and colour packed into one
// 16-byte vertex (what a compute-shader rasterizer reads per point, so the hot
// array is exactly 16 B/point), the optional attributes in arrays of their own.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace handloco::render {

struct CloudVertex {
  // Deliberately leaves the members uninitialised: loaders size the array once
  // and overwrite every element, and zero-filling 10 M vertices first would cost
  // a good part of the load (std::vector value-initialises trivial types).
  CloudVertex() noexcept {}  // NOLINT(modernize-use-equals-default): `= default` would zero-fill
  CloudVertex(float x_, float y_, float z_, std::uint8_t r_, std::uint8_t g_, std::uint8_t b_,
              std::uint8_t a_ = 255) noexcept
      : x(x_), y(y_), z(z_), r(r_), g(g_), b(b_), a(a_) {}

  Eigen::Vector3f position() const { return {x, y, z}; }

  // Metres. The last word is RGBA8: read as a little-endian uint32, r is the low byte.
  float x, y, z;
  std::uint8_t r, g, b, a;

  friend bool operator==(const CloudVertex& p, const CloudVertex& q) {
    return p.x == q.x && p.y == q.y && p.z == q.z && p.r == q.r && p.g == q.g && p.b == q.b && p.a == q.a;
  }
};
static_assert(sizeof(CloudVertex) == 16, "the renderer reads 16-byte vertices");
static_assert(alignof(CloudVertex) == 4);

struct PointCloud {
  std::vector<CloudVertex> vertices;
  std::vector<Eigen::Vector3f> normals;  // empty, or one per vertex
  std::vector<float> curvature;          // empty, or one per vertex

  std::size_t size() const { return vertices.size(); }
  bool empty() const { return vertices.empty(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_curvature() const { return !curvature.empty(); }
  // Bytes held by the arrays' elements (what a loaded cloud costs in memory).
  std::size_t payload_bytes() const {
    return vertices.size() * sizeof(CloudVertex) + normals.size() * sizeof(Eigen::Vector3f) +
           curvature.size() * sizeof(float);
  }
};

// Axis-aligned box. The default one is empty (min > max) and grows with extend().
struct Aabb {
  Eigen::Vector3f min{Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity())};
  Eigen::Vector3f max{Eigen::Vector3f::Constant(-std::numeric_limits<float>::infinity())};

  static Aabb from_corners(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) { return {lo, hi}; }
  bool empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3f size() const { return empty() ? Eigen::Vector3f::Zero() : Eigen::Vector3f(max - min); }
  Eigen::Vector3f center() const { return (min + max) * 0.5f; }
  bool contains(const Eigen::Vector3f& p) const { return (p.array() >= min.array()).all() && (p.array() <= max.array()).all(); }
  void extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

// The box of all vertices (empty for an empty cloud).
Aabb bounding_box(const PointCloud& cloud);

// Throws std::invalid_argument unless normals and curvature are empty or one per vertex.
void check_consistent(const PointCloud& cloud);

}  // namespace handloco::render
