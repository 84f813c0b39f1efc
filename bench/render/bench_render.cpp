// bench_render: points/s of the compute-shader rasterizer and of the POINT_LIST pipeline
// on one synthetic cloud, measured in the same run, and their ratio.
//   bench_render [--points N] [--size WxH] [--stereo] [--frames K] [--radius M]
// The cloud: N uniformly random points filling a 40 x 10 x 40 m room around the viewer,
// who looks down its length, so that culling keeps about 40 % of the batches: like a
// warehouse map seen from inside. Time per frame, GPU timestamps, the same spans on both
// paths (FrameStats): the point pass (compute: fill + raster into the 64-bit words;
// POINT_LIST: the render pass with its clears), which the ratio compares, and the scene
// (the point pass plus the post pass that makes the image from the words or the images).
// The overlay, the readback copy and the host wait are outside both spans on both paths.
// Median of K frames after a warm-up; the two paths' frames alternate, so a machine whose
// load changes during the run slows both alike.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "handloco/vulkan/renderer.hpp"
#include "median.hpp"

using namespace handloco;

using handloco::bench::median;

namespace {

struct Args {
  std::size_t points = 1'000'000;
  int width = 1280, height = 720;
  bool stereo = false;
  int frames = 5;
  float radius = 0.005f;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_render: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--points") a.points = std::stoull(next());
    else if (arg == "--size") {
      const std::string s = next();
      if (std::sscanf(s.c_str(), "%dx%d", &a.width, &a.height) != 2) std::exit(2);
    } else if (arg == "--stereo") a.stereo = true;
    else if (arg == "--frames") a.frames = std::max(1, std::stoi(next()));
    else if (arg == "--radius") a.radius = std::stof(next());
    else {
      std::fprintf(stderr, "usage: bench_render [--points N] [--size WxH] [--stereo] [--frames K] [--radius M]\n");
      std::exit(2);
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  render::PointCloud cloud;
  cloud.vertices.resize(args.points);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> x(-20.0f, 20.0f), y(0.0f, 10.0f), z(-20.0f, 20.0f);
  std::uniform_int_distribution<int> c(0, 255);
  for (auto& v : cloud.vertices) {
    v = render::CloudVertex(x(rng), y(rng), z(rng), static_cast<std::uint8_t>(c(rng)), static_cast<std::uint8_t>(c(rng)),
                            static_cast<std::uint8_t>(c(rng)));
  }
  try {
    vulkan::Renderer renderer;
    renderer.set_cloud(cloud);
    vulkan::FrameDesc desc;
    desc.width = args.width;
    desc.height = args.height;
    desc.stereo = args.stereo;
    desc.view.position = Eigen::Vector3f(0.0f, 1.6f, 0.0f);
    desc.point_radius_m = args.radius;
    std::printf("device: %s, %zu points, %dx%d%s, point radius %.3f m, median of %d frames\n", renderer.device_name().c_str(),
                args.points, args.width, args.height, args.stereo ? " x2 (stereo)" : "", args.radius, args.frames);
    const vulkan::RasterPath paths[2] = {vulkan::RasterPath::Compute, vulkan::RasterPath::Points};
    vulkan::FrameStats stats[2];
    std::vector<double> gpu[2], scene[2], wall[2];
    for (int i = 0; i < 2; ++i) {  // warm-up (first use of the pipelines)
      desc.path = paths[i];
      stats[i] = renderer.draw(desc);
    }
    for (int f = 0; f < args.frames; ++f) {
      for (int i = 0; i < 2; ++i) {
        desc.path = paths[i];
        stats[i] = renderer.draw(desc);
        gpu[i].push_back(stats[i].points_gpu_ms >= 0.0 ? stats[i].points_gpu_ms : stats[i].frame_ms);
        scene[i].push_back(stats[i].scene_gpu_ms);
        wall[i].push_back(stats[i].frame_ms);
      }
    }
    double ms[2] = {0.0, 0.0};
    for (int i = 0; i < 2; ++i) {
      const vulkan::RasterPath path = paths[i];
      const double t = median(gpu[i]);
      ms[i] = t;
      std::printf("%-8s drew %s: %llu points in %u/%u batches, point pass %.2f ms (scene %.2f ms, whole frame %.2f ms) -> %.1f M points/s\n",
                  std::string(vulkan::path_name(path)).c_str(), std::string(vulkan::path_name(stats[i].path)).c_str(),
                  static_cast<unsigned long long>(stats[i].points_submitted), stats[i].batches_drawn, stats[i].batches_total, t,
                  median(scene[i]), median(wall[i]), static_cast<double>(stats[i].points_submitted) / (t * 1e-3) / 1e6);
    }
    std::printf("compute / POINT_LIST speed ratio (point pass): %.2fx; scene: %.2fx\n", ms[1] / ms[0],
                median(scene[1]) / median(scene[0]));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_render: %s\n", error.what());
    return 1;
  }
  return 0;
}
