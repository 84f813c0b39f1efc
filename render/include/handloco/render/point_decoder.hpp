#pragma once
// Stored points -> PointCloud: the one conversion loop both formats share.
// Binary PLY and PCD records go through it straight from the read buffer;
// ASCII lines are first parsed into native records of the same layout.

#include <cstddef>
#include <cstdint>

#include "handloco/render/cloud_fields.hpp"
#include "handloco/render/point_cloud.hpp"

namespace handloco::render {

class CloudBuilder {
 public:
  // Sizes the cloud's arrays for `capacity` points once (the header's count,
  // already checked against the file's size): appending never reallocates.
  CloudBuilder(const CloudFieldMap& map, std::size_t capacity);

  // Decodes `count` points from `data` (map's offsets are relative to it),
  // dropping those whose x, y or z is NaN or infinite. `swap_bytes`: the data
  // is big-endian (PLY binary_big_endian). Throws std::logic_error past capacity.
  void append(const std::byte* data, std::size_t count, bool swap_bytes);

  std::size_t kept() const { return kept_; }
  std::size_t dropped() const { return seen_ - kept_; }
  // True when the map allows the specialised float32 loop (RTAB-Map and PCL files do).
  bool uses_fast_path() const { return fast_; }

  // The cloud, trimmed to the kept points (shrinking does not reallocate).
  PointCloud take();

 private:
  CloudFieldMap map_;
  PointCloud cloud_;
  std::size_t capacity_;
  std::size_t kept_ = 0;
  std::size_t seen_ = 0;
  bool fast_;
};

}  // namespace handloco::render
