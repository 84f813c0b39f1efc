#pragma once
// Following a map as the robot builds it (`--watch`): a thread polls a file or
// a directory, loads each new complete map off the frame loop, and hands it to
// the frame loop, which swaps it in between two frames (take()).
//
// What counts as a new map:
//   a file    the same path with a new size or modification time (replaced);
//   a dir     the newest (by modification time, then name) .ply / .pcd file
//             whose name is not a temporary one (is_temporary_name).
// A candidate is taken only once it is complete: its size and modification
// time stayed the same over settle_ms (two polls at least), because
// pcl_ros's pointcloud_to_pcd names its files by stamp and writes them in
// place, with no temporary name (docs/live-map.md), and it then loads without
// error. A stable file that does not load is reported once (on_message:
// "cloud: FILE: what; keeping the current map") and the current map stays;
// it is tried again only if it changes.
//
// Memory: at most one map waits for take(); the thread loads no further map
// until it is taken, so with the map in use there are at most two in memory.
// `prepare` runs on the watch thread after a load (the renderer's upload, the
// collision index): the frame loop only swaps pointers.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "handloco/render/cloud_loader.hpp"

namespace handloco::render {

// Names a writer uses while a file is not finished: a leading '.', a trailing
// '~', or the suffixes .tmp, .part, .partial, .swp (before or after .ply/.pcd).
bool is_temporary_name(const std::filesystem::path& file);

// The newest map-looking file in `dir` (see above); nullopt if there is none.
std::optional<std::filesystem::path> newest_map_file(const std::filesystem::path& dir);

struct WatchedMap {
  std::filesystem::path file;
  PointCloud cloud;            // after voxel downsampling; prepare() may move it away
  double load_ms = 0.0;        // load + voxel downsampling
  double prepare_ms = 0.0;     // the prepare callback
  std::shared_ptr<void> prepared;  // what prepare() made (the caller's type)
};

struct CloudWatchOptions {
  std::filesystem::path path;  // a file or a directory
  float voxel_size = 0.0f;     // > 0: voxel_downsample after loading
  MapAxes axes = MapAxes::YUp;  // the maps' frame (config map.axes)
  std::chrono::milliseconds poll{100};
  std::chrono::milliseconds settle{250};  // a candidate unchanged this long is complete
  // The current map's file (already loaded by the caller): not loaded again until it changes.
  std::optional<std::filesystem::path> current;
  // On the watch thread, after each load. An exception it throws is reported
  // like a load error and the map is dropped.
  std::function<void(WatchedMap&)> prepare;
  std::function<void(const std::string&)> on_message;  // default: std::cerr
};

class CloudWatch {
 public:
  // Starts the thread. Throws InputError if the path does not exist.
  explicit CloudWatch(CloudWatchOptions options);
  ~CloudWatch();  // stops and joins the thread
  CloudWatch(const CloudWatch&) = delete;
  CloudWatch& operator=(const CloudWatch&) = delete;

  // The map loaded since the last take(), if any; never blocks on a load.
  std::optional<WatchedMap> take();
  // Blocks until a map is ready or `timeout` passes (tests, and a start with no map yet).
  std::optional<WatchedMap> wait_take(std::chrono::milliseconds timeout);
  std::uint64_t loads() const { return loads_.load(); }    // maps made ready so far
  bool loading() const { return loading_.load(); }         // a load or prepare is running now
  std::uint64_t errors() const { return errors_.load(); }  // stable files that did not load

 private:
  struct Seen {
    std::filesystem::path file;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime{};
    bool operator==(const Seen&) const = default;
  };
  void run();
  std::optional<Seen> look() const;
  void load(const Seen& seen);
  void say(const std::string& message) const;

  CloudWatchOptions options_;
  bool directory_ = false;
  std::optional<Seen> done_;        // the last file loaded or rejected, as it was then
  std::optional<Seen> candidate_;   // seen unchanged since candidate_since_
  std::chrono::steady_clock::time_point candidate_since_{};
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<WatchedMap> ready_;  // guarded by mutex_
  bool stop_ = false;                // guarded by mutex_
  std::atomic<std::uint64_t> loads_{0};
  std::atomic<std::uint64_t> errors_{0};
  std::atomic<bool> loading_{false};
  std::thread thread_;
};

}  // namespace handloco::render
