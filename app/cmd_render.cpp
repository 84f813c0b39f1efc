// handloco render: one frame of a point cloud, headless, through the Vulkan renderer
// (render/vulkan; docs/rendering.md). Compiled only with HANDLOCO_WITH_RENDER.

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/vulkan/renderer.hpp"
#include "path_option.hpp"

namespace handloco::app {

namespace {

struct RenderOptions {
  std::filesystem::path cloud;
  std::filesystem::path output;
  std::string view;
  std::string size = "1280x720";
  std::string path = "compute";
  bool edl = false;
  bool stereo = false;
  float fov_deg = 90.0f;
  float point_radius = 0.01f;
  float vignette = 0.0f;
  float voxel = 0.0f;
  float ipd = 0.063f;
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

bool parse_float(const std::string& text, float& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, out);
  return error == std::errc{} && ptr == end && std::isfinite(out);
}

// "px,py,pz,qx,qy,qz,qw" -> a pose; an empty string when fine, else what is wrong.
std::string parse_view(const std::string& text, vulkan::ViewPose* pose) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 7) return "expected 7 comma-separated numbers px,py,pz,qx,qy,qz,qw, got " + std::to_string(parts.size());
  float v[7];
  for (int i = 0; i < 7; ++i) {
    if (!parse_float(parts[i], v[i])) return "'" + parts[i] + "' is not a finite number";
  }
  const Eigen::Quaternionf q(v[6], v[3], v[4], v[5]);  // Eigen's constructor takes w first
  if (q.norm() < 1e-6f) return "the quaternion (qx,qy,qz,qw) is zero";
  if (pose != nullptr) *pose = vulkan::ViewPose{Eigen::Vector3f(v[0], v[1], v[2]), q.normalized()};
  return {};
}

std::string parse_size(const std::string& text, int* width, int* height) {
  const std::vector<std::string> parts = split(text, 'x');
  int w = 0, h = 0;
  const auto number = [](const std::string& s, int& out) {
    const auto [ptr, error] = std::from_chars(s.data(), s.data() + s.size(), out);
    return error == std::errc{} && ptr == s.data() + s.size();
  };
  if (parts.size() != 2 || !number(parts[0], w) || !number(parts[1], h)) return "expected WxH, e.g. 1280x720";
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return "width and height must be 16..8192";
  if (width != nullptr) *width = w;
  if (height != nullptr) *height = h;
  return {};
}

int run_render(const RenderOptions& options) {
  vulkan::FrameDesc desc;
  parse_view(options.view, &desc.view);
  parse_size(options.size, &desc.width, &desc.height);
  desc.path = options.path == "points" ? vulkan::RasterPath::Points : vulkan::RasterPath::Compute;
  desc.edl = options.edl;
  desc.stereo = options.stereo;
  desc.ipd_m = options.ipd;
  desc.lens.vertical_fov_rad = options.fov_deg * 3.14159265f / 180.0f;
  desc.point_radius_m = options.point_radius;
  desc.vignette = options.vignette;

  const render::PointCloud cloud = render::load_point_cloud(options.cloud, {options.voxel});
  vulkan::Renderer renderer;
  renderer.set_cloud(cloud);
  const vulkan::FrameStats stats = renderer.draw(desc);
  const std::vector<RgbImage> views = renderer.read_back();
  // Stereo: left and right eye side by side.
  RgbImage image(desc.width * static_cast<int>(views.size()), desc.height);
  for (std::size_t eye = 0; eye < views.size(); ++eye) {
    for (int y = 0; y < desc.height; ++y) {
      for (int x = 0; x < desc.width; ++x) image.set(static_cast<int>(eye) * desc.width + x, y, views[eye].at(x, y));
    }
  }
  write_png(image, options.output);
  std::cout << "render: " << cloud.size() << " points on " << renderer.device_name() << ", path "
            << vulkan::path_name(stats.path) << (stats.path != desc.path ? " (no 64-bit atomics: fallback)" : "") << ", "
            << desc.width << 'x' << desc.height << (desc.stereo ? " x2 (stereo, side by side)" : "") << ", batches drawn "
            << stats.batches_drawn << '/' << stats.batches_total << ", frame " << stats.frame_ms << " ms -> "
            << options.output.string() << '\n';
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  auto* cmd = app.add_subcommand("render", "Render a point cloud from one viewpoint to a PNG (headless Vulkan)");
  add_path_option(cmd, "--cloud", options->cloud, "PLY or PCD file")->required()->option_text("FILE REQUIRED");
  cmd->add_option("--view", options->view,
                  "view pose, world-from-eye (OpenXR: the eye looks along -Z, +Y up): position and unit quaternion")
      ->required()
      ->check(CLI::Validator([](std::string& s) { return parse_view(s, nullptr); }, "PX,PY,PZ,QX,QY,QZ,QW"))
      ->option_text("PX,PY,PZ,QX,QY,QZ,QW REQUIRED");
  add_path_option(cmd, "--out", options->output, "PNG to write (stereo: both eyes side by side)")->required()->option_text("FILE REQUIRED");
  cmd->add_option("--size", options->size, "image size per eye")
      ->check(CLI::Validator([](std::string& s) { return parse_size(s, nullptr, nullptr); }, "WxH"))
      ->option_text("WxH (default: 1280x720)");
  cmd->add_option("--path", options->path, "compute: the compute-shader rasterizer; points: the POINT_LIST pipeline")
      ->check(CLI::IsMember({"compute", "points"}))
      ->option_text("compute|points (default: compute)");
  cmd->add_flag("--edl", options->edl, "eye-dome lighting");
  cmd->add_flag("--stereo", options->stereo, "two eyes (multiview), --ipd apart");
  cmd->add_option("--ipd", options->ipd, "interpupillary distance, metres")->check(CLI::Range(0.0f, 0.2f))->option_text("M (default: 0.063)");
  cmd->add_option("--fov", options->fov_deg, "vertical field of view, degrees")->check(CLI::Range(10.0f, 170.0f))->option_text("DEG (default: 90)");
  cmd->add_option("--point-radius", options->point_radius, "world-space point radius, metres")
      ->check(CLI::Range(0.0f, 1.0f))
      ->option_text("M (default: 0.01)");
  cmd->add_option("--vignette", options->vignette, "comfort vignette strength")->check(CLI::Range(0.0f, 1.0f))->option_text("0..1 (default: 0)");
  cmd->add_option("--voxel", options->voxel, "voxel-downsample the cloud first (metres)")->check(CLI::PositiveNumber)->option_text("M");
  cmd->callback([&action, options] { action = [options] { return run_render(*options); }; });
}

}  // namespace handloco::app
