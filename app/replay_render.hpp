#pragma once
// `handloco replay --render DIR`: frames along the replayed trajectory through the Vulkan
// renderer (render/vulkan/.../replay_frames.hpp), and with --video an MP4 of them made by
// ffmpeg. Included by cmd_replay.cpp only with HANDLOCO_HAS_RENDER (core stays free of
// Vulkan: the replay calls back through ReplayOptions::on_step).

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "command.hpp"
#include "handloco/io/atomic_file.hpp"
#include "handloco/io/utf8_path.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/voxel_downsample.hpp"
#include "handloco/vulkan/live_map.hpp"
#include "handloco/vulkan/replay_frames.hpp"
#include "path_option.hpp"
#include "run_program.hpp"

namespace handloco::app {

struct ReplayRenderFlags {
  std::filesystem::path dir;  // empty: no rendering
  int every = 15;
  std::string size = "640x360";
  std::filesystem::path cloud = "assets/scenes/warehouse.ply";  // replay's --cloud, when given
  bool watched_dir = false;  // --watch on a directory: start empty, the watch brings the maps
  float voxel = 0.0f;
  std::filesystem::path video;
  RobotParams robot;  // how --robot's robot is drawn (the config's robot.*)
  MapAxes axes = MapAxes::YUp;  // the config's map.axes: how the cloud's frame sits in the world
};

// "WxH" with 16 <= W, H <= 8192: an empty string when fine, else what is wrong.
inline std::string parse_replay_size(const std::string& text, int* width, int* height) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  const auto number = [](std::string_view s, int& out) {
    const auto [ptr, error] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && error == std::errc{} && ptr == s.data() + s.size();
  };
  if (x == std::string::npos || !number(std::string_view(text).substr(0, x), w) ||
      !number(std::string_view(text).substr(x + 1), h)) {
    return "expected WxH, e.g. 640x360";
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return "width and height must be 16..8192";
  if (width != nullptr) *width = w;
  if (height != nullptr) *height = h;
  return {};
}

inline void add_replay_render_options(CLI::App* cmd, ReplayRenderFlags& f) {
  auto* render = add_path_option(cmd, "--render", f.dir,
                                 "render every --every-th step from the operator's eye (the view * the head) with the "
                                 "locomotion hand in the mode's colour and the comfort vignette to DIR/frame_<step>.png")
                     ->option_text("DIR");
  cmd->add_option("--every", f.every, "with --render: render steps 0, N, 2N, ...")
      ->check(CLI::Range(1, 1'000'000))
      ->needs(render)
      ->option_text("N (default: 15)");
  cmd->add_option("--size", f.size, "with --render: image size")
      ->check(CLI::Validator([](std::string& s) { return parse_replay_size(s, nullptr, nullptr); }, "WxH"))
      ->needs(render)
      ->option_text("WxH (default: 640x360)");
  cmd->add_option("--voxel", f.voxel, "with --render: voxel-downsample the cloud first (metres), for speed")
      ->check(CLI::PositiveNumber)
      ->needs(render)
      ->option_text("M");
  add_path_option(cmd, "--video", f.video, "with --render: also encode the frames to an MP4 (needs ffmpeg on PATH)")
      ->needs(render)
      ->option_text("FILE.mp4");
}

// Encodes exactly the frames written (an ffconcat list, so stale frames in DIR are left out)
// at the capture's rate over --every, to a temporary name, then renames it into place.
inline void encode_video(const vulkan::ReplayFrameWriter& frames, const ReplayRenderFlags& f) {
  const auto& files = frames.files();
  const auto& times = frames.times();
  double fps = 3.0;
  if (files.size() >= 2 && times.back() > times.front()) {
    fps = static_cast<double>(files.size() - 1) / (static_cast<double>(times.back() - times.front()) * 1e-9);
  }
  const std::filesystem::path list = f.dir / "frames.ffconcat";
  {
    AtomicOutputFile out(list);
    out.stream() << "ffconcat version 1.0\n";
    for (const auto& file : files) {
      // ffconcat quoting: inside '...' nothing is special, so a ' closes, is escaped, reopens.
      std::string quoted;
      for (char c : utf8_of(std::filesystem::absolute(file))) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out.stream() << "file '" << quoted << "'\nduration " << 1.0 / fps << '\n';
    }
    out.commit();
  }
  std::filesystem::path temporary = f.video;
  temporary += ".tmp";
  const int status = run_program({"ffmpeg", "-y", "-loglevel", "error", "-f", "concat", "-safe", "0", "-i", utf8_of(list),
                                  "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-r", std::to_string(fps), "-c:v", "libx264",
                                  "-pix_fmt", "yuv420p", "-f", "mp4", utf8_of(temporary)});
  if (status != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("--video: ffmpeg failed (exit " + std::to_string(status) + ") encoding " + f.video.string());
  }
  std::filesystem::rename(temporary, f.video);
}

// Everything --render needs for one replay: checks first (ffmpeg, the cloud, Vulkan), then
// the hook for ReplayOptions::on_step, then finish() after the replay.
class ReplayRender {
 public:
  // `loaded`: the map replay already read for collision (full resolution), drawn
  // from memory rather than read again; null: read f.cloud. Taken by value and
  // let go once uploaded, so the replay does not hold a second copy of a large
  // map for its whole length.
  ReplayRender(const ReplayRenderFlags& f, std::shared_ptr<const render::PointCloud> loaded) : flags_(f) {
    if (!f.video.empty() && find_on_path("ffmpeg").empty()) {
      throw std::runtime_error("--video needs ffmpeg on PATH (Debian package ffmpeg); it was not found");
    }
    vulkan::ReplayFrameOptions options;
    options.dir = f.dir;
    options.every = f.every;
    options.robot = f.robot;
    parse_replay_size(f.size, &options.width, &options.height);
    const std::shared_ptr<const render::PointCloud> cloud = drawn_cloud(f, std::move(loaded));
    std::error_code error;
    std::filesystem::create_directories(f.dir, error);
    if (error) throw std::runtime_error(f.dir.string() + ": cannot create the frame directory: " + error.message());
    renderer_ = std::make_unique<vulkan::Renderer>();
    renderer_->set_cloud(*cloud);
    writer_ = std::make_unique<vulkan::ReplayFrameWriter>(*renderer_, options);
  }

