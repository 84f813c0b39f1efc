// Sort points by voxel key, then average each run of equal keys in input order.

#include "handloco/render/voxel_downsample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace handloco::render {

namespace {
constexpr int kAxisBits = 21;
constexpr std::int64_t kAxisVoxels = std::int64_t{1} << kAxisBits;
}  // namespace

std::shared_ptr<const PointCloud> voxel_downsampled(std::shared_ptr<const PointCloud> cloud, float voxel_size) {
  if (!(voxel_size > 0.0f)) return cloud;
  return std::make_shared<const PointCloud>(voxel_downsample(*cloud, voxel_size));
}

PointCloud voxel_downsample(const PointCloud& cloud, float voxel_size) {
  if (!(voxel_size > 0.0f) || !std::isfinite(voxel_size)) {
    throw std::invalid_argument("voxel_downsample: voxel size must be a positive number, got " + std::to_string(voxel_size));
  }
  check_consistent(cloud);
  PointCloud out;
  if (cloud.empty()) return out;

  const Aabb box = bounding_box(cloud);
  const double inverse = 1.0 / static_cast<double>(voxel_size);
  auto index = [&](float value) { return static_cast<std::int64_t>(std::floor(static_cast<double>(value) * inverse)); };
  const std::int64_t lo[3] = {index(box.min.x()), index(box.min.y()), index(box.min.z())};
  for (int axis = 0; axis < 3; ++axis) {
    if (index(box.max[axis]) - lo[axis] >= kAxisVoxels) {
      throw std::invalid_argument("voxel_downsample: voxel size " + std::to_string(voxel_size) +
                                  " m is too small for the cloud's extent (more than 2^21 voxels along an axis)");
    }
  }
  if (cloud.size() > UINT32_MAX) throw std::invalid_argument("voxel_downsample: more than 2^32 points");

  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const CloudVertex& v = cloud.vertices[i];
    const auto ix = static_cast<std::uint64_t>(index(v.x) - lo[0]);
    const auto iy = static_cast<std::uint64_t>(index(v.y) - lo[1]);
    const auto iz = static_cast<std::uint64_t>(index(v.z) - lo[2]);
    keyed[i] = {(iz << (2 * kAxisBits)) | (iy << kAxisBits) | ix, static_cast<std::uint32_t>(i)};
  }
  // Ties broken by index: each voxel's points are summed in input order.
  std::sort(keyed.begin(), keyed.end());

  std::size_t voxels = 0;
  for (std::size_t i = 0; i < keyed.size(); ++i) voxels += (i == 0 || keyed[i].first != keyed[i - 1].first) ? 1 : 0;
  out.vertices.reserve(voxels);
  if (cloud.has_normals()) out.normals.reserve(voxels);
  if (cloud.has_curvature()) out.curvature.reserve(voxels);

  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin;
    double sx = 0, sy = 0, sz = 0, sc = 0;
    std::uint64_t sr = 0, sg = 0, sb = 0, sa = 0;
    Eigen::Vector3d sn = Eigen::Vector3d::Zero();
    for (; end < keyed.size() && keyed[end].first == keyed[begin].first; ++end) {
      const std::uint32_t i = keyed[end].second;
      const CloudVertex& v = cloud.vertices[i];
      sx += v.x;
      sy += v.y;
      sz += v.z;
      sr += v.r;
      sg += v.g;
      sb += v.b;
      sa += v.a;
      if (cloud.has_normals()) sn += cloud.normals[i].cast<double>();
      if (cloud.has_curvature()) sc += cloud.curvature[i];
    }
    const auto n = static_cast<double>(end - begin);
    const std::uint64_t count = end - begin;
    auto mean_channel = [&](std::uint64_t sum) { return static_cast<std::uint8_t>((sum + count / 2) / count); };
    out.vertices.emplace_back(static_cast<float>(sx / n), static_cast<float>(sy / n), static_cast<float>(sz / n), mean_channel(sr),
                              mean_channel(sg), mean_channel(sb), mean_channel(sa));
    if (cloud.has_normals()) {
      const double length = sn.norm();
      out.normals.push_back(length > 1e-12 ? Eigen::Vector3f((sn / length).cast<float>()) : Eigen::Vector3f::Zero());
    }
    if (cloud.has_curvature()) out.curvature.push_back(static_cast<float>(sc / n));
    begin = end;
  }
  return out;
}

}  // namespace handloco::render
