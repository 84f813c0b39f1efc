#pragma once
// `--watch` (handloco xr and handloco replay): the map the robot is building, followed
// while the app runs (render/'s CloudWatch). Each new complete map is loaded, indexed
// for collision and orbit, and copied into a GPU buffer on the watch thread; the app's
// loop only swaps it into the pipeline and the renderer between two frames, and says
// so on stderr: "cloud: N points from FILE (load X ms, upload Y ms, index Z ms; swap W ms)".

#include <filesystem>
#include <memory>

#include "handloco/pipe/pipeline.hpp"
#include "handloco/render/cloud_watch.hpp"
#include "handloco/vulkan/renderer.hpp"

namespace handloco::vulkan {

struct LiveMapOptions {
  std::filesystem::path path;  // a map file or a directory of maps
  float voxel_size = 0.0f;     // > 0: voxel-downsample each map first
  bool collision = true;       // build the index the pipe collides with (and orbits in)
  MapAxes axes = MapAxes::YUp;  // the maps' frame (config map.axes)
};

class LiveMap {
 public:
  // `renderer` null: nothing is drawn (headless), only the collision map follows. A
  // watched file is the map the app loaded at start: it is loaded again only once it
  // changes; a directory's maps all come from the watch. Throws InputError if the
  // path does not exist.
  LiveMap(const LiveMapOptions& options, Renderer* renderer);
  // Between frames: swaps in a map if one is ready. True when it did.
  bool swap_into(Pipeline& pipeline);
  // A map is being loaded, indexed or uploaded on the watch thread now.
  bool loading() const { return watch_->loading(); }

 private:
  Renderer* renderer_;
  std::unique_ptr<render::CloudWatch> watch_;
};

}  // namespace handloco::vulkan