  // What the renderer starts with: nothing for a watched directory, else the map (read
  // once: replay's collision map when it has one, shared rather than copied),
  // voxel-downsampled when asked, as load_point_cloud would.
  static std::shared_ptr<const render::PointCloud> drawn_cloud(const ReplayRenderFlags& f,
                                                               std::shared_ptr<const render::PointCloud> loaded) {
    if (f.watched_dir) return std::make_shared<const render::PointCloud>();
    if (!loaded) return std::make_shared<const render::PointCloud>(render::load_point_cloud(f.cloud, {f.voxel, f.axes}));
    return render::voxel_downsampled(std::move(loaded), f.voxel);
  }

  // For --watch (handloco/vulkan/live_map.hpp), which swaps the clouds it draws.
  vulkan::Renderer& renderer() { return *renderer_; }

  std::function<void(const ReplayStep&)> hook() {
    return [this](const ReplayStep& step) { (*writer_)(step); };
  }

  void finish() {
    std::cout << "replay: rendered " << writer_->files().size() << " frames (every " << flags_.every << ", "
              << flags_.size << ", " << renderer_->point_count() << " points on " << renderer_->device_name() << ") -> "
              << flags_.dir.string() << '\n';
    if (flags_.video.empty()) return;
    encode_video(*writer_, flags_);
    std::cout << "replay: video -> " << flags_.video.string() << '\n';
  }

 private:
  ReplayRenderFlags flags_;
  std::unique_ptr<vulkan::Renderer> renderer_;
  std::unique_ptr<vulkan::ReplayFrameWriter> writer_;
};

}  // namespace handloco::app
