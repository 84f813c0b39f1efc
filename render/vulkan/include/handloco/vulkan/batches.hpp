#pragma once
// Point batches for frustum culling: the cloud is reordered along a Morton (Z-order)
// curve so that each run of kBatchSize consecutive points is spatially compact, and each
// run gets its bounding box. The renderer culls the boxes on the CPU each frame and draws
// only the visible runs (one compute workgroup, or one draw range, per batch).

#include <cstdint>
#include <span>
#include <vector>

#include "handloco/render/point_cloud.hpp"
#include "handloco/vulkan/camera.hpp"

namespace handloco::vulkan {

inline constexpr std::uint32_t kBatchSize = 4096;

struct PointBatches {
  std::vector<render::CloudVertex> vertices;  // the cloud's points, reordered
  std::vector<render::Aabb> boxes;            // box i holds vertices [i * batch_size, (i + 1) * batch_size)
  std::uint32_t batch_size = kBatchSize;
};

// Reorders along a Morton curve (21 bits per axis over the cloud's bounding cube; stable, so the
// same cloud gives the same order) and boxes each batch. batch_size >= 1.
PointBatches make_batches(std::span<const render::CloudVertex> vertices, std::uint32_t batch_size = kBatchSize);

// The indices of the batches whose box meets any of the frustums, ascending.
std::vector<std::uint32_t> visible_batches(std::span<const render::Aabb> boxes, std::span<const Frustum> frustums);

}  // namespace handloco::vulkan
