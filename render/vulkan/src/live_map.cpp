#include "handloco/vulkan/live_map.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <vector>

namespace handloco::vulkan {
namespace {

// What the watch thread makes of a loaded map.
struct PreparedMap {
  std::shared_ptr<const PointIndex> index;     // null: collision off
  std::optional<PreparedCloud> cloud;  // none: headless
  std::size_t points = 0;
  double index_ms = 0.0;
  double upload_ms = 0.0;
};

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

LiveMap::LiveMap(const LiveMapOptions& options, Renderer* renderer) : renderer_(renderer) {
  render::CloudWatchOptions o;
  o.path = options.path;
  o.voxel_size = options.voxel_size;
  o.axes = options.axes;
  if (!std::filesystem::is_directory(options.path)) o.current = options.path;
  o.prepare = [renderer, collision = options.collision](render::WatchedMap& map) {
    auto prepared = std::make_shared<PreparedMap>();
    prepared->points = map.cloud.size();
    if (collision) {
      const auto start = std::chrono::steady_clock::now();
      std::vector<Eigen::Vector3f> points;
      points.reserve(map.cloud.size());
      for (const render::CloudVertex& v : map.cloud.vertices) points.push_back(v.position());
      prepared->index = std::make_shared<const PointIndex>(std::move(points));
      prepared->index_ms = ms_since(start);
    }
    if (renderer != nullptr) {
      const auto start = std::chrono::steady_clock::now();
      prepared->cloud = renderer->prepare_cloud(map.cloud);
      prepared->upload_ms = ms_since(start);
    }
    map.cloud = {};  // the GPU and the index hold what is needed: at most two maps in memory
    map.prepared = std::move(prepared);
  };
  watch_ = std::make_unique<render::CloudWatch>(std::move(o));
}

bool LiveMap::swap_into(Pipeline& pipeline) {
  std::optional<render::WatchedMap> map = watch_->take();
  if (!map) return false;
  auto& prepared = *std::static_pointer_cast<PreparedMap>(map->prepared);
  const auto start = std::chrono::steady_clock::now();
  pipeline.set_map(prepared.index);
  if (renderer_ != nullptr && prepared.cloud) renderer_->swap_cloud(std::move(*prepared.cloud));
  // The old map's index and GPU buffer were freed by the two calls above.
  std::cerr << "cloud: " << prepared.points << " points from " << map->file.string() << " (load " << map->load_ms
            << " ms, upload " << prepared.upload_ms << " ms, index " << prepared.index_ms << " ms; swap "
            << ms_since(start) << " ms)\n";
  return true;
}

}  // namespace handloco::vulkan
