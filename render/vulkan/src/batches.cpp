// Morton ordering and per-batch boxes (batches.hpp).

#include "handloco/vulkan/batches.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace handloco::vulkan {

namespace {

// Spreads the low 21 bits of v so that two zero bits separate each (the Morton interleave).
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1FFFFF;
  v = (v | v << 32) & 0x1F00000000FFFFull;
  v = (v | v << 16) & 0x1F0000FF0000FFull;
  v = (v | v << 8) & 0x100F00F00F00F00Full;
  v = (v | v << 4) & 0x10C30C30C30C30C3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

}  // namespace

PointBatches make_batches(std::span<const render::CloudVertex> vertices, std::uint32_t batch_size) {
  if (batch_size == 0) throw std::invalid_argument("make_batches: batch size must be >= 1");
  PointBatches out;
  out.batch_size = batch_size;
  if (vertices.empty()) return out;

  render::Aabb box;
  for (const render::CloudVertex& v : vertices) box.extend(v.position());
  // Cubic cells (the largest side on every axis): a batch then spans similar lengths each way.
  const float side = std::max(box.size().maxCoeff(), 1e-6f);
  const Eigen::Vector3f extent = Eigen::Vector3f::Constant(side);
  const float cells = static_cast<float>((1u << 21) - 1);

  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3f unit = (vertices[i].position() - box.min).cwiseQuotient(extent);
    const auto cell = [&](int axis) { return static_cast<std::uint64_t>(std::clamp(unit[axis], 0.0f, 1.0f) * cells); };
    keys[i] = {spread_bits(cell(0)) | spread_bits(cell(1)) << 1 | spread_bits(cell(2)) << 2, static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end());  // ties broken by index: deterministic

  out.vertices.resize(vertices.size());
  for (std::size_t i = 0; i < keys.size(); ++i) out.vertices[i] = vertices[keys[i].second];
  const std::size_t batches = (vertices.size() + batch_size - 1) / batch_size;
  out.boxes.resize(batches);
  for (std::size_t i = 0; i < out.vertices.size(); ++i) out.boxes[i / batch_size].extend(out.vertices[i].position());
  return out;
}

std::vector<std::uint32_t> visible_batches(std::span<const render::Aabb> boxes, std::span<const Frustum> frustums) {
  std::vector<std::uint32_t> visible;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (std::any_of(frustums.begin(), frustums.end(), [&](const Frustum& f) { return f.intersects(boxes[i]); })) {
      visible.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return visible;
}

}  // namespace handloco::vulkan
